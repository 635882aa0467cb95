#include <polyblend/base/limits.h>
#include <polyblend/base/numbers.h>
#include <polyblend/io/svg_path.h>
#include "io/svg_path_data.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace polyblend {

namespace {

// More pieces than this for one curve would only come from a tolerance far
// below the precision of the coordinates; the cap bounds the output size.
constexpr double max_pieces = 65536;
constexpr double default_relative_tolerance = 1e-3;

Point_2d operator+(const Point_2d& a, const Point_2d& b) { return {a.x + b.x, a.y + b.y}; }
Point_2d operator-(const Point_2d& a, const Point_2d& b) { return {a.x - b.x, a.y - b.y}; }
Point_2d lerp(const Point_2d& a, const Point_2d& b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }

// A Bezier curve of degree 1 (a line), 2 or 3; control[degree] is its end.
struct Bezier {
  std::size_t degree = 1;
  std::array<Point_2d, 4> control{};

  Point_2d point_at(double t) const {  // de Casteljau
    std::array<Point_2d, 4> p = control;
    for (std::size_t k = degree; k > 0; --k)
      for (std::size_t i = 0; i < k; ++i) p[i] = lerp(p[i], p[i + 1], t);
    return p[0];
  }
};

// An elliptical arc in centre form (SVG implementation notes F.6.5): the
// point of angle a is centre + R(phi) (rx cos a, ry sin a), for a from
// `start` to `start + sweep`. Points are taken relative to the arc's first
// point, never to the centre: an arc of a huge radius is nearly straight,
// and its points would be the difference of two huge numbers.
struct Centre_arc {
  Point_2d from;
  double rx = 0, ry = 0, cos_phi = 1, sin_phi = 0, start = 0, sweep = 0;

