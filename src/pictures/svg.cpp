#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/numbers.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/text_file.h>
#include <polyblend/pictures/svg.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace polyblend {

namespace {
constexpr double margin = 10.0;
constexpr double caption_height = 18.0;
}  // namespace

Svg_canvas::Svg_canvas(int columns, int rows, double panel_size)
    : columns_(columns), rows_(rows), panel_(panel_size), frames_(static_cast<std::size_t>(columns) * rows) {}

Panel_transform Panel_transform::fit(const std::vector<Polygon_2d>& contents, double left, double top, double size,
                                     double margin) {
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  for (const Polygon_2d& poly : contents)
    for (const Point_2d& p : poly) {
      xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    }
  Panel_transform f;
  if (!(xmax >= xmin)) return f;
  const double extent = std::max({xmax - xmin, ymax - ymin, std::numeric_limits<double>::min()});
  const double inner = size - 2 * margin;
  f.scale = inner / extent;
  // Centre the contents; y grows downwards in pictures, so flip it.
  f.x0 = left + margin + (inner - (xmax - xmin) * f.scale) / 2 - xmin * f.scale;
  f.y0 = top + margin + (inner + (ymax - ymin) * f.scale) / 2 + ymin * f.scale;
  return f;
}

std::string svg_path_data(const Polygon_2d& polygon, const Panel_transform& transform) {
  std::string d;
  char buffer[64];
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point_2d q = transform(polygon[i]);
    std::snprintf(buffer, sizeof buffer, "%c%.2f %.2f", i ? 'L' : 'M', q.x, q.y);
    d += buffer;
  }
  return d + "Z";
}

void Svg_canvas::fit(int column, int row, const std::vector<Polygon_2d>& contents) {
  frame(column, row) = Panel_transform::fit(contents, column * panel_, row * (panel_ + caption_height), panel_, margin);
}

void Svg_canvas::polygon(int column, int row, const Polygon_2d& polygon, const std::string& attributes) {
  if (polygon.empty()) return;
  body_ << "<path d=\"" << svg_path_data(polygon, frame(column, row)) << "\" " << attributes << "/>\n";
}

void Svg_canvas::rings(int column, int row, const std::vector<Polygon_2d>& rings, const std::string& attributes) {
  std::string d;
  for (const Polygon_2d& ring : rings)
    if (!ring.empty()) d += (d.empty() ? "" : " ") + svg_path_data(ring, frame(column, row));
  if (!d.empty()) body_ << "<path d=\"" << d << "\" fill-rule=\"evenodd\" " << attributes << "/>\n";
}

void Svg_canvas::polyline(int column, int row, const Polygon_2d& points, const std::string& attributes) {
  if (points.empty()) return;
  std::string d = svg_path_data(points, frame(column, row));
  d.pop_back();  // an open line: no closing "Z"
  body_ << "<path d=\"" << d << "\" " << attributes << "/>\n";
}

void Svg_canvas::caption(int column, int row, const std::string& text) {
  body_ << "<text x=\"" << column * panel_ + panel_ / 2 << "\" y=\"" << row * (panel_ + caption_height) + panel_ + 8
        << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\">" << text << "</text>\n";
}

std::string Svg_canvas::str() const {
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << columns_ * panel_ << "\" height=\""
      << rows_ * (panel_ + caption_height) << "\" viewBox=\"0 0 " << columns_ * panel_ << ' '
      << rows_ * (panel_ + caption_height) << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << body_.str() << "</svg>\n";
  return out.str();
}

void Svg_canvas::save(const std::string& path) const { write_text_file(path, str()); }

void write_animated_svg(const std::string& path, const std::vector<Polygon_2d>& frames,
                        const std::vector<Polygon_2d>& inputs, double seconds) {
  const double size = 512;
  std::vector<Polygon_2d> everything = inputs;
  everything.insert(everything.end(), frames.begin(), frames.end());
  const Panel_transform view = Panel_transform::fit(everything, 0, 0, size, margin);
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size << "\" height=\"" << size << "\" viewBox=\"0 0 "
      << size << ' ' << size << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const Polygon_2d& input : inputs)
    out << "<path d=\"" << svg_path_data(input, view)
        << "\" fill=\"none\" stroke=\"#bbb\" stroke-dasharray=\"4 3\"/>\n";
  const std::string first = frames.empty() ? "" : svg_path_data(frames.front(), view);
  out << "<path d=\"" << first << "\" fill=\"#3b7dd8\" fill-opacity=\"0.45\" stroke=\"#123\" stroke-width=\"2\">\n"
      << "<animate attributeName=\"d\" dur=\"" << seconds
      << "s\" repeatCount=\"indefinite\" calcMode=\"discrete\" values=\"";
  for (std::size_t k = 0; k < frames.size(); ++k) out << (k ? ";" : "") << svg_path_data(frames[k], view);
  out << "\"/>\n</path>\n</svg>\n";
  write_text_file(path, out.str());
}

void write_strip_svg(const std::string& path, const std::vector<Polygon_2d>& frames,
                     const std::vector<Polygon_2d>& view, const std::vector<std::string>& captions, int rows,
                     double panel_size) {
  const int count = static_cast<int>(frames.size()), columns = (count + rows - 1) / std::max(rows, 1);
  Svg_canvas canvas(columns, rows, panel_size);
  for (int k = 0; k < count; ++k) {
    const int column = k % columns, row = k / columns;
    canvas.fit(column, row, view);
    canvas.polygon(column, row, frames[k],
                   "fill=\"#3b7dd8\" fill-opacity=\"0.4\" stroke=\"#123\" stroke-width=\"1.5\"");
    if (static_cast<std::size_t>(k) < captions.size()) canvas.caption(column, row, captions[k]);
  }
  canvas.save(path);
}

