/// \file
/// A compatible hierarchy in doubles, laid out for the blend.
///
/// The numeric world starts here: the topology of a compatible hierarchy, a
/// double copy of every shape's points, and the per-triangle, per-shape data
/// the blend reads (doc/blending.md). No CGAL.
#ifndef POLYBLEND_NUMERIC_HIERARCHY_H
#define POLYBLEND_NUMERIC_HIERARCHY_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Point_2d.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace polyblend {

class Blender;

/// The topology of a compatible hierarchy, the points of its n >= 1 shapes in
/// doubles, and for every triangle and shape: base length b, legs p (u to v)
/// and q (w to v), the apex in the frame of the base, the side of the apex
/// and the relative angle of the base.
///
/// Triangles are stored flat in reconstruction order, the root first and then
/// the levels from the top down to level 1 (within a level, latest removal
/// first), two consecutive slots per record and shape, so that a frame of
/// the blend streams through the records and computes two triangles at a
/// time. Accessors take topology triangle indices; `slot` and
/// `reconstruction_order` translate.
class Numeric_hierarchy {
 public:
  /// `points[s]` holds the points of shape s indexed by vertex id, one for
  /// every vertex of the topology (inserted ones included). Throws
  /// Invalid_input when there is no shape, a shape has the wrong number of
  /// points, a coordinate is not finite or beyond max_blend_coordinate, a
  /// triangle's base is shorter than min_blend_length (limits.h), or the
  /// topology is inconsistent (no triangle, a vertex id out of range, a
  /// parent that is not at a higher level).
  Numeric_hierarchy(Hierarchy_topology topology, std::vector<Polygon_2d> points);

  /// The number of shapes n.
  std::size_t shape_count() const noexcept { return points_.size(); }
  /// The number of input vertices N (the size of a blended polygon).
  std::size_t input_vertex_count() const noexcept { return topology_.input_vertex_count(); }
  /// The number of triangles, the root included.
  std::size_t triangle_count() const noexcept { return order_.size(); }
  /// The level of the root.
  int level_count() const noexcept { return topology_.level_count(); }
  /// The topology the hierarchy was made from.
  const Hierarchy_topology& topology() const noexcept { return topology_; }
  /// The points of shape `s`, indexed by vertex id.
  const Polygon_2d& points(std::size_t s) const { return points_[s]; }

  /// Topology triangle indices in reconstruction order.
  const std::vector<std::size_t>& reconstruction_order() const noexcept { return order_; }
  /// The position of topology triangle `t` in reconstruction order.
  std::size_t slot(std::size_t t) const { return slot_[t]; }

  /// Length of the base edge u -> w of triangle `t` in shape `s`.
  double base_length(std::size_t t, std::size_t s) const;
  /// Length of the leg from u to the detail vertex v.
  double leg_p(std::size_t t, std::size_t s) const;
  /// Length of the leg from w to the detail vertex v.
  double leg_q(std::size_t t, std::size_t s) const;
  /// The detail vertex's coordinate along u -> w, from the base's midpoint.
  double apex_along(std::size_t t, std::size_t s) const { return record(t, s).apex_x[lane(t)]; }
  /// The detail vertex's coordinate across u -> w, from the base's midpoint,
  /// positive to the left.
  double apex_across(std::size_t t, std::size_t s) const { return record(t, s).apex_y[lane(t)]; }
  /// Whether the detail vertex lies left of u -> w (collinear counts as left).
  bool apex_left(std::size_t t, std::size_t s) const { return record(t, s).left[lane(t)] != 0; }
  /// The angle of the base edge minus that of the parent's base edge (root:
  /// minus the x axis), wrapped to (-pi, pi].
  double relative_angle(std::size_t t, std::size_t s) const { return record(t, s).angle[lane(t)]; }
  /// The midpoint of the root's base edge in shape `s`.
  const Point_2d& root_base_midpoint(std::size_t s) const { return root_midpoint_[s]; }

 private:
  friend class Blender;

  // One shape's triangles in the slots 2p and 2p + 1, each field as
  // {slot 2p, slot 2p + 1}: the relative angle; the base length and the
  // apex coordinates of the frame blend; the excesses of the paper's blend
  // (src/blend/blend_triangle.h) and all bits set if the apex is left of the
  // base (or on its line), none if right. The frame blend reads the first
  // cache line only. A padding slot after an odd last slot holds zeros.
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

  // The record of topology triangle t and shape s, and t's side of it.
  const Slot_pair& record(std::size_t t, std::size_t s) const { return pairs_[slot_[t] / 2 * shape_count() + s]; }
  std::size_t lane(std::size_t t) const { return slot_[t] % 2; }
  void check_points() const;
  void check_topology() const;
  void lay_out_slots();
  void measure_triangles();

  Hierarchy_topology topology_;
  std::vector<Polygon_2d> points_;

  // Per slot.
  std::vector<std::size_t> order_;  // slot -> topology triangle
  std::vector<std::size_t> slot_;   // topology triangle -> slot
  std::vector<Vertex_id> detail_;
  std::vector<Vertex_id> base_start_;
  std::vector<Vertex_id> base_end_;
  std::vector<std::size_t> parent_slot_;  // the root's is its own slot, 0
  // Slots of level L are [level_first_slot_[L], level_first_slot_[L - 1]).
  std::vector<std::size_t> level_first_slot_;

  // Per pair of slots p and shape s, at p * n + s.
  std::vector<Slot_pair> pairs_;
  // Per pair of slots: 1 if in both no two shapes' relative angles differ by
  // more than pi, so that the blend need not wrap their differences.
  std::vector<unsigned char> close_angles_;

  std::vector<Point_2d> root_midpoint_;
};

}  // namespace polyblend

#endif
