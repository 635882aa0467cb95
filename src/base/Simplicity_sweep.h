// polyblend internals: the exact simplicity test of a whole polygon or of a
// set of rings, with buffers kept from one polygon to the next.
#ifndef POLYBLEND_INTERNAL_SIMPLICITY_SWEEP_H
#define POLYBLEND_INTERNAL_SIMPLICITY_SWEEP_H

#include <polyblend/base/Point_2d.h>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace polyblend {
namespace internal {

/// Finds meeting edges of a polygon (edge i from vertex i to i + 1 mod n,
/// n >= 3, finite coordinates) by a sweep over the edges' x ranges: each edge
/// is tested exactly (exact_segments.h) against the edges whose x range and y
/// range overlap its own. O(n log n + K) for K pairs of overlapping x ranges,
/// which for outlines is a small multiple of n.
class Simplicity_sweep {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// Whether no two edges meet (but consecutive ones at their shared vertex).
  bool is_simple(const Point_2d* p, std::size_t n);
  /// The lexicographically smallest pair (i, j), i < j, of meeting edges, or
  /// {npos, npos} when the polygon is simple.
  std::pair<std::size_t, std::size_t> smallest_meeting_pair(const Point_2d* p, std::size_t n);
  /// The same for rings: ring r is p[starts[r]] .. p[starts[r + 1] - 1],
  /// at least 3 points, and edge i of the whole runs from p[i] to the next
  /// point of its ring. Only consecutive edges of one ring may share a point.
  std::pair<std::size_t, std::size_t> smallest_meeting_pair(const Point_2d* p, const std::vector<std::size_t>& starts);

 private:
  struct Edge {
    double x_min, x_max, y_min, y_max;
    std::uint32_t index, next;  // its start and end point
  };
  void make_edges(const Point_2d* p, const std::vector<std::size_t>& starts);
  template <class Found>
  void sweep(const Point_2d* p, Found&& found);

  std::vector<Edge> edges_;
  std::vector<Edge> active_;
};

}  // namespace internal
}  // namespace polyblend

#endif