  Point_2d point_at(double t) const {  // t in [0, 1], like a Bezier's parameter
    // (cos a - cos a0, sin a - sin a0) = 2 sin(d / 2) (-sin m, cos m), with
    // d = a - a0 and m = a0 + d / 2: of the size of the chord, exactly.
    const double d = t * sweep, m = start + d / 2, k = 2 * std::sin(d / 2);
    const double x = -rx * k * std::sin(m), y = ry * k * std::cos(m);
    return {from.x + cos_phi * x - sin_phi * y, from.y + sin_phi * x + cos_phi * y};
  }
};

// A piece of a subpath in absolute coordinates, ending at `end` (exactly, so
// that flattening does not move the path's own points).
struct Segment {
  std::variant<Bezier, Centre_arc> curve;
  Point_2d end;
};

struct Subpath {
  Point_2d start;
  std::vector<Segment> segments;
};

// F.6.5, steps 1 to 4, after the radii have been made non-negative and
// nonzero and the end points distinct (F.6.2, F.6.6). Everything is in units
// of the radii, so that no power of a huge radius overflows.
Centre_arc centre_form(const Point_2d& from, const Point_2d& to, double rx, double ry, double degrees, bool large_arc,
                       bool sweep) {
  Centre_arc arc;
  arc.from = from;
  const double phi = std::fmod(degrees, 360.0) * pi / 180.0;
  arc.cos_phi = std::cos(phi);
  arc.sin_phi = std::sin(phi);
  const double hx = (from.x - to.x) / 2, hy = (from.y - to.y) / 2;
  const double x1 = arc.cos_phi * hx + arc.sin_phi * hy, y1 = -arc.sin_phi * hx + arc.cos_phi * hy;
  const double lambda = (x1 / rx) * (x1 / rx) + (y1 / ry) * (y1 / ry);
  if (lambda > 1) {  // F.6.6: radii too small to reach the end point are scaled up
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  // The half chord p in units of the radii, of length h, and the centre
  // sqrt(1 - h^2) (p_y, -p_x) / h in them too: with the unit vector p / h,
  // no square of a tiny h underflows.
  const double px = x1 / rx, py = y1 / ry, h = std::hypot(px, py);
  const double coefficient = (large_arc == sweep ? -1 : 1) * std::sqrt(std::max(0.0, (1 - h) * (1 + h)));
  const double cx = coefficient * (py / h), cy = -coefficient * (px / h);
  arc.rx = rx;
  arc.ry = ry;
  // u and v, the directions from the centre to the end points, differ by
  // exactly -2 (px, py): their cross product comes from that difference.
  const double ux = px - cx, uy = py - cy, vx = -px - cx, vy = -py - cy;
  arc.start = std::atan2(uy, ux);
  arc.sweep = std::atan2(ux * (-2 * py) - uy * (-2 * px), ux * vx + uy * vy);
  if (!sweep && arc.sweep > 0) arc.sweep -= 2 * pi;
  if (sweep && arc.sweep < 0) arc.sweep += 2 * pi;
  return arc;
}

using internal::is_space;
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
char upper(char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; }
bool is_command(char c) { return std::string("MLHVCSQTAZ").find(upper(c)) != std::string::npos; }

// Reads path data into subpaths of absolute segments, following the grammar
// of SVG 1.1 (section 8.3.9), and refuses, with the position, what it does
// not follow rather than drawing up to the error as a renderer would.
class Path_parser {
 public:
  Path_parser(const std::string& d, const std::string& source) : d_(d), source_(source) {}

  std::vector<Subpath> parse() {
    skip_spaces();
    if (at_end()) fail(at_, "the path data is empty");
    char command = 0;
    while (!at_end()) {
      const std::size_t where = at_;
      if (is_letter(d_[at_])) {
        command = d_[at_++];
        if (!is_command(command)) fail(where, "unknown command '" + std::string(1, command) + "'");
        skip_spaces();
      } else if (command == 0 || upper(command) == 'Z') {
        fail(at_, "expected a command, found " + found());
      } else if (!at_number()) {
        fail(at_, "expected a number or a command, found " + found());
      }
      if (subpaths_.empty() && upper(command) != 'M')
        fail(where, "the path data must start with a moveto (M or m), found '" + std::string(1, command) + "'");
      first_argument_ = true;
      run(command);
      if (upper(command) == 'M') command = command == 'M' ? 'L' : 'l';  // further pairs of a moveto are linetos
      skip_spaces();
      if (!at_end() && d_[at_] == ',') {
        ++at_;
        skip_spaces();
        if (!at_number()) fail(at_, "expected a number after ',', found " + found());
      }
    }
    return std::move(subpaths_);
  }

  [[noreturn]] void fail(std::size_t at, const std::string& reason) const {
    throw File_error(source_ + ": character " + std::to_string(at + 1) + " of the path data: " + reason);
  }

 private:
  bool at_end() const { return at_ == d_.size(); }
  bool at_number() const {
    return !at_end() && (is_digit(d_[at_]) || d_[at_] == '.' || d_[at_] == '-' || d_[at_] == '+');
  }
  void skip_spaces() {
    while (!at_end() && is_space(d_[at_])) ++at_;
  }

  std::string found() const {
    if (at_end()) return "the end of the path data";
    const unsigned char c = static_cast<unsigned char>(d_[at_]);
    return c >= 0x20 && c < 0x7f ? "'" + std::string(1, d_[at_]) + "'" : "the byte " + std::to_string(c);
  }

  // Arguments after the first of a command are separated by comma-wsp, or
  // by nothing when the next one starts with a sign or a point.
  void argument_separator() {
    if (first_argument_) {
      first_argument_ = false;
      return;
    }
    skip_spaces();
    if (!at_end() && d_[at_] == ',') ++at_;
    skip_spaces();
  }

  double number() {
    argument_separator();
    const std::size_t begin = at_;
    std::size_t i = at_;
    auto digits = [&] {
      const std::size_t first = i;
      while (i < d_.size() && is_digit(d_[i])) ++i;
      return i > first;
    };
    if (i < d_.size() && (d_[i] == '+' || d_[i] == '-')) ++i;
    bool has_digits = digits();
    if (i < d_.size() && d_[i] == '.') {
      ++i;
      has_digits = digits() || has_digits;
    }
    if (!has_digits) fail(begin, "expected a number, found " + found());
    if (i < d_.size() && (d_[i] == 'e' || d_[i] == 'E')) {  // an exponent only if digits follow
      std::size_t e = i + 1;
      if (e < d_.size() && (d_[e] == '+' || d_[e] == '-')) ++e;
      if (e < d_.size() && is_digit(d_[e])) {
        i = e;
        digits();
      }
    }
    double value = 0;
    const char* first = d_.data() + begin + (d_[begin] == '+');  // from_chars takes no '+'
    if (std::from_chars(first, d_.data() + i, value).ec != std::errc())
      fail(begin, "the number '" + d_.substr(begin, i - begin) + "' is out of the range of doubles");
    at_ = i;
    return value;
  }

  bool flag() {
    argument_separator();
    if (!at_end() && (d_[at_] == '0' || d_[at_] == '1')) return d_[at_++] == '1';
    fail(at_, "expected an arc flag (0 or 1), found " + found());
  }

  Point_2d point(bool relative) {
    const double x = number();
    const double y = number();
    return relative ? Point_2d{current_.x + x, current_.y + y} : Point_2d{x, y};
  }

  void run(char command) {
    const bool relative = command != upper(command);
    // Only the command right after a curve may mirror its last control point.
    const std::optional<Point_2d> cubic = std::exchange(cubic_control_, std::nullopt);
    const std::optional<Point_2d> quadratic = std::exchange(quadratic_control_, std::nullopt);
    switch (upper(command)) {
      case 'M':
        return move_to(point(relative));
      case 'L':
        return line_to(point(relative));
      case 'H': {
        const double x = number();
        return line_to({relative ? current_.x + x : x, current_.y});
      }
      case 'V': {
        const double y = number();
        return line_to({current_.x, relative ? current_.y + y : y});
      }
      case 'C': {
        const Point_2d c1 = point(relative), c2 = point(relative);
        return cubic_to(c1, c2, point(relative));
      }
      case 'S': {
        const Point_2d c1 = reflected(cubic), c2 = point(relative);
        return cubic_to(c1, c2, point(relative));
      }
      case 'Q': {
        const Point_2d c = point(relative);
        return quadratic_to(c, point(relative));
      }
      case 'T':
        return quadratic_to(reflected(quadratic), point(relative));
      case 'A':
        return arc_command(relative);
      default:
        return close_path();
    }
  }

  // The first control point of S and T: the previous curve's last one
  // mirrored about the current point, if the previous command drew a curve
  // of that kind.
  Point_2d reflected(const std::optional<Point_2d>& control) const {
    return control ? current_ + (current_ - *control) : current_;
  }

  void move_to(const Point_2d& p) {
    subpaths_.push_back({p, {}});
    current_ = p;
    closed_ = false;
  }

  void append(const Segment& segment) {
    if (closed_) move_to(current_);  // drawing after a closepath starts a subpath at the same point
    subpaths_.back().segments.push_back(segment);
    current_ = segment.end;
  }

  void line_to(const Point_2d& p) { append({Bezier{1, {current_, p}}, p}); }
  void quadratic_to(const Point_2d& c, const Point_2d& p) {
    append({Bezier{2, {current_, c, p}}, p});
    quadratic_control_ = c;
  }
  void cubic_to(const Point_2d& c1, const Point_2d& c2, const Point_2d& p) {
    append({Bezier{3, {current_, c1, c2, p}}, p});
    cubic_control_ = c2;
  }

  void arc_command(bool relative) {
    const double rx = std::abs(number()), ry = std::abs(number());  // F.6.6: negative radii count as positive
    const double degrees = number();
    const bool large_arc = flag();
    const bool sweep = flag();
    const Point_2d to = point(relative);
    if (to == current_) return;  // F.6.2: the arc is omitted
    if (rx == 0 || ry == 0) return line_to(to);
    append({centre_form(current_, to, rx, ry, degrees, large_arc, sweep), to});
  }

  void close_path() {
    current_ = subpaths_.back().start;
    closed_ = true;
  }

  const std::string& d_;
  std::string source_;
  std::size_t at_ = 0;
  bool first_argument_ = true;
  std::vector<Subpath> subpaths_;
  Point_2d current_;
  bool closed_ = false;
  std::optional<Point_2d> cubic_control_, quadratic_control_;
};

// 1/1000 of the diagonal of the box of the path's own points, for a default
// that is the same fraction of the drawing in any units.
double default_tolerance(const std::vector<Subpath>& subpaths) {
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  auto add = [&](const Point_2d& p) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  };
  for (const Subpath& subpath : subpaths) {
    add(subpath.start);
    for (const Segment& segment : subpath.segments) {
      add(segment.end);
      if (const auto* bezier = std::get_if<Bezier>(&segment.curve))
        std::for_each(bezier->control.begin(), bezier->control.begin() + bezier->degree, add);
      else if (const auto* arc = std::get_if<Centre_arc>(&segment.curve))
        add(arc->point_at(0.5));
    }
  }
  return default_relative_tolerance * std::hypot(xmax - xmin, ymax - ymin);
}

std::size_t piece_count(double needed) {
  if (!(needed < max_pieces)) return static_cast<std::size_t>(max_pieces);  // also for an infinite need
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(needed)));
}

