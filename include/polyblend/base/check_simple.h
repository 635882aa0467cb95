/// \file
/// An exact simplicity check of double polygons, for users.
#ifndef POLYBLEND_CHECK_SIMPLE_H
#define POLYBLEND_CHECK_SIMPLE_H

#include <polyblend/base/Point_2d.h>

#include <cstddef>
#include <string>

namespace polyblend {

/// Whether a polygon is simple and, if not, the first two edges that meet.
/// Edge i runs from vertex i to vertex i + 1 (mod N).
struct Simplicity_report {
  /// The edge index when no edges meet.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  bool simple = true;              ///< no two edges meet, apart from neighbours at their shared vertex
  std::size_t first_edge = npos;   ///< the smaller index of the first meeting pair
  std::size_t second_edge = npos;  ///< the larger one
  std::string reason;              ///< empty when simple
  /// `simple`, so that `if (check_simple(p))` reads as it means.
  explicit operator bool() const { return simple; }
};

/// Decides exactly (exact predicates on the stored doubles) whether
/// `polygon` is simple: at least 3 vertices, and no two edges meet except
/// consecutive edges at their shared vertex. Reports the meeting pair
/// (i, j), i < j, that is smallest in lexicographic order. O(N log N + K)
/// for K pairs of edges whose x ranges overlap (a small multiple of N for outlines).
Simplicity_report check_simple(const Polygon_2d& polygon);

/// Throws Invalid_input naming `shape` when `polygon` is not simple
/// (check_simple), with the edges that meet: the one rule of every
/// operation that takes outlines as they are.
void require_simple(const Polygon_2d& polygon, std::size_t shape);

}  // namespace polyblend

#endif
