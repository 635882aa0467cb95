#include "command_support.h"
#include "shape_files.h"

#include <polyblend/io/poly.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/io/text_file.h>
#include <polyblend/io/wkt.h>
#include <polyblend/pictures/svg.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace polyblend::cli {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void require_kernel(const std::string& kernel) {
  if (kernel != "epick" && kernel != "epeck")
    throw CLI::ValidationError("--kernel", "expected epick or epeck, found '" + kernel + "'");
}

std::string input_mismatch(const Hierarchy_document& doc, const std::vector<std::string>& paths,
                           const std::vector<Polygon_2d>& shapes) {
  if (shapes.size() != doc.points.size())
    return "it has " + std::to_string(doc.points.size()) + " shapes, " + std::to_string(shapes.size()) + " given";
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    if (shapes[s].size() != doc.topology.input_vertex_count())
      return paths[s] + " has " + std::to_string(shapes[s].size()) + " vertices, the hierarchy " +
             std::to_string(doc.topology.input_vertex_count());
    for (std::size_t v = 0; v < shapes[s].size(); ++v) {
      const auto& xy = doc.points[s][v];
      if (!xy[0].rational.empty() || !xy[1].rational.empty() || xy[0].value != shapes[s][v].x ||
          xy[1].value != shapes[s][v].y)
        return "shape " + std::to_string(s) + " differs from " + paths[s] + " at vertex " + std::to_string(v);
    }
  }
  return "";
}

std::string shapes_mismatch(const Hierarchy_document& doc, const std::vector<std::string>& paths,
                            const std::vector<Shape_2d>& shapes) {
  for (std::size_t s = 0; s < shapes.size(); ++s)
    if ((shapes[s].rings.size() > 1 || doc.topology.rings().count() > 1) &&
        !(rings_of(shapes[s]) == doc.topology.rings()))
      return paths[s] + " has rings that differ from the hierarchy's in number, nesting or vertex counts";
  std::vector<Polygon_2d> joined;
  for (const Shape_2d& shape : shapes) joined.push_back(joined_points(shape));
  return input_mismatch(doc, paths, joined);
}

void write_blend_svg(const std::string& path, const std::vector<Polygon_2d>& inputs, const Polygon_2d& blended) {
  std::vector<Shape_2d> shapes;
  for (const Polygon_2d& input : inputs) shapes.push_back(Shape_2d::of_polygon(input));
  write_blend_svg(path, shapes, Shape_2d::of_polygon(blended));
}

void write_blend_svg(const std::string& path, const std::vector<Shape_2d>& inputs, const Shape_2d& blended) {
  Svg_canvas canvas(1, 1, 480);
  std::vector<Polygon_2d> all;
  for (const Shape_2d& input : inputs) all.insert(all.end(), input.rings.begin(), input.rings.end());
  all.insert(all.end(), blended.rings.begin(), blended.rings.end());
  canvas.fit(0, 0, all);
  for (const Shape_2d& input : inputs)
    canvas.rings(0, 0, input.rings, "fill=\"none\" stroke=\"#9aa\" stroke-width=\"1\" stroke-dasharray=\"4 3\"");
  canvas.rings(0, 0, blended.rings, "fill=\"#3b7dd8\" fill-opacity=\"0.35\" stroke=\"#123\" stroke-width=\"2\"");
  canvas.save(path);
}

namespace {

// A polygon or a shape of rings, by the extension of `path`: the writers
// of both take either.
template <class Shape>
void write_blend_file(const std::string& path, const Shape& shape, const std::vector<Shape>& inputs) {
  const std::string extension = extension_of(path);
  if (extension == ".poly")
    write_poly(path, shape);
  else if (extension == ".wkt")
    write_text_file(path, to_wkt(shape) + "\n");
  else if (extension == ".svg")
    write_blend_svg(path, inputs, shape);
  else
    throw CLI::ValidationError("--output", "unknown output format '" + extension + "' (expected .poly, .wkt or .svg)");
}

}  // namespace

void write_polygon(const std::string& path, const Polygon_2d& polygon, const std::vector<Polygon_2d>& inputs) {
  write_blend_file(path, polygon, inputs);
}

void write_shape(const std::string& path, const Shape_2d& shape, const std::vector<Shape_2d>& inputs) {
  write_blend_file(path, shape, inputs);
}

