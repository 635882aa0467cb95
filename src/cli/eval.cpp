// polyblend eval: the quality of a morph through the shapes, for the linear
// blend, the hierarchical blend and the hierarchical blend with repair
// (doc/quality.md).
#include "command_support.h"
#include "commands.h"
#include "session.h"
#include "shape_files.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/base/limits.h>
#include <polyblend/base/numbers.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/poly.h>
#include <polyblend/pictures/svg.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace polyblend::cli {

namespace {

// The weighted mean of one measure of the input shapes.
double weighted_mean(const std::vector<double>& w, const std::vector<double>& values) {
  double mean = 0;
  for (std::size_t s = 0; s < w.size(); ++s) mean += w[s] * values[s];
  return mean;
}

// The distances between corresponding vertices of `b` and of `a` moved by `m`.
std::vector<double> moved_distances(const Polygon_2d& a, const Rigid_motion& m, const Polygon_2d& b) {
  std::vector<double> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Point_2d p = m(a[i]);
    out.push_back(std::hypot(p.x - b[i].x, p.y - b[i].y));
  }
  return out;
}

// The inputs' measures that a frame is compared with.
struct Inputs {
  std::vector<double> areas, turning, diagonals;
  explicit Inputs(const std::vector<Polygon_2d>& shapes) {
    for (const Polygon_2d& shape : shapes) {
      areas.push_back(signed_area(shape));
      turning.push_back(absolute_turning(shape));
      diagonals.push_back(bounding_box_diagonal(shape));
    }
  }
};

// Sums and maxima over the frames of one method.
struct Quality {
  std::size_t frames = 0, simple = 0;
  double drift_sum = 0, worst_drift = 0;
  double deviation_sum = 0, worst_deviation = 0;  // from the linear blend, after alignment, per diagonal
  double wiggle_sum = 0, worst_wiggle = 0;        // absolute turning over the inputs' weighted mean
  double worst_rotation = 0;                      // against the linear blend, in degrees
  double moved_sum = 0, worst_pulled = 0;         // the repair's: RMS displacement per diagonal, share pulled
  std::size_t unplaced = 0;                       // repaired frames the placement could not move simply

  void add(const Polygon_2d& blend, const Polygon_2d& linear, const std::vector<double>& w, const Inputs& in) {
    const double area = weighted_mean(w, in.areas), diagonal = weighted_mean(w, in.diagonals);
    const double drift = std::fabs(signed_area(blend) - area) / std::fabs(area);
    ++frames;
    simple += check_simple(blend).simple;
    drift_sum += drift;
    worst_drift = std::max(worst_drift, drift);
    const Rigid_motion fit = rigid_fit(blend, linear);
    const std::vector<double> d = moved_distances(blend, fit, linear);
    double sum = 0;
    for (double x : d) sum += x;
    deviation_sum += sum / static_cast<double>(d.size()) / diagonal;
    worst_deviation = std::max(worst_deviation, *std::max_element(d.begin(), d.end()) / diagonal);
    const double wiggle = absolute_turning(blend) / weighted_mean(w, in.turning);
    wiggle_sum += wiggle;
    worst_wiggle = std::max(worst_wiggle, wiggle);
    worst_rotation = std::max(worst_rotation, std::fabs(fit.angle()) * 180 / pi);
  }

  // The repaired output against the unrepaired blend of the same frame.
  void add_repair(const Polygon_2d& repaired, const Polygon_2d& plain, const Repair_report& report,
                  const std::vector<double>& w, const Inputs& in) {
    double squares = 0;
    for (std::size_t i = 0; i < plain.size(); ++i)
      squares += std::pow(repaired[i].x - plain[i].x, 2) + std::pow(repaired[i].y - plain[i].y, 2);
    moved_sum += std::sqrt(squares / static_cast<double>(plain.size())) / weighted_mean(w, in.diagonals);
    worst_pulled = std::max(worst_pulled, static_cast<double>(report.vertices_pulled_toward_heaviest_shape) /
                                              static_cast<double>(plain.size()));
    unplaced += !report.placed;
  }

  void print(const char* name, bool repaired) const {
    const double count = static_cast<double>(frames);
    std::printf("| %s | %zu / %zu | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.3f | %.3f | %.2f |", name, simple, frames,
                100 * drift_sum / count, 100 * worst_drift, 100 * deviation_sum / count, 100 * worst_deviation,
                wiggle_sum / count, worst_wiggle, worst_rotation);
    if (repaired)
      std::printf(" %.3f%% | %.1f%% | %zu |\n", 100 * moved_sum / count, 100 * worst_pulled, unplaced);
    else
      std::printf(" | | |\n");
  }
};

