// polyblend internals: the layout of a Numeric_hierarchy, which the blend
// streams through (doc/blending.md). Private to the library: the public
// header keeps only the accessors.
#ifndef POLYBLEND_SRC_BLEND_NUMERIC_LAYOUT_H
#define POLYBLEND_SRC_BLEND_NUMERIC_LAYOUT_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/blend/Numeric_hierarchy.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace polyblend::internal {

/// One shape's triangles in the slots 2p and 2p + 1, each field as
/// {slot 2p, slot 2p + 1}: the relative angle; the base length and the
/// apex coordinates of the frame blend; the excesses of the paper's blend
/// (blend_triangle.h) and all bits set if the apex is left of the base (or
/// on its line), none if right. The frame blend reads the first cache line
/// only. A padding slot after an odd last slot holds zeros.
struct alignas(64) Slot_pair {
  double angle[2] = {0.0, 0.0};
  double base[2] = {0.0, 0.0};
  double apex_x[2] = {0.0, 0.0};
  double apex_y[2] = {0.0, 0.0};
  double at_apex[2] = {0.0, 0.0};
  double at_start[2] = {0.0, 0.0};
  double at_end[2] = {0.0, 0.0};
  std::uint64_t left[2] = {0, 0};
};

/// The vertex ids 0, 1, ..., count - 1: the output polygon's.
struct First_ids {
  std::size_t count;
  Vertex_id operator[](std::size_t i) const { return static_cast<Vertex_id>(i); }
  std::size_t size() const { return count; }
};

/// The points of the vertices ids[0], ids[1], ... of every shape about the
/// shape's centroid of them, which the placement's fits to the inputs read
/// (Blender.cpp): per shape its centroid, and vertex i of shape s at
/// i * n + s, so that one pass over the vertices meets every shape.
struct Centred_shapes {
  std::vector<Point_2d> centroid;
  std::vector<Point_2d> points;
};

template <class Ids>
void centre_shapes(const std::vector<Polygon_2d>& shapes, const Ids& ids, Centred_shapes& out) {
  const std::size_t n = shapes.size(), count = ids.size();
  out.centroid.assign(n, {0.0, 0.0});
  out.points.resize(count * n);
  const double inverse = 1.0 / static_cast<double>(count);
  for (std::size_t s = 0; s < n; ++s) {
    Point_2d& c = out.centroid[s];
    for (std::size_t i = 0; i < count; ++i) c.x += shapes[s][ids[i]].x, c.y += shapes[s][ids[i]].y;
    c = {c.x * inverse, c.y * inverse};
    for (std::size_t i = 0; i < count; ++i)
      out.points[i * n + s] = {shapes[s][ids[i]].x - c.x, shapes[s][ids[i]].y - c.y};
  }
}

/// Triangles flat in reconstruction order, the roots first and then the
/// levels from the top down to level 1 (within a level, latest removal
/// first), two consecutive slots per record and shape.
struct Numeric_layout {
  Hierarchy_topology topology;
  std::vector<Polygon_2d> points;

  // Per slot.
  std::vector<std::size_t> order;  // slot -> topology triangle
  std::vector<std::size_t> slot;   // topology triangle -> slot
  std::vector<Vertex_id> detail;
  std::vector<Vertex_id> base_start;
  std::vector<Vertex_id> base_end;
  std::vector<std::size_t> parent_slot;  // the root's is its own slot, 0
  // Slots of level L are [level_first_slot[L], level_first_slot[L - 1]).
  std::vector<std::size_t> level_first_slot;

  // Per pair of slots p and shape s, at p * n + s.
  std::vector<Slot_pair> pairs;
  // Per pair of slots: 1 if in both no two shapes' relative angles differ by
  // more than pi, so that the blend need not wrap their differences.
  std::vector<unsigned char> close_angles;

  std::vector<Point_2d> root_midpoint;
  // Slots [0, root_count) hold the rings' roots, the first part's at 0
  // (doc/blending.md, Rings). Per root slot k and shape s, at k * n + s: the
  // root's base midpoint from its parent root's, in that root's base frame
  // (x along the base, y across it to the left), as the apex coordinates
  // are; zeros for slot 0.
  std::size_t root_count = 1;
  std::vector<Point_2d> root_offset;
  Centred_shapes centred_inputs;  // the output polygon's vertices

  std::size_t shape_count() const { return points.size(); }
  /// The record of topology triangle t and shape s, and t's side of it.
  const Slot_pair& record(std::size_t t, std::size_t s) const { return pairs[slot[t] / 2 * shape_count() + s]; }
  std::size_t lane(std::size_t t) const { return slot[t] % 2; }
};

}  // namespace polyblend::internal

#endif
