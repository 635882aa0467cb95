#include "commands.h"
#include "session.h"
#include "shape_files.h"

#include <polyblend/handover.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/base/check_simple.h>
#include <polyblend/io/blend_spec.h>
#include <polyblend/pictures/png.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/poly.h>
#include <polyblend/pictures/svg.h>
#include <polyblend/io/text_file.h>
#include <polyblend/io/wkt.h>
#include <polyblend/base/limits.h>
#include <polyblend/hierarchy/verify_hierarchy.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace polyblend::cli {

namespace {

// ----- shared helpers --------------------------------------------------------

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void require_kernel(const std::string& kernel) {
  if (kernel != "epick" && kernel != "epeck")
    throw CLI::ValidationError("--kernel", "expected epick or epeck, found '" + kernel + "'");
}

// ----- polyblend hierarchy ------------------------------------------------------

struct Hierarchy_command {
  std::vector<std::string> inputs;
  std::string output;
  std::string svg;
  std::string kernel = "epick";
  Construction_flags construction;

  template <class Traits>
  int run() const {
    const std::vector<Polygon_2d> shapes = read_shapes(inputs);
    const auto start = std::chrono::steady_clock::now();
    const Compatible_hierarchy_2<Traits> h = build<Traits>(inputs, shapes, construction);
    const double seconds = seconds_since(start);
    write_hierarchy_json(output, to_document(h));
    if (!svg.empty()) write_levels_svg(svg, h.topology(), to_double_points(h));
    const Hierarchy_topology& t = h.topology();
    std::cout << "shapes " << h.shape_count() << ", vertices " << t.input_vertex_count() << ", triangles "
              << t.triangles().size() << ", levels " << t.level_count() << ", inserted vertices "
              << t.inserted_vertex_count() << " (size " << h.statistics().size_refinement_vertices << ", forced "
              << h.statistics().forced_refinement_vertices << "), d_max " << std::setprecision(4)
              << h.statistics().d_max << (h.statistics().size_budget_exhausted ? " (size budget spent)" : "") << ", " << std::fixed << std::setprecision(3) << seconds << " s\n";
    return success;
  }
};

void add_hierarchy(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Hierarchy_command>();
  CLI::App* sub = app.add_subcommand("hierarchy", "Build the compatible hierarchies of corresponding shapes");
  sub->add_option("shapes", cmd->inputs, "Input shapes (.poly), all with the same vertex count")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", cmd->output, "Hierarchy JSON to write")->required();
  sub->add_option("--svg", cmd->svg, "Also draw the levels and triangles as SVG");
  sub->add_option("--kernel", cmd->kernel, "epick (exact predicates, the default) or epeck (exact constructions too)");
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] {
    require_kernel(cmd->kernel);
    exit_code = cmd->kernel == "epeck" ? cmd->run<Epeck_hierarchy_traits>() : cmd->run<Epick_hierarchy_traits>();
  });
}

// Why level 0 of a hierarchy file is not exactly the given shapes (empty when it is).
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

// ----- polyblend verify ----------------------------------------------------------

struct Verify_command {
  std::string hierarchy;
  std::vector<std::string> inputs;
  std::string kernel;

  template <class Traits>
  int run(const Hierarchy_document& doc) const {
    const auto points = naming_files({hierarchy}, [&] { return points_of<Traits>(doc); });
    if (!inputs.empty()) {
      const std::string mismatch = input_mismatch(doc, inputs, read_shapes(inputs));
      if (!mismatch.empty()) {
        std::cout << hierarchy << ": invalid: " << mismatch << '\n';
        return failure;
      }
    }
    const Verification_result result = verify_hierarchy<Traits>(doc.topology, points);
    if (!result) {
      std::cout << hierarchy << ": invalid: " << result.message() << '\n';
      return failure;
    }
    std::cout << hierarchy << ": valid (" << doc.points.size() << " shapes, " << doc.topology.triangles().size()
              << " triangles, " << result.level_count << " levels; CGAL is_simple checked "
              << result.levels_checked_independently << " of " << result.level_count + 1 << " level polygons)\n";
    return success;
  }

};

