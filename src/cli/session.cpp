#include "session.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

namespace polyblend::cli {

namespace {

bool quiet = false;

}  // namespace

bool progress_shown() { return !quiet && isatty(STDERR_FILENO); }

void add_quiet_flag(CLI::App& app) {
  app.add_flag("-q,--quiet", quiet, "Show no progress on standard error (errors and notes still show)");
}

Progress progress_display(const char* what) {
  if (!progress_shown()) return {};
  return [what](std::size_t alive, std::size_t input) {
    std::fprintf(stderr, "\r%s: %zu of %zu vertices left   ", what, alive, input);
    if (alive <= 3) std::fputc('\n', stderr);
    return true;
  };
}

Progress progress_bar(const char* what) {
  if (!progress_shown()) return {};
  return [what](std::size_t done, std::size_t total) {
    const std::size_t width = 40, filled = width * std::min(done, total) / std::max<std::size_t>(total, 1);
    std::fprintf(stderr, "\r%s [%s%s] %zu/%zu", what, std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), done, total);
    if (done >= total) std::fputc('\n', stderr);
    return true;
  };
}

namespace {

// An option that takes one of `choices` by its name.
template <class Enum>
void add_choice(CLI::App* sub, const std::string& name, Enum& value, const std::map<std::string, Enum>& choices,
                const std::string& help) {
  sub->add_option(name, value, help)->transform(CLI::CheckedTransformer(choices));
}

}  // namespace

void Construction_flags::add_to(CLI::App* sub) {
  add_choice(sub, "--removal-order", removal_order,
             {{"angle", Removal_order::angle_vector}, {"flat", Removal_order::flat_first}},
             "angle (default: sharpest corners first, paper Eq. 1) or flat (flattest triangles first; better on "
             "similar shapes)");
  add_choice(sub, "--schedule", schedule, {{"rounds", Removal_schedule::rounds}, {"greedy", Removal_schedule::greedy}},
             "rounds (default: each round removes a maximal independent set of vertices) or greedy (always the "
             "first vertex in the removal order, paper 4)");
  sub->add_flag("--no-size-restriction", no_size_restriction, "Do not refine edges for size (paper 5.2)");
  sub->add_option("--dmax", d_max, "Use this d_max instead of the largest turning-function distance")
      ->check(CLI::NonNegativeNumber);
  // The check refuses a negative count, which the conversion would wrap around.
  sub->add_option("--max-created", max_created, "Cap on created vertices (default 4 N + 1024 + the size budget)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--threads", threads, "Threads for computing d_max, this one included (default 0: one per core)")
      ->check(CLI::NonNegativeNumber);
}

void Blend_flags::add_to(CLI::App* sub, bool with_repair) {
  add_choice(sub, "--triangle-blend", options.triangle_blend,
             {{"frame", Triangle_blend::frame}, {"paper", Triangle_blend::paper}},
             "frame (default: base length and apex coordinates averaged) or paper (edge lengths, paper 6.2)");
  add_choice(sub, "--placement", options.placement,
             {{"fit", Placement::fit_to_inputs}, {"linear", Placement::fit_to_linear}, {"paper", Placement::paper}},
             "fit (default: the mean of the rigid fits to the inputs), linear (the rigid fit to the linear blend) or "
             "paper (the root's blended place)");
  sub->add_option("--relax", options.relaxation_steps,
                  "Relaxation steps after the reconstruction (default 0: the paper's reconstruction as it is; 10: "
                  "smoother, more often simple, about 10x slower; doc/blending.md)")
      ->check(CLI::Range(0, 1000));
  if (with_repair)
    sub->add_flag("--repair", options.repair, "Repair self-intersections level by level (paper 7.2; doc/blending.md)");
}

Compatible_hierarchy_options Construction_flags::options() const {
  Compatible_hierarchy_options o;
  o.removal_order = removal_order;
  o.schedule = schedule;
  o.size_restriction = !no_size_restriction;
  if (d_max >= 0) o.d_max = d_max;
  o.max_created_vertices = max_created;
  o.threads = threads;
  o.progress = progress_display("building");
  return o;
}

Blend_spec uniform_spec(const std::vector<std::string>& paths, std::size_t vertex_count) {
  Blend_spec spec;
  for (const std::string& path : paths) spec.shapes.push_back(std::filesystem::absolute(path).lexically_normal());
  Blend_spec_group all;
  all.name = "all";
  all.ranges = {{0, static_cast<Vertex_id>(vertex_count - 1)}};
  all.weights.assign(paths.size(), 1.0);
  spec.groups.push_back(all);
  return spec;
}

std::string group_colour(const Blend_spec& spec, std::size_t g) {
  static const char* palette[] = {"#e6194b", "#3cb44b", "#4363d8", "#f58231",
                                  "#911eb4", "#42d4f4", "#f032e6", "#9a6324"};
  return spec.groups[g].colour.empty() ? palette[g % 8] : spec.groups[g].colour;
}

Morph_options morph_options(const Construction_flags& construction, const Blender_options& blending) {
  return {construction.options(), blending};
}

bool has_rings(const std::vector<Shape_2d>& shapes) {
  return std::any_of(shapes.begin(), shapes.end(), [](const Shape_2d& s) { return s.rings.size() > 1; });
}

std::vector<Polygon_2d> outlines_of(const std::vector<Shape_2d>& shapes) {
  std::vector<Polygon_2d> outlines;
  for (const Shape_2d& shape : shapes) outlines.push_back(shape.rings.front());
  return outlines;
}

std::string ring_mismatch(const std::vector<std::string>& paths, const std::vector<Shape_2d>& shapes, std::size_t s) {
  const Shape_2d &first = shapes[0], &shape = shapes[s];
  const std::string prefix = paths[s] + ": ";
  const auto rings = [](const Shape_2d& x) {
    return std::to_string(x.rings.size()) + (x.rings.size() == 1 ? " ring" : " rings");
  };
  if (shape.rings.size() != first.rings.size())
    return prefix + "has " + rings(shape) + " but " + paths[0] + " has " + rings(first) +
           "; corresponding shapes have the same rings";
  for (std::size_t j = 0; j < shape.rings.size(); ++j) {
    const auto kind = [](const Shape_2d& x, std::size_t k) {
      return x.is_hole(k) ? "a hole of ring " + std::to_string(x.part_of[k]) : std::string("an outer ring");
    };
    if (shape.part_of[j] != first.part_of[j])
      return prefix + "ring " + std::to_string(j) + " is " + kind(shape, j) + " but in " + paths[0] + " it is " +
             kind(first, j) + "; corresponding shapes nest alike";
    if (shape.rings[j].size() != first.rings[j].size())
      return prefix + "ring " + std::to_string(j) + " has " + std::to_string(shape.rings[j].size()) +
             " vertices but in " + paths[0] + " it has " + std::to_string(first.rings[j].size()) +
             "; corresponding rings have one vertex count";
  }
  return "";
}

}  // namespace polyblend::cli