// Whether every control point lies on the chord, as in a line written as a
// curve or an S or T whose reflected control point is the current point: the
// curve is then the chord itself, and points along it would only clutter the
// polygon with collinear vertices.
bool is_straight(const Bezier& bezier) {
  const Point_2d& a = bezier.control[0];
  const Point_2d& b = bezier.control[bezier.degree];
  const double dx = b.x - a.x, dy = b.y - a.y;
  for (std::size_t i = 1; i < bezier.degree; ++i) {
    const double px = bezier.control[i].x - a.x, py = bezier.control[i].y - a.y;
    const double along = px * dx + py * dy;
    if (px * dy - py * dx != 0 || along < 0 || along > dx * dx + dy * dy) return false;
  }
  return true;
}

// Wang's formula: with M the largest second difference of the control
// points, n = sqrt(d (d - 1) M / (8 tolerance)) equal parameter steps keep
// the chords of a degree-d Bezier within the tolerance.
std::size_t piece_count(const Bezier& bezier, double tolerance) {
  double m = 0;
  for (std::size_t i = 0; i + 2 <= bezier.degree; ++i) {
    const Point_2d& a = bezier.control[i];
    const Point_2d& b = bezier.control[i + 1];
    const Point_2d& c = bezier.control[i + 2];
    m = std::max(m, std::hypot(a.x - 2 * b.x + c.x, a.y - 2 * b.y + c.y));
  }
  if (m == 0 || is_straight(bezier)) return 1;
  const double d = static_cast<double>(bezier.degree);
  return piece_count(std::sqrt(d * (d - 1) * m / (8 * tolerance)));
}