void add_verify(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Verify_command>();
  CLI::App* sub = app.add_subcommand("verify", "Check a hierarchy JSON exactly (exit 0 valid, 1 invalid, 2 unreadable)");
  sub->add_option("hierarchy", cmd->hierarchy, "Hierarchy JSON")->required()->check(CLI::ExistingFile);
  sub->add_option("shapes", cmd->inputs, "The input shapes it must start from (optional)")->check(CLI::ExistingFile);
  sub->add_option("--kernel", cmd->kernel, "epick or epeck (default: epeck when the file has rational coordinates)");
  sub->callback([cmd, &exit_code] {
    if (!cmd->kernel.empty()) require_kernel(cmd->kernel);
    const Hierarchy_document doc = read_hierarchy_json(cmd->hierarchy);
    const bool exact = cmd->kernel.empty() ? doc.has_rational_coordinates() : cmd->kernel == "epeck";
    exit_code = exact ? cmd->run<Epeck_hierarchy_traits>(doc) : cmd->run<Epick_hierarchy_traits>(doc);
  });
}

// ----- polyblend blend -------------------------------------------------------------

// The inputs faintly, the blend boldly.
void write_blend_svg(const std::string& path, const std::vector<Polygon_2d>& inputs, const Polygon_2d& blended) {
  Svg_canvas canvas(1, 1, 480);
  std::vector<Polygon_2d> all = inputs;
  all.push_back(blended);
  canvas.fit(0, 0, all);
  for (const Polygon_2d& input : inputs)
    canvas.polygon(0, 0, input, "fill=\"none\" stroke=\"#9aa\" stroke-width=\"1\" stroke-dasharray=\"4 3\"");
  canvas.polygon(0, 0, blended, "fill=\"#3b7dd8\" fill-opacity=\"0.35\" stroke=\"#123\" stroke-width=\"2\"");
  canvas.save(path);
}

void write_polygon(const std::string& path, const Polygon_2d& polygon, const std::vector<Polygon_2d>& inputs) {
  const std::string extension = extension_of(path);
  if (extension == ".poly")
    write_poly(path, polygon);
  else if (extension == ".wkt")
    write_text_file(path, to_wkt(polygon) + "\n");
  else if (extension == ".svg")
    write_blend_svg(path, inputs, polygon);
  else
    throw CLI::ValidationError("--output", "unknown output format '" + extension + "' (expected .poly, .wkt or .svg)");
}

// ----- specs: groups, weights over time ---------------------------------------------

// Like the paper's Fig. 2: each input shape with its vertices coloured by group.
void write_groups_svg(const std::string& path, const Spec_session& session) {
  const auto& inputs = session.inputs();
  Svg_canvas canvas(static_cast<int>(inputs.size()), 1, 320);
  for (std::size_t s = 0; s < inputs.size(); ++s) {
    const int column = static_cast<int>(s);
    canvas.fit(column, 0, {inputs[s]});
    canvas.polygon(column, 0, inputs[s], "fill=\"#f4f4f4\" stroke=\"#555\" stroke-width=\"1\"");
    for (std::size_t g = 0; g < session.spec().groups.size(); ++g)
      for (const Vertex_range& r : session.spec().groups[g].ranges) {
        Polygon_2d run(inputs[s].begin() + r.first, inputs[s].begin() + r.last + 1);
        canvas.polyline(column, 0, run, "fill=\"none\" stroke=\"" + group_colour(session.spec(), g) + "\" stroke-width=\"4\"");
      }
    canvas.caption(column, 0, stem_of(session.spec().shapes[s]));
  }
  canvas.save(path);
}

// The propagated weights: every triangle of the hierarchy (on the mean shape)
// in the mix of the shapes' colours given by its weights at time t.
void write_weights_svg(const std::string& path, Spec_session& session, double t) {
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

// Says on standard error what the repair of `what` had to do beyond pulling
// vertices back; false when the output is not simple.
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
  if (!r.placed)
    std::cerr << "polyblend: note: " << what
              << ": moved into place, the repaired blend touched itself in doubles; it is left where the paper's "
                 "placement puts it\n";
  if (r.simple) return true;
  std::cerr << "polyblend: warning: " << what
            << " is not simple after repair (doc/blending.md, Self-intersection repair)\n";
  return false;
}

struct Picture_flags {
  std::string groups_svg, weights_svg;
  void add_to(CLI::App* sub) {
    sub->add_option("--groups-svg", groups_svg, "Draw the input shapes with their vertices coloured by group");
    sub->add_option("--weights-svg", weights_svg, "Draw the triangles coloured by their propagated weights");
  }
  void write(Spec_session& session, double t) const {
    if (!groups_svg.empty()) write_groups_svg(groups_svg, session);
    if (!weights_svg.empty()) write_weights_svg(weights_svg, session, t);
  }
};

