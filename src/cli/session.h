// What several subcommands share: building hierarchies with
// the command-line construction settings, and a spec session that blends
// the frames of a spec.
#ifndef POLYBLEND_CLI_SESSION_H
#define POLYBLEND_CLI_SESSION_H

#include <polyblend/blend/Blender.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/base/Invalid_input.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/io/blend_spec.h>

#include "shape_files.h"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace polyblend::cli {

/// The shapes as kernel points.
template <class Traits>
std::vector<std::vector<typename Traits::Point_2>> kernel_points(const std::vector<Polygon_2d>& shapes) {
  std::vector<std::vector<typename Traits::Point_2>> out;
  for (const Polygon_2d& shape : shapes) {
    out.emplace_back();
    for (const Point_2d& p : shape) out.back().emplace_back(p.x, p.y);
  }
  return out;
}

/// A one-line progress display on a terminal; none otherwise.
std::function<void(std::size_t, std::size_t)> progress_display(const char* what);

/// The construction settings shared by every command that builds hierarchies.
struct Construction_flags {
  Removal_order removal_order = Removal_order::angle_vector;
  Removal_schedule schedule = Removal_schedule::rounds;
  bool no_size_restriction = false;
  double d_max = -1;
  std::size_t max_created = 0;
  std::size_t threads = 0;

  /// Adds --removal-order, --schedule, --no-size-restriction, --dmax,
  /// --max-created and --threads to `sub`.
  void add_to(CLI::App* sub);
  /// The construction options these flags ask for.
  Compatible_hierarchy_options options() const;
};

/// Builds the compatible hierarchies of `shapes`; errors name the files `paths`.
/// The blend's settings on the command line: --triangle-blend, --placement
/// and, where the command offers it, --repair.
struct Blend_flags {
  Blender_options options;

  void add_to(CLI::App* sub, bool with_repair = true);
};

template <class Traits>
Compatible_hierarchy_2<Traits> build(const std::vector<std::string>& paths, const std::vector<Polygon_2d>& shapes,
                                     const Construction_flags& flags) {
  return naming_files(paths, [&] { return Compatible_hierarchy_2<Traits>(kernel_points<Traits>(shapes), flags.options()); });
}

/// A spec of one group of all vertices with equal weights: the shapes as
/// `blend -w` blends them. The paths are made absolute, so that the spec
/// reads the same shapes from any directory.
Blend_spec uniform_spec(const std::vector<std::string>& paths, std::size_t vertex_count);

/// "#rrggbb" of group g of `spec`: its own colour, or one of a fixed palette.
std::string group_colour(const Blend_spec& spec, std::size_t g);

/// Everything the frames of a spec need, set up once: the hierarchy of its
/// shapes, the propagated group information and the buffers of one frame.
///
/// A spec of one group blends with that group's weights and scaling flag as
/// uniform weights, so that it gives exactly the polygon of `blend -w` (the
/// weight field would give every triangle the same row, but normalise it
/// twice). Not copyable: the Blender refers to the hierarchy.
class Spec_session {
 public:
  /// Reads the spec file and its shapes, and builds the hierarchy; frames
  /// are repaired when `repair` is set (see `set_repair`).
  Spec_session(const std::string& spec_path, const Construction_flags& construction, const Blender_options& options = {});
  /// A spec made in memory (see `validate_against`) and its shapes, read.
  Spec_session(Blend_spec spec, std::vector<Polygon_2d> inputs, const Construction_flags& construction,
               const Blender_options& options = {});
  Spec_session(const Spec_session&) = delete;
  Spec_session& operator=(const Spec_session&) = delete;

  const Blend_spec& spec() const { return spec_; }
  const std::vector<Polygon_2d>& inputs() const { return inputs_; }
  const Numeric_hierarchy& hierarchy() const { return hierarchy_; }
  /// The weight field of the sigma and scaling flags of the last frame.
  const Weight_field& field() const { return field_; }
  /// The weights of every group of the spec over time.
  const std::vector<Weight_track>& tracks() const { return tracks_; }

  /// The blended polygon of the spec at time t (a buffer the next frame overwrites).
  const Polygon_2d& frame(double t);
  /// The blended polygon of `frame`: the spec's shapes and groups with
  /// constant weights and their own sigma, epsilon and scaling flags (a
  /// buffer the next frame overwrites).
  const Polygon_2d& frame(const Blend_spec& frame);
  /// The linear baseline of `frame`: every input vertex the average of its
  /// shapes' positions with the normalised weights of its group.
  Polygon_2d linear_frame(const Blend_spec& frame);
  /// The blended polygon of `frame` at hierarchy level `level`.
  Level_polygon level_frame(const Blend_spec& frame, int level);
  /// The per-triangle weights of the last frame.
  const Triangle_weights& triangle_weights() const { return triangle_weights_; }
  /// Whether the next frames are repaired (Blender_options::repair).
  void set_repair(bool repair);
  /// What the repair did in the last frame.
  const Repair_report& repair_report() const { return blender().repair_report(); }

 private:
  void use_field_of(const Blend_spec& frame);
  void load_weights(const Blend_spec& frame);
  void mix_weights();
  const Polygon_2d& blend_loaded();
  Blender& blender() { return repair_ ? *repairing_blender_ : blender_; }
  const Blender& blender() const { return repair_ ? *repairing_blender_ : blender_; }

  Blend_spec spec_;
  std::vector<Polygon_2d> inputs_;
  Numeric_hierarchy hierarchy_;
  Weight_field field_;
  std::vector<bool> field_scaling_;  // the groups' scaling flags in field_
  std::vector<Weight_track> tracks_;
  // The frame's weights per group as given (for a single group, the weights
  // the uniform blend normalises) and normalised.
  std::vector<std::vector<double>> group_rows_;
  Group_weights group_weights_;
  Triangle_weights triangle_weights_;
  Blender blender_;
  std::unique_ptr<Blender> repairing_blender_;  // made on the first repaired frame
  Blender_options options_;  // of the repairing blender; blender_ has the same without repair
  bool repair_ = false;
};

}  // namespace polyblend::cli

#endif
