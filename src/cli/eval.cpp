// polyblend eval: the quality of a morph through the shapes, for the linear
// blend, the hierarchical blend and the hierarchical blend with repair.
#include "commands.h"
#include "shape_files.h"

#include <polyblend/Blender.h>
#include <polyblend/Compatible_hierarchy_2.h>
#include <polyblend/check_simple.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>

namespace polyblend::cli {

namespace {

double signed_area(const Polygon_2d& p) {
  double twice = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i)
    twice += p[i].x * p[(i + 1) % n].y - p[(i + 1) % n].x * p[i].y;
  return 0.5 * twice;
}

struct Quality {
  std::size_t frames = 0, simple = 0;
  double drift_sum = 0, worst_drift = 0;

  // The area drift: how far the blend's area is from the weighted mean of
  // the input areas, relative to that mean.
  void add(const Polygon_2d& blend, const std::vector<double>& w, const std::vector<double>& areas) {
    double mean = 0;
    for (std::size_t s = 0; s < w.size(); ++s) mean += w[s] * areas[s];
    const double drift = std::fabs(signed_area(blend) - mean) / std::fabs(mean);
    ++frames;
    simple += check_simple(blend).simple;
    drift_sum += drift;
    worst_drift = std::max(worst_drift, drift);
  }
};

struct Eval_command {
  std::vector<std::string> inputs;
  std::size_t frames = 101;
  bool no_size_restriction = false;

  int run() const {
    const std::vector<Polygon_2d> shapes = read_shapes(inputs);
    using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<std::vector<Epick::Point_2>> points;
    for (const Polygon_2d& shape : shapes) {
      points.emplace_back();
      for (const Point_2d& p : shape) points.back().emplace_back(p.x, p.y);
    }
    Compatible_hierarchy_options options;
    options.size_restriction = !no_size_restriction;
    const Numeric_hierarchy h =
        naming_files(inputs, [&] { return make_numeric_hierarchy(Compatible_hierarchy_2<>(points, options)); });
    std::vector<double> areas;
    for (const Polygon_2d& shape : shapes) areas.push_back(signed_area(shape));
    Blender plain(h), repaired(h, Blender_options{true});
    Quality linear, hierarchical, with_repair;
    for (std::size_t k = 0; k < frames; ++k) {
      const std::vector<double> w = morph_through_shapes(shapes.size(), k, frames);
      linear.add(linear_blend(h, w), w, areas);
      hierarchical.add(plain.blend(w), w, areas);
      with_repair.add(repaired.blend(w), w, areas);
    }
    std::cout << "| method | simple frames | mean area drift | worst area drift |\n|---|---|---|---|\n";
    const auto row = [](const char* name, const Quality& q) {
      std::printf("| %s | %zu / %zu | %.2f%% | %.2f%% |\n", name, q.simple, q.frames, 100 * q.drift_sum / q.frames,
                  100 * q.worst_drift);
    };
    row("linear", linear);
    row("hierarchical", hierarchical);
    row("hierarchical + repair", with_repair);
    return success;
  }
};

}  // namespace

void add_eval(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Eval_command>();
  CLI::App* sub = app.add_subcommand(
      "eval", "Quality of a morph through the shapes: simple frames and area drift, linear against hierarchical");
  sub->add_option("shapes", cmd->inputs, "Corresponding shapes (.poly, .wkt, .svg), at least 2")
      ->required()
      ->expected(2, -1)
      ->check(CLI::ExistingFile);
  sub->add_option("--frames", cmd->frames, "Frames of the morph (default 101)")->check(CLI::Range(2, 100000));
  sub->add_flag("--no-size-restriction", cmd->no_size_restriction, "Build the hierarchy without the size restriction");
  sub->callback([cmd, &exit_code] { exit_code = cmd->run(); });
}

}  // namespace polyblend::cli
