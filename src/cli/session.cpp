#include "session.h"

#include <polyblend/handover.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/svg_path.h>
#include <polyblend/io/wkt.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <unistd.h>

namespace polyblend::cli {

std::function<void(std::size_t, std::size_t)> progress_display(const char* what) {
  if (!isatty(STDERR_FILENO)) return {};
  return [what](std::size_t alive, std::size_t input) {
    std::fprintf(stderr, "\r%s: %zu of %zu vertices left   ", what, alive, input);
    if (alive <= 3) std::fputc('\n', stderr);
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
  static const char* palette[] = {"#e6194b", "#3cb44b", "#4363d8", "#f58231", "#911eb4", "#42d4f4", "#f032e6", "#9a6324"};
  return spec.groups[g].colour.empty() ? palette[g % 8] : spec.groups[g].colour;
}

namespace {

Blender_options with_repair(Blender_options options, bool repair) {
  options.repair = repair;
  return options;
}

}  // namespace

Spec_session::Spec_session(const std::string& spec_path, const Construction_flags& construction,
                           const Blender_options& options)
    : Spec_session(read_blend_spec(spec_path), {}, construction, options) {}

Spec_session::Spec_session(Blend_spec spec, std::vector<Polygon_2d> inputs, const Construction_flags& construction,
                           const Blender_options& options)
    : spec_(std::move(spec)),
      inputs_(inputs.empty() ? read_shapes(spec_.shapes) : std::move(inputs)),
      hierarchy_(make_numeric_hierarchy(build<Epick_hierarchy_traits>(spec_.shapes, inputs_, construction))),
      field_(hierarchy_.topology(), vertex_groups(spec_), spec_.sigma, spec_.epsilon),
      tracks_(weight_tracks(spec_)),
      group_rows_(spec_.groups.size(), std::vector<double>(inputs_.size())),
      group_weights_(spec_.groups.size(), inputs_.size()),
      blender_(hierarchy_, with_repair(options, false)),
      options_(with_repair(options, true)) {
  for (const Blend_spec_group& g : spec_.groups) field_scaling_.push_back(g.scaling);
  set_repair(options.repair);
}

void Spec_session::set_repair(bool repair) {
  if (repair && !repairing_blender_) repairing_blender_ = std::make_unique<Blender>(hierarchy_, options_);
  repair_ = repair;
}

const Polygon_2d& Spec_session::frame(double t) {
  use_field_of(spec_);
  for (std::size_t g = 0; g < tracks_.size(); ++g) tracks_[g].evaluate(t, group_rows_[g].data());
  mix_weights();
  return blend_loaded();
}

const Polygon_2d& Spec_session::frame(const Blend_spec& frame) {
  load_weights(frame);
  return blend_loaded();
}

Polygon_2d Spec_session::linear_frame(const Blend_spec& frame) {
  load_weights(frame);
  // The operations of `linear_blend` in its order, per vertex with its group's
  // row: a single group gives exactly its result.
  const std::size_t n = hierarchy_.shape_count();
  Polygon_2d out(hierarchy_.input_vertex_count());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const double* w = group_weights_.row(field_.group_of(static_cast<Vertex_id>(v)));
    const Point_2d& first = hierarchy_.points(0)[v];
    out[v] = {w[0] * first.x, w[0] * first.y};
    for (std::size_t s = 1; s < n; ++s) {
      out[v].x += w[s] * hierarchy_.points(s)[v].x;
      out[v].y += w[s] * hierarchy_.points(s)[v].y;
    }
  }
  return out;
}

Level_polygon Spec_session::level_frame(const Blend_spec& frame, int level) {
  load_weights(frame);
  return blender().blend_level(triangle_weights_, level);
}

// Rebuilds the weight field when the frame's sigma, epsilon or scaling flags
// are not those it was built with; the groups' vertices are the spec's.
void Spec_session::use_field_of(const Blend_spec& frame) {
  if (frame.groups.size() != spec_.groups.size())
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "expected " + std::to_string(spec_.groups.size()) + " groups, got " +
                            std::to_string(frame.groups.size()));
  std::vector<bool> scaling;
  for (const Blend_spec_group& g : frame.groups) scaling.push_back(g.scaling);
  if (frame.sigma == field_.sigma() && frame.epsilon == field_.epsilon() && scaling == field_scaling_) return;
  field_ = Weight_field(hierarchy_.topology(), vertex_groups(frame), frame.sigma, frame.epsilon);
  field_scaling_ = scaling;
}

void Spec_session::load_weights(const Blend_spec& frame) {
  use_field_of(frame);
  for (std::size_t g = 0; g < frame.groups.size(); ++g) {
    if (frame.groups[g].weights.size() != inputs_.size())
      throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                          "group " + std::to_string(g) + ": expected constant weights, one per shape");
    group_rows_[g] = frame.groups[g].weights;
  }
  mix_weights();
}

void Spec_session::mix_weights() {
  for (std::size_t g = 0; g < group_rows_.size(); ++g) group_weights_.assign(g, group_rows_[g]);
  field_.mix(group_weights_, triangle_weights_);
}

const Polygon_2d& Spec_session::blend_loaded() {
  if (group_rows_.size() == 1) return blender().blend(group_rows_[0], field_scaling_[0]);
  return blender().blend(triangle_weights_);
}

}  // namespace polyblend::cli
