#include <polyblend/base/check_simple.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/correspondence/resample.h>
#include "base/exact_segments.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace polyblend {

namespace {

// A point of an outline: on edge `edge`, at the fraction t in [0, 1) of it;
// t == 0 is the vertex `edge` itself, exactly.
struct Outline_position {
  std::size_t edge = 0;
  double t = 0;
};

// A closed outline measured by arc length from its vertex 0.
class Measured_outline {
 public:
  explicit Measured_outline(Polygon_2d vertices) : vertices_(std::move(vertices)), length_(vertices_.size()) {
    const std::size_t m = vertices_.size();
    arc_.assign(m + 1, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
      const Point_2d &p = vertices_[i], &q = vertices_[(i + 1) % m];
      arc_[i + 1] = arc_[i] + (length_[i] = std::hypot(q.x - p.x, q.y - p.y));
    }
  }

  const Polygon_2d& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }
  double perimeter() const { return arc_.back(); }
  double arc(std::size_t vertex) const { return arc_[vertex]; }
  double arc(const Outline_position& p) const { return arc_[p.edge] + p.t * length_[p.edge]; }

  // The position at arc length `s` in [0, perimeter] from vertex 0.
  Outline_position position(double s) const {
    const std::size_t m = vertices_.size();
    const auto after = std::upper_bound(arc_.begin(), arc_.begin() + m, s);
    const std::size_t edge = static_cast<std::size_t>(after - arc_.begin()) - 1;
    return {edge, length_[edge] > 0 ? (s - arc_[edge]) / length_[edge] : 0.0};
  }

  Point_2d point(const Outline_position& p) const {
    const Point_2d &a = vertices_[p.edge], &b = vertices_[(p.edge + 1) % vertices_.size()];
    return {a.x + p.t * (b.x - a.x), a.y + p.t * (b.y - a.y)};
  }

 private:
  Polygon_2d vertices_;
  std::vector<double> length_;  // of edge i, from vertex i to vertex i + 1
  std::vector<double> arc_;     // from vertex 0 to vertex i; arc_[m] is the perimeter
};

}  // namespace

Polygon_2d resample_by_arc_length(const Polygon_2d& polygon, std::size_t n) {
  const Measured_outline outline(polygon);
  Polygon_2d out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(
        outline.point(outline.position(outline.perimeter() * static_cast<double>(k) / static_cast<double>(n))));
  return out;
}

namespace {

// Exactly, for a simple polygon: the turn at its lexicographically smallest
// vertex, which a simple polygon never has flat.
bool is_counterclockwise(const Polygon_2d& polygon) {
  const auto lowest = std::min_element(polygon.begin(), polygon.end(), [](const Point_2d& p, const Point_2d& q) {
    return p.x < q.x || (p.x == q.x && p.y < q.y);
  });
  const std::size_t n = polygon.size(), i = static_cast<std::size_t>(lowest - polygon.begin());
  return internal::orientation(polygon[(i + n - 1) % n], *lowest, polygon[(i + 1) % n]) > 0;
}

// One input outline, counterclockwise and measured. A clockwise input is
// walked backwards from its vertex 0, as the turning function does, so
// input vertex i is vertex (m - i) mod m here.
struct Prepared_outline {
  Measured_outline outline;
  bool reversed = false;

