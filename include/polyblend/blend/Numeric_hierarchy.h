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
#include <memory>
#include <vector>

namespace polyblend {

class Numeric_hierarchy;

namespace internal {
struct Numeric_layout;
/// The layout the blend streams through (src/blend/Numeric_layout.h).
const Numeric_layout& layout_of(const Numeric_hierarchy& hierarchy);
}  // namespace internal

/// The topology of a compatible hierarchy, the points of its n >= 1 shapes in
/// doubles, and for every triangle and shape: base length b, legs p (u to v)
/// and q (w to v), the apex in the frame of the base, the side of the apex
/// and the relative angle of the base.
///
/// Triangles are kept in reconstruction order, the root first and then the
/// levels from the top down to level 1 (within a level, latest removal
/// first). Accessors take topology triangle indices; `slot` and
/// `reconstruction_order` translate.
///
/// A Numeric_hierarchy never changes once made, and its copies share its
/// data: copying one is cheap, and a Blender keeps one.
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
  std::size_t shape_count() const noexcept;
  /// The number of input vertices N (the size of a blended polygon).
  std::size_t input_vertex_count() const noexcept;
  /// The number of triangles, the root included.
  std::size_t triangle_count() const noexcept;
  /// The level of the root.
  int level_count() const noexcept;
  /// The topology the hierarchy was made from.
  const Hierarchy_topology& topology() const noexcept;
  /// The points of shape `s`, indexed by vertex id.
  const Polygon_2d& points(std::size_t s) const;

  /// Topology triangle indices in reconstruction order.
  const std::vector<std::size_t>& reconstruction_order() const noexcept;
  /// The position of topology triangle `t` in reconstruction order.
  std::size_t slot(std::size_t t) const;

  /// Length of the base edge u -> w of triangle `t` in shape `s`.
  double base_length(std::size_t t, std::size_t s) const;
  /// Length of the leg from u to the detail vertex v.
  double leg_p(std::size_t t, std::size_t s) const;
  /// Length of the leg from w to the detail vertex v.
  double leg_q(std::size_t t, std::size_t s) const;
  /// The detail vertex's coordinate along u -> w, from the base's midpoint.
  double apex_along(std::size_t t, std::size_t s) const;
  /// The detail vertex's coordinate across u -> w, from the base's midpoint,
  /// positive to the left.
  double apex_across(std::size_t t, std::size_t s) const;
  /// Whether the detail vertex lies left of u -> w (collinear counts as left).
  bool apex_left(std::size_t t, std::size_t s) const;
  /// The angle of the base edge minus that of the parent's base edge (root:
  /// minus the x axis), wrapped to (-pi, pi].
  double relative_angle(std::size_t t, std::size_t s) const;
  /// The midpoint of the root's base edge in shape `s`.
  const Point_2d& root_base_midpoint(std::size_t s) const;

 private:
  friend const internal::Numeric_layout& internal::layout_of(const Numeric_hierarchy& hierarchy);
  std::shared_ptr<const internal::Numeric_layout> layout_;
};

}  // namespace polyblend

#endif