// A chord spanning the angle step s of a circle of radius r is at most
// r (1 - cos(s / 2)) away from it; the ellipse, an affine image of the
// circle, is within that bound for r = max(rx, ry).
// r (1 - cos(s / 2)) = 2 r sin^2(s / 4) gives the step without the
// cancellation of 1 - tolerance / r for a large r: an arc whose sagitta is
// below the tolerance is its chord.
std::size_t piece_count(const Centre_arc& arc, double tolerance) {
  const double r = std::max(arc.rx, arc.ry);
  const double step = 4 * std::asin(std::min(1.0, std::sqrt(tolerance / r / 2)));
  return piece_count(std::abs(arc.sweep) / step);
}

// The subpath as points, refused when it would have more than `room`, the
// vertices that the cap on a shape leaves to it.
Polygon_2d flatten(const Subpath& subpath, double tolerance, std::size_t room, const std::string& source) {
  Polygon_2d points{subpath.start};
  for (const Segment& segment : subpath.segments) {
    std::visit(
        [&](const auto& curve) {
          const std::size_t pieces = piece_count(curve, tolerance);
          if (points.size() + pieces > room)
            throw File_error(source + ": the path data gives more than " + std::to_string(max_file_vertices) +
                             " vertices, the most polyblend reads of a shape");
          for (std::size_t i = 1; i < pieces; ++i)
            points.push_back(curve.point_at(static_cast<double>(i) / static_cast<double>(pieces)));
        },
        segment.curve);
    points.push_back(segment.end);
  }
  points.erase(std::unique(points.begin(), points.end()), points.end());
  while (points.size() > 1 && points.back() == points.front()) points.pop_back();
  return points;
}

Polygon_2d chosen_contour(std::vector<Polygon_2d> contours, const Svg_path_options& options,
                          const std::string& source) {
  std::size_t chosen = 0;
  if (options.contour) {
    chosen = *options.contour;
    if (chosen >= contours.size())
      throw File_error(source + ": there is no contour " + std::to_string(chosen) + ", the path has " +
                       std::to_string(contours.size()));
    if (contours[chosen].size() < 3)
      throw File_error(source + ": contour " + std::to_string(chosen) + " has fewer than 3 distinct vertices");
  } else {
    std::vector<double> areas;
    for (const Polygon_2d& contour : contours) areas.push_back(internal::absolute_area(contour));
    chosen = static_cast<std::size_t>(std::max_element(areas.begin(), areas.end()) - areas.begin());
    if (!(areas[chosen] > 0)) throw File_error(source + ": no contour of the path encloses an area");
  }
  return std::move(contours[chosen]);
}

}  // namespace

namespace internal {

std::vector<Polygon_2d> path_outlines(const std::string& d, double tolerance, std::size_t room,
                                      const std::string& source) {
  const std::vector<Subpath> subpaths = Path_parser(d, source).parse();
  if (tolerance == 0) tolerance = default_tolerance(subpaths);
  std::vector<Polygon_2d> outlines;
  std::size_t flattened = 0;
  for (const Subpath& subpath : subpaths) {
    outlines.push_back(flatten(subpath, tolerance, room - flattened, source));
    flattened += outlines.back().size();
  }
  return outlines;
}

double absolute_area(const Polygon_2d& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point_2d &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return std::abs(twice) / 2;
}

}  // namespace internal

Polygon_2d read_svg_path(const std::string& d, const Svg_path_options& options, const std::string& source) {
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance))
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "Svg_path_options::tolerance must be finite and >= 0");
  Polygon_2d polygon =
      chosen_contour(internal::path_outlines(d, options.tolerance, max_file_vertices, source), options, source);
  if (options.flip_y)
    for (Point_2d& p : polygon) p.y = 0.0 - p.y;  // not -p.y, which would turn 0 into -0
  return polygon;
}

}  // namespace polyblend