  std::size_t walk_index(std::size_t input_vertex) const {
    return reversed ? (outline.size() - input_vertex) % outline.size() : input_vertex;
  }
};

Prepared_outline prepare(const Polygon_2d& input, std::size_t shape) {
  require_simple(input, shape);
  Prepared_outline out{Measured_outline(input), false};
  if (!std::isfinite(out.outline.perimeter()))
    throw Invalid_input(shape, Invalid_input::npos,
                        "the outline's perimeter is beyond the range of doubles; scale the outline down");
  if (is_counterclockwise(input)) return out;
  Polygon_2d walk{input.front()};
  walk.insert(walk.end(), input.rbegin(), input.rend() - 1);
  return {Measured_outline(std::move(walk)), true};
}

// A stretch of outline, from arc length `from` to `to` (which may exceed
// the perimeter: arc lengths are taken modulo it), sampled at `count`
// evenly spaced points, the first at `from`.
struct Span {
  double from = 0;
  double to = 0;
  std::size_t count = 0;
};

// The samples of consecutive spans covering the outline once; `fixed` marks
// the first sample of each span when the spans' ends are anchors.
struct Samples {
  std::vector<Outline_position> positions;
  std::vector<bool> fixed;
};

Samples sample(const Measured_outline& outline, const std::vector<Span>& spans, bool anchored) {
  Samples samples;
  for (const Span& span : spans)
    for (std::size_t i = 0; i < span.count; ++i) {
      double s = span.from + (span.to - span.from) * static_cast<double>(i) / static_cast<double>(span.count);
      if (s >= outline.perimeter()) s -= outline.perimeter();
      samples.positions.push_back(outline.position(s));
      samples.fixed.push_back(anchored && i == 0);
    }
  return samples;
}

// The input vertices strictly between samples k and k + 1, as a first
// vertex and a count, going counterclockwise.
std::pair<std::size_t, std::size_t> skipped_vertices(const Measured_outline& outline, const Samples& samples,
                                                     std::size_t k) {
  const std::size_t m = outline.size(), n = samples.positions.size();
  const Outline_position &a = samples.positions[k], &b = samples.positions[(k + 1) % n];
  std::size_t steps = (b.edge + m - a.edge) % m;
  if (steps == 0 && !(a.t < b.t)) steps = m;  // a chord that goes all the way round
  if (b.t == 0) --steps;                      // sample k + 1 is that vertex itself
  return {(a.edge + 1) % m, steps};
}

double distance_to_chord(const Point_2d& p, const Point_2d& a, const Point_2d& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
  const double t = length2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Moves an end of chord k onto the skipped vertex farthest from the chord,
// the end nearer to it along the outline unless that one is an anchor.
// Returns false when the chord skips no vertex or both ends are anchors.
bool move_to_cut_corner(const Measured_outline& outline, Samples& samples, std::size_t k) {
  const std::size_t m = outline.size(), n = samples.positions.size(), next = (k + 1) % n;
  const auto [first, count] = skipped_vertices(outline, samples, k);
  if (count == 0) return false;
  const Point_2d a = outline.point(samples.positions[k]), b = outline.point(samples.positions[next]);
  std::size_t corner = first;
  double farthest = -1;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t v = (first + i) % m;
    const double d = distance_to_chord(outline.vertices()[v], a, b);
    if (d > farthest) farthest = d, corner = v;
  }
  auto along = [&](double from, double to) { return std::fmod(to - from + outline.perimeter(), outline.perimeter()); };
  const bool nearer_start = along(outline.arc(samples.positions[k]), outline.arc(corner)) <=
                            along(outline.arc(corner), outline.arc(samples.positions[next]));
  std::size_t moved = nearer_start ? k : next;
  if (samples.fixed[moved]) moved = moved == k ? next : k;
  if (samples.fixed[moved]) return false;
  samples.positions[moved] = {corner, 0.0};
  return true;
}

Polygon_2d points_of(const Measured_outline& outline, const Samples& samples) {
  Polygon_2d points;
  for (const Outline_position& p : samples.positions) points.push_back(outline.point(p));
  return points;
}

// The samples as a simple counterclockwise polygon, moving samples onto
// cut corners until check_simple accepts it; or, when that fails, no
// polygon and the reason. Each move puts a skipped vertex back; the bound on
// the moves only stops a hopeless case.
struct Mended {
  Polygon_2d polygon;
  std::string failure;
};

Mended mend_crossings(const Measured_outline& outline, Samples samples) {
  const std::size_t limit = samples.positions.size() + outline.size();
  for (std::size_t moves = 0;; ++moves) {
    Polygon_2d points = points_of(outline, samples);
    const Simplicity_report report = check_simple(points);
    if (report && !is_counterclockwise(points))
      return {{}, "the resampled outline turns clockwise; more vertices are needed"};
    if (report) return {std::move(points), {}};
    if (report.first_edge == Simplicity_report::npos)  // no meeting edges: a point left the doubles' range
      return {{}, "a resampled point is not finite (" + report.reason + "); scale the outline down"};
    const bool moved = move_to_cut_corner(outline, samples, report.first_edge) |
                       move_to_cut_corner(outline, samples, report.second_edge);
    if (!moved || moves == limit)
      return {{},
              "the resampled outline is not simple (" + report.reason +
                  ") and moving samples onto the corners they cut does not mend it; more vertices are needed"};
  }
}

Samples even_samples(const Measured_outline& outline, double start, std::size_t n) {
  return sample(outline, {{start, start + outline.perimeter(), n}}, false);
}

// The arc length on outline `shape` where its start should be: the point
// that matches the first outline's vertex 0, by the optimal shift of the
// turning-function distance (P's start moves forward by `shift` of P's
// perimeter to match Q's start).
double aligned_start(const std::vector<Prepared_outline>& prepared, std::size_t shape, std::size_t alignment_samples) {
  // The resampling is mended like the outputs, because the distance assumes
  // a simple outline; an outline that cannot be mended is compared whole.
  auto proxy = [alignment_samples](const Measured_outline& outline) {
    if (outline.size() <= alignment_samples) return outline.vertices();
    Mended copy = mend_crossings(outline, even_samples(outline, 0.0, alignment_samples));
    return copy.failure.empty() ? copy.polygon : outline.vertices();
  };
  try {
    const Turning_distance_result r =
        turning_function_distance_details(proxy(prepared[shape].outline), proxy(prepared[0].outline));
    return r.shift * prepared[shape].outline.perimeter();
  } catch (const Invalid_input& e) {
    throw Invalid_input(shape, Invalid_input::npos, "cannot align its start with shape 0's: " + e.reason());
  }
}

// The arc length on outline `shape` where its start should be: of
// `alignment_samples` evenly spaced starts, the one whose evenly spaced
// samples lie closest to the first outline's, in the sum of squared
// distances, as the shapes are placed (both walked counterclockwise).
double start_in_place(const std::vector<Prepared_outline>& prepared, std::size_t shape, std::size_t alignment_samples) {
  const Measured_outline &first = prepared[0].outline, &outline = prepared[shape].outline;
  const std::size_t m = alignment_samples;
  const Polygon_2d p = points_of(first, even_samples(first, 0.0, m)),
                   q = points_of(outline, even_samples(outline, 0.0, m));
  std::size_t best = 0;
  double best_sum = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m; ++k) {
    double sum = 0;
    for (std::size_t i = 0; i < m && sum < best_sum; ++i) {
      const Point_2d &a = p[i], &b = q[(i + k) % m];
      sum += (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
    }
    if (sum < best_sum) best_sum = sum, best = k;
  }
  return static_cast<double>(best) * outline.perimeter() / static_cast<double>(m);
}

// The anchors of every shape as indices of its counterclockwise walk, in
// the order met on that walk from anchor 0, checked.
std::vector<std::vector<std::size_t>> walk_anchors(const std::vector<Prepared_outline>& prepared,
                                                   const std::vector<std::vector<std::size_t>>& anchors,
                                                   std::size_t n) {
  const std::size_t shapes = prepared.size();
  if (anchors.size() != shapes)
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "one anchor list per outline is needed, there are " + std::to_string(anchors.size()) + " for " +
                            std::to_string(shapes) + " outlines");
  const std::size_t anchor_count = anchors[0].size();
  if (anchor_count == 0) throw Invalid_input(0, Invalid_input::npos, "the anchor list is empty");
  if (anchor_count > n)
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        std::to_string(anchor_count) + " anchors do not fit in " + std::to_string(n) + " vertices");
  std::vector<std::vector<std::size_t>> walks;
  bool first_backward = false;
  for (std::size_t s = 0; s < shapes; ++s) {
    const std::size_t m = prepared[s].outline.size();
    if (anchors[s].size() != anchor_count)
      throw Invalid_input(s, Invalid_input::npos,
                          std::to_string(anchors[s].size()) + " anchors, shape 0 has " + std::to_string(anchor_count));
    std::vector<std::size_t> q;
    for (std::size_t k = 0; k < anchor_count; ++k) {
      const std::size_t v = anchors[s][k];
      if (v >= m)
        throw Invalid_input(
            s, v, "anchor " + std::to_string(k) + " is not a vertex of the outline, which has " + std::to_string(m));
      if (std::find(anchors[s].begin(), anchors[s].begin() + k, v) != anchors[s].begin() + k)
        throw Invalid_input(s, v, "anchor " + std::to_string(k) + " repeats an earlier anchor");
      q.push_back(prepared[s].walk_index(v));
    }
    // Distinct indices that go round once have gaps, modulo m, that sum to m.
    std::size_t forward = 0, backward = 0;
    for (std::size_t k = 0; k < anchor_count; ++k) {
      forward += (q[(k + 1) % anchor_count] + m - q[k]) % m;
      backward += (q[k] + m - q[(k + 1) % anchor_count]) % m;
    }
    if (anchor_count == 1) forward = m;
    if (forward != m && backward != m)
      throw Invalid_input(s, Invalid_input::npos, "the anchors are not in the order met going round the outline");
    const bool is_backward = forward != m;
    if (s == 0) first_backward = is_backward;
    if (is_backward != first_backward)
      throw Invalid_input(s, Invalid_input::npos, "the anchors go round the outline the other way from shape 0's");
    if (is_backward) std::reverse(q.begin() + 1, q.end());
    walks.push_back(std::move(q));
  }
  return walks;
}

