// polyblend internals: the self-intersection repair of a reconstruction,
// a triangle at a time (doc/blending.md, "Self-intersection repair").
#ifndef POLYBLEND_INTERNAL_LEVEL_REPAIR_H
#define POLYBLEND_INTERNAL_LEVEL_REPAIR_H

#include <polyblend/Numeric_hierarchy.h>

#include <cstddef>
#include <memory>

namespace polyblend {

struct Repair_report;

namespace internal {

/// Keeps the blended polygon simple after every triangle while a Blender
/// reconstructs it. The Blender places each triangle between
/// `begin_triangle` and `end_triangle`; `end_triangle` then pulls the moved
/// base vertices back toward where they were and the new detail vertex
/// toward the midpoint of its base edge, as far as the polygon needs, and
/// drops the vertices inserted for that triangle's removal when that keeps it
/// simple (later otherwise). A level's triangles are independent (no detail
/// vertex is a base vertex of its level) and a base vertex moves only at its
/// last use in the level, so one triangle at a time is a valid order, and
/// the repair's steps stay small however many triangles a level holds.
/// Positions are points of the Blender's state: vertex id i at state[2 i],
/// state[2 i + 1].
class Level_repair {
 public:
  explicit Level_repair(const Numeric_hierarchy& hierarchy);
  ~Level_repair();
  Level_repair(const Level_repair&) = delete;
  Level_repair& operator=(const Level_repair&) = delete;

  /// After the root is placed: a flat root takes the shape of the root
  /// triangle of shape `heaviest` (scaled to the blended base); the
  /// polygon starts as the root triangle.
  void start(double* state, std::size_t heaviest, Repair_report& report);
  /// Before the triangle in reconstruction slot `slot` is placed.
  void begin_triangle(std::size_t slot, const double* state);
  /// After it is placed: the polygon with it is made simple.
  void end_triangle(std::size_t slot, double* state, Repair_report& report);
  /// After the last triangle: the inserted vertices still left are dropped;
  /// if the polygon is then not simple, part of it is pulled toward the
  /// heaviest shape until it is. Sets `report.simple` (exact sweep). The
  /// engine is then done with the frame.
  void finish(double* state, Repair_report& report);

 private:
  struct Engine;
  std::unique_ptr<Engine> engine_;
};

}  // namespace internal
}  // namespace polyblend

#endif