struct Blend_command {
  std::vector<std::string> inputs;
  std::string spec;
  double t = 0;
  Picture_flags pictures;
  std::string hierarchy;
  std::vector<double> weights;
  bool scale = false;
  Blend_flags blending;
  std::string method = "hierarchical";
  std::string output;
  Construction_flags construction;

  // The numeric hierarchy from the file (checked exactly first) or built.
  Numeric_hierarchy numeric_hierarchy(const std::vector<Polygon_2d>& shapes) const {
    if (hierarchy.empty()) return make_numeric_hierarchy(build<Epick_hierarchy_traits>(inputs, shapes, construction));
    const Hierarchy_document doc = read_hierarchy_json(hierarchy);
    if (!inputs.empty()) {
      const std::string mismatch = input_mismatch(doc, inputs, shapes);
      if (!mismatch.empty()) throw File_error(hierarchy + ": does not belong to the given shapes: " + mismatch);
    }
    const Verification_result check =
        doc.has_rational_coordinates()
            ? verify_hierarchy<Epeck_hierarchy_traits>(doc.topology, points_of<Epeck_hierarchy_traits>(doc))
            : verify_hierarchy<Epick_hierarchy_traits>(doc.topology, points_of<Epick_hierarchy_traits>(doc));
    if (!check) throw File_error(hierarchy + ": not a valid hierarchy: " + check.message());
    std::vector<Polygon_2d> points;
    for (const auto& shape : doc.points) {
      points.emplace_back();
      for (const auto& xy : shape) points.back().push_back({xy[0].value, xy[1].value});
    }
    return Numeric_hierarchy(doc.topology, std::move(points));
  }

  int run_spec() const {
    if (!inputs.empty() || !hierarchy.empty() || !weights.empty())
      throw CLI::ValidationError("--spec", "a spec names its own shapes and weights; give no shapes, --hierarchy or --weights");
    Spec_session session(spec, construction, blending.options);
    write_polygon(output, session.frame(t), session.inputs());
    pictures.write(session, t);
    return report_repair(session.repair_report(), "the blend") ? success : failure;
  }

  int run() const {
    if (!spec.empty()) return run_spec();
    if (inputs.empty() && hierarchy.empty()) throw CLI::ValidationError("shapes", "give the shapes, a --hierarchy, or both");
    const std::vector<Polygon_2d> shapes = hierarchy.empty() ? shapes_to_blend(inputs) : read_shapes(inputs);
    const Numeric_hierarchy h = numeric_hierarchy(shapes);
    std::vector<double> w = weights;
    if (w.empty()) w.assign(h.shape_count(), 1.0);
    if (blending.options.repair && method == "linear")
      throw CLI::ValidationError("--repair", "repair works on hierarchical blends only");
    Polygon_2d blended;
    Blender blender(h, blending.options);
    try {
      blended = method == "linear" ? linear_blend(h, w) : blender.blend(w, scale);
    } catch (const Invalid_input& e) {
      throw CLI::ValidationError("--weights", e.what());
    }
    std::vector<Polygon_2d> originals;
    for (std::size_t s = 0; s < h.shape_count(); ++s)
      originals.emplace_back(h.points(s).begin(), h.points(s).begin() + h.input_vertex_count());
    write_polygon(output, blended, originals);
    return report_repair(blender.repair_report(), "the blend") ? success : failure;
  }
};

void add_blend(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Blend_command>();
  CLI::App* sub = app.add_subcommand("blend", "Blend corresponding shapes with one weight per shape");
  sub->add_option("shapes", cmd->inputs,
                  "Input shapes (.poly, .wkt, .svg; of different vertex counts, corresponded by arc length); optional "
                  "with --hierarchy")
      ->check(CLI::ExistingFile);
  sub->add_option("--hierarchy", cmd->hierarchy, "Use this hierarchy JSON instead of building one")->check(CLI::ExistingFile);
  sub->add_option("--spec", cmd->spec, "A blend spec (groups, weights, keyframes; doc/weights.md)")->check(CLI::ExistingFile);
  sub->add_option("--t", cmd->t, "With --spec: the time of the frame, in [0, 1] (default 0)")->check(CLI::Range(0.0, 1.0));
  cmd->pictures.add_to(sub);
  sub->add_option("-w,--weights", cmd->weights, "One weight per shape, e.g. 0.5,0.3,0.2 (default: equal)")->delimiter(',');
  sub->add_flag("--scale", cmd->scale, "Scale every triangle to its current edge (paper Eq. 2 with w_s = 1)");
  cmd->blending.add_to(sub);
  sub->add_option("--method", cmd->method, "hierarchical (default) or linear (weighted vertex average)")
      ->check(CLI::IsMember({"hierarchical", "linear"}));
  sub->add_option("-o,--output", cmd->output, "Output: .poly, .wkt or .svg (the inputs faint, the blend bold)")->required();
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] { exit_code = cmd->run(); });
}

