// What several subcommands share: the construction and blend settings on
// the command line, building hierarchies with them, and the specs that
// blend shapes given on the command line.
#ifndef POLYBLEND_CLI_SESSION_H
#define POLYBLEND_CLI_SESSION_H

#include <polyblend/blend/Blender.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/blend_spec.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/morph.h>

#include <CLI/CLI.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace polyblend::cli {

/// Whether progress shows: standard error is a terminal and --quiet was not
/// given.
bool progress_shown();
/// Adds -q,--quiet to the application, for every command.
void add_quiet_flag(CLI::App& app);

/// A construction's progress on one line, "what: N of M vertices left" (the
/// alive and the input count), when progress_shown(); none otherwise.
Progress progress_display(const char* what);
/// A bar of `done` of `total` steps named `what`, when progress_shown();
/// none otherwise. The line ends when done reaches total.
Progress progress_bar(const char* what);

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

/// The front door's settings of these flags.
Morph_options morph_options(const Construction_flags& construction, const Blender_options& blending);

template <class Traits>
Compatible_hierarchy_2<Traits> build(const std::vector<std::string>& paths, const std::vector<Polygon_2d>& shapes,
                                     const Construction_flags& flags) {
  for (std::size_t s = 1; s < shapes.size() && s < paths.size(); ++s)
    if (shapes[s].size() != shapes[0].size())
      throw File_error(paths[s] + ": has " + std::to_string(shapes[s].size()) + " vertices but " + paths[0] + " has " +
                       std::to_string(shapes[0].size()) +
                       "; corresponding shapes have one vertex count (polyblend resample makes them)");
  return naming_files(paths,
                      [&] { return Compatible_hierarchy_2<Traits>(kernel_points<Traits>(shapes), flags.options()); });
}

/// Whether a shape of `shapes` has holes or several parts: then all take
/// the path of shapes with rings, else that of polygons.
bool has_rings(const std::vector<Shape_2d>& shapes);
/// The one ring of each of `shapes`, which has_rings found to be polygons.
std::vector<Polygon_2d> outlines_of(const std::vector<Shape_2d>& shapes);

/// Why shape s of `shapes` (from `paths`) cannot correspond to shape 0: its
/// rings, their nesting or their vertex counts differ; empty if it can.
std::string ring_mismatch(const std::vector<std::string>& paths, const std::vector<Shape_2d>& shapes, std::size_t s);

/// Builds the compatible hierarchies of shapes with holes or parts; errors
/// name the files `paths`.
template <class Traits>
Compatible_hierarchy_2<Traits> build(const std::vector<std::string>& paths, const std::vector<Shape_2d>& shapes,
                                     const Construction_flags& flags) {
  for (std::size_t s = 1; s < shapes.size(); ++s)
    if (const std::string why = ring_mismatch(paths, shapes, s); !why.empty()) throw File_error(why);
  return naming_files(paths, [&] {
    return Compatible_hierarchy_2<Traits>(kernel_rings<Traits>(shapes), shapes.front().part_of, flags.options());
  });
}

/// A spec of one group of all vertices with equal weights: the shapes as
/// `blend -w` blends them. The paths are made absolute, so that the spec
/// reads the same shapes from any directory.
Blend_spec uniform_spec(const std::vector<std::string>& paths, std::size_t vertex_count);

/// "#rrggbb" of group g of `spec`: its own colour, or one of a fixed palette.
std::string group_colour(const Blend_spec& spec, std::size_t g);

}  // namespace polyblend::cli

#endif