// The output index of the j-th anchor met on the walk: n times its mean
// share of the perimeter from anchor 0, rounded, and kept increasing so
// that every stretch between anchors gets at least one sample.
std::vector<std::size_t> anchor_indices(const std::vector<Prepared_outline>& prepared,
                                        const std::vector<std::vector<std::size_t>>& walks, std::size_t n) {
  const std::size_t anchor_count = walks[0].size();
  std::vector<std::size_t> index(anchor_count + 1, 0);
  index[anchor_count] = n;
  for (std::size_t j = 1; j < anchor_count; ++j) {
    double share = 0;
    for (std::size_t s = 0; s < prepared.size(); ++s) {
      const Measured_outline& outline = prepared[s].outline;
      const double gap = outline.arc(walks[s][j]) - outline.arc(walks[s][0]);
      share += (gap < 0 ? gap + outline.perimeter() : gap) / outline.perimeter();
    }
    const double wanted = std::round(static_cast<double>(n) * share / static_cast<double>(prepared.size()));
    index[j] = std::clamp(static_cast<std::size_t>(std::max(0.0, wanted)), index[j - 1] + 1, n - (anchor_count - j));
  }
  return index;
}

std::vector<Span> anchored_spans(const Measured_outline& outline, const std::vector<std::size_t>& walk,
                                 const std::vector<std::size_t>& index) {
  std::vector<Span> spans;
  for (std::size_t j = 0; j < walk.size(); ++j) {
    Span span{outline.arc(walk[j]), outline.arc(walk[(j + 1) % walk.size()]), index[j + 1] - index[j]};
    if (span.to <= span.from) span.to += outline.perimeter();
    spans.push_back(span);
  }
  return spans;
}

}  // namespace