struct Eval_command {
  std::vector<std::string> inputs;
  std::size_t frames = 101;
  std::string strip;
  Construction_flags construction;
  Blend_flags blending;

  // A film strip of seven frames of the morph: linear, hierarchical with the
  // chosen settings, and the paper's blend and placement.
  void write_strip(const Numeric_hierarchy& h, const std::vector<Polygon_2d>& shapes) const {
    constexpr int columns = 7;
    Blender_options paper_options;
    paper_options.triangle_blend = Triangle_blend::paper;
    paper_options.placement = Placement::paper;
    Blender chosen(h, blending.options), paper(h, paper_options);
    Svg_canvas canvas(columns, 3, 150);
    const char* const names[] = {"linear", "hierarchical", "paper"};
    const char* const fills[] = {"#999999", "#3b7dd8", "#d8763b"};
    for (int c = 0; c < columns; ++c) {
      const std::size_t k = static_cast<std::size_t>(c) * (frames - 1) / (columns - 1);
      const std::vector<double> w = morph_through_shapes(shapes.size(), k, frames);
      const Polygon_2d rows[] = {linear_blend(h, w), chosen.blend(w), paper.blend(w)};
      std::vector<Polygon_2d> view = shapes;
      view.insert(view.end(), std::begin(rows), std::end(rows));
      for (int r = 0; r < 3; ++r) {
        canvas.fit(c, r, view);
        canvas.polygon(c, r, rows[r], std::string("fill=\"") + fills[r] + "\" fill-opacity=\"0.5\" stroke=\"#123\"");
        canvas.caption(c, r, std::string(names[r]) + " " + format_double(std::round(100.0 * k / (frames - 1)) / 100));
      }
    }
    canvas.save(strip);
  }

  int run() const {
    refuse_overwriting({{"--strip", strip}}, inputs);
    const std::vector<Polygon_2d> shapes = shapes_to_blend(inputs);
    const Numeric_hierarchy h = make_numeric_hierarchy(build<Epick_hierarchy_traits>(inputs, shapes, construction));
    const Inputs in(shapes);
    Blender_options repairing = blending.options;
    repairing.repair = true;
    Blender plain(h, blending.options), repaired(h, repairing);
    Quality linear, hierarchical, with_repair;
    for (std::size_t k = 0; k < frames; ++k) {
      const std::vector<double> w = morph_through_shapes(shapes.size(), k, frames);
      const Polygon_2d straight = linear_blend(h, w), blend = plain.blend(w);
      linear.add(straight, straight, w, in);
      hierarchical.add(blend, straight, w, in);
      const Polygon_2d& fixed = repaired.blend(w);
      with_repair.add(fixed, straight, w, in);
      with_repair.add_repair(fixed, blend, repaired.repair_report(), w, in);
    }
    std::cout << "| method | simple frames | mean area drift | worst area drift | mean deviation | worst deviation "
                 "| mean wiggle | worst wiggle | worst rotation (degrees) | repair moved (RMS) "
                 "| most pulled by the last resort | frames left unplaced |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    linear.print("linear", false);
    hierarchical.print("hierarchical", false);
    with_repair.print("hierarchical + repair", true);
    if (!strip.empty()) write_strip(h, shapes);
    return success;
  }
};

}  // namespace

void add_eval(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Eval_command>();
  CLI::App* sub = app.add_subcommand(
      "eval", "Quality of a morph through the shapes: linear against hierarchical, with and without repair");
  sub->add_option(
         "shapes", cmd->inputs,
         "Corresponding shapes (.poly, .wkt, .svg, .dat; icon.svg#id or icon.svg#N picks one outline), at least 2")
      ->required()
      ->expected(2, -1)
      ->check(existing_shape_file);
  sub->add_option("--frames", cmd->frames, "Frames of the morph (default 101)")
      ->check(CLI::Range(std::size_t{2}, max_frames));
  sub->add_option("--strip", cmd->strip,
                  "Also draw seven frames of linear, hierarchical and paper blends to this .svg");
  cmd->construction.add_to(sub);
  cmd->blending.add_to(sub, false);
  sub->callback([cmd, &exit_code] { exit_code = cmd->run(); });
}

}  // namespace polyblend::cli