namespace {

constexpr double two_pi = 2 * pi;

// Theta(x) for any x: the pieces on [0, 1), and Theta(x + 1) = Theta(x) + 2 pi.
double theta(const Turning_function& f, double x) {
  const double turns = std::floor(x);
  const auto piece =
      std::upper_bound(f.breakpoints.begin(), f.breakpoints.end(), x - turns) - f.breakpoints.begin() - 1;
  return f.angles[static_cast<std::size_t>(piece)] + two_pi * turns;
}

// The staircase of s -> Theta(s + shift) + rotation over s in [0, 1], with s
// drawn 2 pi long so that one unit of arc length looks like a full turn.
Polygon_2d staircase(const Turning_function& f, double shift, double rotation) {
  std::vector<double> starts{0.0};
  for (double b : f.breakpoints) starts.push_back(b - shift - std::floor(b - shift));
  std::sort(starts.begin(), starts.end());
  starts.push_back(1.0);
  Polygon_2d graph;
  for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
    // The middle of the step, not its end, decides its piece despite rounding.
    const double level = theta(f, (starts[k] + starts[k + 1]) / 2 + shift) + rotation;
    graph.push_back({two_pi * starts[k], level});
    graph.push_back({two_pi * starts[k + 1], level});
  }
  return graph;
}

}  // namespace

void write_turning_distance_svg(const std::string& path, const Polygon_2d& a, const Polygon_2d& b,
                                const Turning_distance_result& distance) {
  const Polygon_2d theta_a = staircase(turning_function(a), distance.shift, distance.rotation);
  const Polygon_2d theta_b = staircase(turning_function(b), 0.0, 0.0);
  Svg_canvas canvas(3, 1, 260);
  canvas.fit(0, 0, {a});
  canvas.polygon(0, 0, a, "fill=\"#d8573b\" fill-opacity=\"0.3\" stroke=\"#7a2a17\" stroke-width=\"1.5\"");
  canvas.caption(0, 0, "A");
  canvas.fit(1, 0, {b});
  canvas.polygon(1, 0, b, "fill=\"#3b7dd8\" fill-opacity=\"0.3\" stroke=\"#123\" stroke-width=\"1.5\"");
  canvas.caption(1, 0, "B");
  canvas.fit(2, 0, {theta_a, theta_b});
  canvas.polyline(2, 0, theta_a, "fill=\"none\" stroke=\"#d8573b\" stroke-width=\"1.5\"");
  canvas.polyline(2, 0, theta_b, "fill=\"none\" stroke=\"#3b7dd8\" stroke-width=\"1.5\"");
  canvas.caption(2, 0, "turning functions, distance " + std::to_string(distance.distance).substr(0, 5));
  canvas.save(path);
}

std::string level_colour(int level, int levels) {
  // From pale yellow (level 1, fine details) to dark blue (the root).
  const double t = levels > 1 ? static_cast<double>(level - 1) / (levels - 1) : 1.0;
  const double from[3] = {255, 237, 160}, to[3] = {8, 29, 88};
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<int>(from[0] + t * (to[0] - from[0])),
                static_cast<int>(from[1] + t * (to[1] - from[1])), static_cast<int>(from[2] + t * (to[2] - from[2])));
  return buffer;
}

void write_levels_svg(const std::string& path, const Hierarchy_topology& topology,
                      const std::vector<Polygon_2d>& points) {
  const int levels = topology.level_count();
  std::vector<int> shown;
  for (int k = 0; k <= 4; ++k) shown.push_back(static_cast<int>(std::lround(k * levels / 4.0)));
  shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
  Svg_canvas canvas(1 + static_cast<int>(shown.size()), static_cast<int>(points.size()));
  const auto& triangles = topology.triangles();
  for (std::size_t s = 0; s < points.size(); ++s) {
    const int row = static_cast<int>(s);
    auto polygon_of = [&](const std::vector<Vertex_id>& ids) {
      Polygon_2d out;
      for (Vertex_id v : ids) out.push_back(points[s][v]);
      return out;
    };
    auto rings_of = [&](int level) {
      std::vector<Polygon_2d> out;
      for (const std::vector<Vertex_id>& ids : topology.rings_at_level(level)) out.push_back(polygon_of(ids));
      return out;
    };
    const std::vector<Polygon_2d> input = rings_of(0);
    for (int column = 0; column <= static_cast<int>(shown.size()); ++column) canvas.fit(column, row, input);
    // Coarse triangles first, so that finer ones are drawn on top.
    std::vector<std::size_t> order(triangles.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return triangles[a].level > triangles[b].level; });
    for (std::size_t t : order) {
      const Hierarchy_triangle& tri = triangles[t];
      canvas.polygon(0, row, polygon_of({tri.base[0], tri.detail, tri.base[1]}),
                     "fill=\"" + level_colour(tri.level, levels) + "\" stroke=\"#333\" stroke-width=\"0.3\"");
    }
    canvas.caption(0, row, "shape " + std::to_string(s) + ": triangles by level");
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const int column = static_cast<int>(k) + 1;
      canvas.rings(column, row, input, "fill=\"none\" stroke=\"#bbb\" stroke-width=\"0.6\"");
      canvas.rings(column, row, rings_of(shown[k]),
                   "fill=\"" + level_colour(std::max(shown[k], 1), levels) +
                       "\" fill-opacity=\"0.6\" stroke=\"#111\" stroke-width=\"1\"");
      canvas.caption(column, row, "level " + std::to_string(shown[k]));
    }
  }
  canvas.save(path);
}

}  // namespace polyblend
