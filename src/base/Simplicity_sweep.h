// polyblend internals: the exact simplicity test of a whole polygon, with
// buffers kept from one polygon to the next.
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

 private:
  struct Edge {
    double x_min, x_max, y_min, y_max;
    std::uint32_t index;
  };
  template <class Found>
  void sweep(const Point_2d* p, std::size_t n, Found&& found);

  std::vector<Edge> edges_;
  std::vector<Edge> active_;
};

}  // namespace internal
}  // namespace polyblend

#endif
