/// \file
/// Shapes of several rings, parts and their holes, and their exact validity check.
#ifndef POLYBLEND_SHAPE_2D_H
#define POLYBLEND_SHAPE_2D_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Point_2d.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace polyblend {

/// A shape of one or more parts, each an outer ring with its holes
/// (doc/input_formats.md, Shapes with holes and parts). Ring j is
/// `rings[j]`, in either orientation and without a closing duplicate;
/// `part_of[j]` is the index of the outer ring that ring j is a hole of, or
/// `outer` when ring j is an outer ring itself. A shape of one outer ring is
/// a polygon.
struct Shape_2d {
  /// `part_of` of an outer ring.
  static constexpr std::size_t outer = static_cast<std::size_t>(-1);
  std::vector<Polygon_2d> rings;     ///< the rings
  std::vector<std::size_t> part_of;  ///< per ring, its part, or `outer`
  /// The shape of the one outer ring `polygon`.
  static Shape_2d of_polygon(Polygon_2d polygon) { return {{std::move(polygon)}, {outer}}; }
  /// Whether ring j is a hole.
  bool is_hole(std::size_t j) const { return part_of[j] != outer; }
  /// The number of outer rings.
  std::size_t part_count() const;
  /// The number of holes.
  std::size_t hole_count() const { return rings.size() - part_count(); }
};

/// The ring sizes and nesting of `shape`, as a hierarchy of it has them.
Hierarchy_rings rings_of(const Shape_2d& shape);
/// The points of every ring of `shape`, ring after ring: a hierarchy's input vertices.
Polygon_2d joined_points(const Shape_2d& shape);
/// The shape of `rings` whose points, ring after ring, are the first ones
/// of `points` (a blend's output): the inverse of joined_points. Throws
/// Invalid_input when `points` has fewer than the rings' vertices.
Shape_2d shape_of(const Hierarchy_rings& rings, const Polygon_2d& points);

/// Whether a shape is valid and, if not, the first reason found.
struct Shape_report {
  /// The ring index when no ring is at fault.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  bool valid = true;              ///< all of check_valid's rules hold
  std::size_t ring = npos;        ///< the ring at fault
  std::size_t other_ring = npos;  ///< the second ring, for two rings that meet or nest wrongly
  std::string reason;             ///< empty when valid
  /// `valid`, so that `if (check_valid(shape))` reads as it means.
  explicit operator bool() const { return valid; }
};

/// Decides exactly (exact predicates on the stored doubles) whether `shape`
/// is valid: at least one ring, `part_of` of the same length naming outer
/// rings; every ring of at least 3 vertices with finite coordinates and
/// simple; no two rings meeting anywhere, not even at a point; every hole
/// inside its part and inside no other ring; no part inside another ring
/// (an island in a lake is not supported). Orientations are free. Rings
/// that do not meet nest as any one vertex of theirs says, so nesting costs
/// O(R N) for R rings of N vertices in all, besides the sweep's
/// O(N log N + K) (check_simple).
Shape_report check_valid(const Shape_2d& shape);

}  // namespace polyblend

#endif
