// polyblend internals: the self-intersection repair of a reconstruction,
// level by level (doc/blending.md, "Self-intersection repair").
#ifndef POLYBLEND_INTERNAL_LEVEL_REPAIR_H
#define POLYBLEND_INTERNAL_LEVEL_REPAIR_H

#include <polyblend/blend/Numeric_hierarchy.h>

#include <cstddef>
#include <memory>

namespace polyblend {

struct Repair_report;

namespace internal {

/// Keeps the blended polygon of every level simple while a Blender
/// reconstructs it. The Blender places the triangles of a level between
/// `begin_level` and `end_level`; `end_level` then pulls the moved base
/// vertices back toward the positions the level started with and the new
/// detail vertices toward the midpoints of their base edges, as far as the
/// level polygon needs, and drops the level's inserted vertices when that
/// keeps it simple (later otherwise). Positions are points of the Blender's
/// state: vertex id i at state[2 i], state[2 i + 1].
class Level_repair {
 public:
  explicit Level_repair(const Numeric_hierarchy& hierarchy);
  ~Level_repair();
  Level_repair(const Level_repair&) = delete;
  Level_repair& operator=(const Level_repair&) = delete;

  /// After the root is placed: a flat root takes the shape of the root
  /// triangle of shape `heaviest` (scaled to the blended base); the level
  /// polygon starts as the root triangle.
  void start(double* state, std::size_t heaviest, Repair_report& report);
  /// Before the triangles of `level` are placed.
  void begin_level(int level, const double* state);
  /// After they are placed: the level below is made simple.
  void end_level(int level, double* state, Repair_report& report);
  /// After the last level: the inserted vertices still left are dropped;
  /// if the polygon is then not simple, part of it is pulled toward the
  /// heaviest shape until it is. Sets `report.simple` (exact sweep). The
  /// engine is then done with the frame.
  void finish(double* state, Repair_report& report);
  /// After `finish` made the polygon simple: its vertices go back to their
  /// positions in `unrepaired` (the plain reconstruction's state) but for
  /// those around the edges that would meet there. Those start from the
  /// linear blend `linear` (indexed by vertex id), rigidly fitted to the
  /// unrepaired polygon, where that is simple, else from their repaired
  /// positions, and go toward the unrepaired ones, all by one factor, as
  /// far as the polygon stays simple. The repair thus changes the frame
  /// only near the edges that met.
  void return_to_unrepaired(double* state, const double* unrepaired, const Point_2d* linear, Repair_report& report);

 private:
  struct Engine;
  std::unique_ptr<Engine> engine_;
};

}  // namespace internal
}  // namespace polyblend

#endif