// ----- polyblend morph ----------------------------------------------------------------

// A terminal progress bar; silent when standard error is not a terminal.
class Progress_bar {
 public:
  explicit Progress_bar(std::size_t total) : total_(total), shown_(isatty(STDERR_FILENO)) {}
  void step(std::size_t done) const {
    if (!shown_) return;
    const int width = 40, filled = static_cast<int>(width * done / std::max<std::size_t>(total_, 1));
    std::fprintf(stderr, "\r[%s%s] %zu/%zu frames", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), done, total_);
    if (done == total_) std::fputc('\n', stderr);
  }

 private:
  std::size_t total_;
  bool shown_;
};

// "frames/%04d.png" with frame k.
std::string numbered(const std::string& pattern, std::size_t k) {
  char buffer[4096];
  std::snprintf(buffer, sizeof buffer, pattern.c_str(), static_cast<int>(k));
  return buffer;
}

struct Morph_command {
  std::string spec_path;
  std::string output;
  std::size_t strip = 0;
  std::size_t frames = 0;
  Blend_flags blending;
  Picture_flags pictures;
  Construction_flags construction;

  int run() const {
    Spec_session session(spec_path, construction, blending.options);
    const std::string target = output.empty() ? session.spec().output : output;
    if (target.empty()) throw CLI::ValidationError("--output", "give -o (the spec names no output)");
    std::size_t count = strip ? strip : frames ? frames : session.spec().frames;
    if (count < 2) count = 2;
    const bool numbered_files = target.find('%') != std::string::npos;
    const std::string extension = extension_of(target);
    if (numbered_files && extension != ".svg" && extension != ".png")
      throw CLI::ValidationError("--output", "numbered frames must be .svg or .png, not '" + extension + "'");
    if (!numbered_files && extension != ".svg")
      throw CLI::ValidationError("--output", "a morph goes to an animated .svg or to numbered frames (frames/%04d.png)");
    std::vector<Polygon_2d> all;
    const Progress_bar bar(count);
    bool all_simple = true;
    for (std::size_t k = 0; k < count; ++k) {
      all.push_back(session.frame(static_cast<double>(k) / static_cast<double>(count - 1)));
      all_simple &= report_repair(session.repair_report(), "frame " + std::to_string(k));
      bar.step(k + 1);
    }
    std::vector<Polygon_2d> view = session.inputs();
    view.insert(view.end(), all.begin(), all.end());
    if (numbered_files) {
      for (std::size_t k = 0; k < count; ++k) {
        const std::string file = numbered(target, k);
        if (extension == ".png")
          write_png(file, session.inputs(), all[k], view);
        else
          write_blend_svg(file, session.inputs(), all[k]);
      }
    } else if (strip) {
      write_strip_svg(target, all, view);
    } else {
      write_animated_svg(target, all, session.inputs(), 4.0);
    }
    pictures.write(session, 0.0);
    std::cout << "morph: " << count << " frames -> " << target << '\n';
    return all_simple ? success : failure;
  }

  // A film strip like the paper's Fig. 11-13, every frame framed alike.
  static void write_strip_svg(const std::string& path, const std::vector<Polygon_2d>& frames,
                              const std::vector<Polygon_2d>& view) {
    Svg_canvas canvas(static_cast<int>(frames.size()), 1, 160);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const int column = static_cast<int>(k);
      canvas.fit(column, 0, view);
      canvas.polygon(column, 0, frames[k], "fill=\"#3b7dd8\" fill-opacity=\"0.4\" stroke=\"#123\" stroke-width=\"1.5\"");
      canvas.caption(column, 0, "t = " + format_double(std::round(100.0 * k / (frames.size() - 1)) / 100));
    }
    canvas.save(path);
  }
};

void add_morph(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Morph_command>();
  CLI::App* sub = app.add_subcommand("morph", "Render the frames of a spec over time t in [0, 1]");
  sub->add_option("spec", cmd->spec_path, "The spec (doc/weights.md)")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", cmd->output,
                  "morph.svg (animated), frames/%04d.svg or frames/%04d.png (default: the spec's output)");
  // Every frame is kept until the output is written, so the count is capped.
  const CLI::Range frame_count(std::size_t{1}, max_frames);
  sub->add_option("--frames", cmd->frames, "Number of frames (default: the spec's)")->check(frame_count);
  sub->add_option("--strip", cmd->strip, "Write a film strip of N frames to the .svg output instead")->check(frame_count);
  cmd->blending.add_to(sub);
  cmd->pictures.add_to(sub);
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] { exit_code = cmd->run(); });
}