namespace {

// Like the paper's Fig. 2: each input shape with its vertices coloured by group.
void write_groups_svg(const std::string& path, const Spec_morph& session) {
  const auto& inputs = session.shapes();
  Svg_canvas canvas(static_cast<int>(inputs.size()), 1, 320);
  for (std::size_t s = 0; s < inputs.size(); ++s) {
    const int column = static_cast<int>(s);
    canvas.fit(column, 0, {inputs[s]});
    canvas.polygon(column, 0, inputs[s], "fill=\"#f4f4f4\" stroke=\"#555\" stroke-width=\"1\"");
    for (std::size_t g = 0; g < session.spec().groups.size(); ++g)
      for (const Vertex_range& r : session.spec().groups[g].ranges) {
        Polygon_2d run(inputs[s].begin() + r.first, inputs[s].begin() + r.last + 1);
        canvas.polyline(column, 0, run,
                        "fill=\"none\" stroke=\"" + group_colour(session.spec(), g) + "\" stroke-width=\"4\"");
      }
    canvas.caption(column, 0, stem_of(session.spec().shapes[s]));
  }
  canvas.save(path);
}

// The propagated weights: every triangle of the hierarchy (on the mean shape)
// in the mix of the shapes' colours given by its weights at time t.
void write_weights_svg(const std::string& path, Spec_morph& session, double t) {
  const Polygon_2d blended = session.frame(t);
  const Triangle_weights& w = session.triangle_weights();
  const Numeric_hierarchy& h = session.hierarchy();
  const std::size_t n = h.shape_count();
  static const double palette[][3] = {{230, 25, 75}, {60, 180, 75}, {67, 99, 216}, {245, 130, 49}, {145, 30, 180}};
  Svg_canvas canvas(1, 1, 480);
  const Polygon_2d mean = linear_blend(h, std::vector<double>(n, 1.0));
  Polygon_2d all_points;
  for (std::size_t v = 0; v < h.topology().vertex_count(); ++v) {
    Point_2d p;
    for (std::size_t s = 0; s < n; ++s) p = {p.x + h.points(s)[v].x / n, p.y + h.points(s)[v].y / n};
    all_points.push_back(p);
  }
  canvas.fit(0, 0, {mean});
  const auto& triangles = h.topology().triangles();
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    double rgb[3] = {0, 0, 0};
    for (std::size_t s = 0; s < n; ++s)
      for (int c = 0; c < 3; ++c) rgb[c] += w.shape[k * n + s] * palette[s % 5][c];
    char colour[8];
    std::snprintf(colour, sizeof colour, "#%02x%02x%02x", static_cast<int>(rgb[0]), static_cast<int>(rgb[1]),
                  static_cast<int>(rgb[2]));
    const Hierarchy_triangle& tri = triangles[k];
    canvas.polygon(0, 0, {all_points[tri.base[0]], all_points[tri.detail], all_points[tri.base[1]]},
                   std::string("fill=\"") + colour + "\" fill-opacity=\"0.5\" stroke=\"none\"");
  }
  canvas.polygon(0, 0, mean, "fill=\"none\" stroke=\"#222\" stroke-width=\"1\"");
  canvas.caption(0, 0, "triangle weights at t = " + format_double(t) + " (colours: shapes in order)");
  canvas.save(path);
}

// A share as a percentage with one decimal; "<0.1%" rather than "0.0%".
std::string percent(double share) {
  if (share < 0.0005) return "<0.1%";
  char text[16];
  std::snprintf(text, sizeof text, "%.1f%%", 100 * share);
  return text;
}

}  // namespace

bool report_repair(const Repair_report& r, const std::string& what) {
  if (r.root_degenerate)
    std::cerr << "polyblend: note: " << what << ": the blended root triangle was flat; it took the heaviest shape's\n";
  if (r.drops_forced > 0)
    std::cerr << "polyblend: note: " << what << ": " << r.drops_forced
              << " refinement vertices could not be dropped at their levels\n";
  if (r.pull_toward_heaviest_shape > 0)
    std::cerr << "polyblend: note: " << what << ": " << r.vertices_pulled_toward_heaviest_shape
              << " vertices of the output were pulled " << percent(r.pull_toward_heaviest_shape)
              << " toward the heaviest shape to make it simple\n";
  if (r.largest_move > 0.01)
    std::cerr << "polyblend: note: " << what << ": the repair moved a vertex by " << percent(r.largest_move)
              << " of the size of the plain blend\n";
  if (!r.placed)
    std::cerr << "polyblend: note: " << what
              << ": moved into place, the repaired blend touched itself in doubles; it is left where the paper's "
                 "placement puts it\n";
  if (r.simple) return true;
  std::cerr << "polyblend: warning: " << what
            << " is not simple after repair (doc/blending.md, Self-intersection repair)\n";
  return false;
}

namespace {

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error))
    return std::filesystem::equivalent(a, b, error);
  return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error);
}

}  // namespace

void create_directories(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw File_error(dir + ": cannot create the directory: " + error.message());
}

const CLI::Validator existing_shape_file(
    [](std::string& name) { return CLI::ExistingFile(split_shape_file_name(name).file); }, "FILE");

void refuse_overwriting(const std::vector<Output_file>& outputs, const std::vector<std::string>& inputs) {
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const Output_file& out = outputs[k];
    if (out.path.empty()) continue;
    for (const std::string& input : inputs)
      if (same_file(out.path, split_shape_file_name(input).file))
        throw CLI::ValidationError(out.flag, "'" + out.path + "' is the input " + input +
                                                 "; writing it would destroy it (choose another output)");
    for (std::size_t j = 0; j < k; ++j)
      if (!outputs[j].path.empty() && same_file(out.path, outputs[j].path))
        throw CLI::ValidationError(
            out.flag, "'" + out.path + "' is also the file of " + outputs[j].flag + "; give each output its own file");
  }
}

std::vector<std::string> spec_inputs(const std::string& spec_path, const Spec_morph& session) {
  std::vector<std::string> inputs{spec_path};
  inputs.insert(inputs.end(), session.spec().shapes.begin(), session.spec().shapes.end());
  return inputs;
}

std::vector<Output_file> Picture_flags::outputs() const {
  return {{"--groups-svg", groups_svg}, {"--weights-svg", weights_svg}};
}

void Picture_flags::add_to(CLI::App* sub) {
  sub->add_option("--groups-svg", groups_svg, "Draw the input shapes with their vertices coloured by group");
  sub->add_option("--weights-svg", weights_svg, "Draw the triangles coloured by their propagated weights");
}

void Picture_flags::write(Spec_morph& session, double t) const {
  if (!groups_svg.empty()) write_groups_svg(groups_svg, session);
  if (!weights_svg.empty()) write_weights_svg(weights_svg, session, t);
}

}  // namespace polyblend::cli