std::vector<Polygon_2d> corresponding_outlines(const std::vector<Polygon_2d>& outlines, std::size_t n,
                                               const Correspondence_options& options) {
  if (n < 3)
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos, "n must be at least 3, not " + std::to_string(n));
  if (options.alignment_samples < 3)
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos, "alignment_samples must be at least 3");
  std::vector<Prepared_outline> prepared;
  for (std::size_t s = 0; s < outlines.size(); ++s) prepared.push_back(prepare(outlines[s], s));
  std::vector<Samples> samples;
  if (!options.anchors.empty() && !prepared.empty()) {
    const auto walks = walk_anchors(prepared, options.anchors, n);
    const auto index = anchor_indices(prepared, walks, n);
    for (std::size_t s = 0; s < prepared.size(); ++s)
      samples.push_back(sample(prepared[s].outline, anchored_spans(prepared[s].outline, walks[s], index), true));
  } else {
    for (std::size_t s = 0; s < prepared.size(); ++s) {
      double start = 0.0;
      if (s > 0 && options.align_starts)
        start = options.align_in_place ? start_in_place(prepared, s, options.alignment_samples)
                                       : aligned_start(prepared, s, options.alignment_samples);
      samples.push_back(even_samples(prepared[s].outline, start, n));
    }
  }
  std::vector<Polygon_2d> out;
  for (std::size_t s = 0; s < prepared.size(); ++s) {
    Mended mended = mend_crossings(prepared[s].outline, std::move(samples[s]));
    if (!mended.failure.empty()) throw Invalid_input(s, Invalid_input::npos, mended.failure);
    out.push_back(std::move(mended.polygon));
  }
  return out;
}

std::vector<Polygon_2d> outlines_to_blend(std::vector<Polygon_2d> outlines, bool& corresponded) {
  const auto count_differs = [&](const Polygon_2d& p) { return p.size() != outlines.front().size(); };
  corresponded = !outlines.empty() && std::any_of(outlines.begin(), outlines.end(), count_differs);
  if (!corresponded) return outlines;
  std::size_t n = 0;
  for (const Polygon_2d& p : outlines) n = std::max(n, p.size());
  return corresponding_outlines(outlines, n);
}

}  // namespace polyblend