// ----- polyblend check ----------------------------------------------------------------

void add_check(CLI::App& app, int& exit_code) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  CLI::App* sub = app.add_subcommand("check", "Check exactly that polygons are simple (exit 0 all simple, 1 not, 2 unreadable)");
  sub->add_option("shapes", *inputs, "Polygons (.poly)")->required()->check(CLI::ExistingFile);
  sub->callback([inputs, &exit_code] {
    const std::vector<Polygon_2d> shapes = read_shapes(*inputs);
    exit_code = success;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      const Simplicity_report report = check_simple(shapes[s]);
      std::cout << (*inputs)[s] << ": " << (report ? "simple" : "not simple: " + report.reason) << '\n';
      if (!report) exit_code = failure;
    }
  });
}

// ----- polyblend distance and stats ------------------------------------------------

void add_distance(CLI::App& app, int& exit_code) {
  struct Options {
    std::vector<std::string> inputs;
    bool details = false;
  };
  auto cmd = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("distance", "Turning-function distance of two shapes (Arkin et al. 1991)");
  sub->add_option("shapes", cmd->inputs, "Two shapes (.poly)")->required()->expected(2)->check(CLI::ExistingFile);
  sub->add_flag("--details", cmd->details, "Also print the optimal shift and rotation");
  sub->callback([cmd, &exit_code] {
    const std::vector<Polygon_2d> shapes = read_shapes(cmd->inputs);
    const Turning_distance_result r = naming_files(cmd->inputs, [&] { return turning_function_distance_details(shapes[0], shapes[1]); });
    std::cout << format_double(r.distance) << '\n';
    if (cmd->details) std::cout << "shift " << format_double(r.shift) << "\nrotation " << format_double(r.rotation) << '\n';
    exit_code = success;
  });
}


void add_stats(CLI::App& app, int& exit_code) {
  struct Options {
    std::vector<std::string> inputs;
    Construction_flags construction;
  };
  auto cmd = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("stats", "Levels, triangles and inserted vertices for a set and each pair (paper Table 1)");
  sub->add_option("shapes", cmd->inputs, "Two or more shapes (.poly)")->required()->check(CLI::ExistingFile);
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] {
    if (cmd->inputs.size() < 2) throw CLI::ValidationError("shapes", "give at least two shapes");
    const std::vector<Polygon_2d> shapes = read_shapes(cmd->inputs);
    std::cout << std::left << std::setw(48) << "shapes" << std::right << std::setw(8) << "levels" << std::setw(11)
              << "triangles" << std::setw(10) << "inserted" << std::setw(9) << "d_max" << '\n';
    auto row = [&](const std::vector<std::size_t>& members) {
      std::vector<std::string> paths;
      std::vector<Polygon_2d> subset;
      std::string label;
      for (std::size_t m : members) {
        paths.push_back(cmd->inputs[m]);
        subset.push_back(shapes[m]);
        label += (label.empty() ? "" : " + ") + stem_of(cmd->inputs[m]);
      }
      const auto h = build<Epick_hierarchy_traits>(paths, subset, cmd->construction);
      std::ostringstream d;
      d << std::fixed << std::setprecision(3) << h.statistics().d_max;
      std::cout << std::left << std::setw(48) << label << std::right << std::setw(8) << h.level_count() << std::setw(11)
                << h.topology().triangles().size() << std::setw(10) << h.topology().inserted_vertex_count()
                << std::setw(9) << d.str() << '\n';
    };
    std::vector<std::size_t> all(shapes.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    row(all);
    if (shapes.size() > 2)
      for (std::size_t a = 0; a < shapes.size(); ++a)
        for (std::size_t b = a + 1; b < shapes.size(); ++b) row({a, b});
    exit_code = success;
  });
}

}  // namespace

void add_commands(CLI::App& app, int& exit_code) {
  add_hierarchy(app, exit_code);
  add_verify(app, exit_code);
  add_blend(app, exit_code);
  add_morph(app, exit_code);
  add_check(app, exit_code);
  add_distance(app, exit_code);
  add_stats(app, exit_code);
  add_resample(app, exit_code);
  add_eval(app, exit_code);
  add_view(app, exit_code);
}

}  // namespace polyblend::cli
