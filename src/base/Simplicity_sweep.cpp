#include "base/Simplicity_sweep.h"
#include "base/exact_segments.h"

#include <algorithm>

namespace polyblend {
namespace internal {

// Calls found(i, j), i < j, for meeting edges until it returns true.
template <class Found>
void Simplicity_sweep::sweep(const Point_2d* p, std::size_t n, Found&& found) {
  edges_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point_2d &a = p[i], &b = p[(i + 1) % n];
    edges_[i] = {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y),
                 static_cast<std::uint32_t>(i)};
  }
  std::sort(edges_.begin(), edges_.end(), [](const Edge& a, const Edge& b) {
    return a.x_min < b.x_min || (a.x_min == b.x_min && a.index < b.index);
  });
  active_.clear();
  for (const Edge& e : edges_) {
    // Edges whose x range ended before this one starts meet no later edge.
    active_.erase(std::remove_if(active_.begin(), active_.end(), [&](const Edge& a) { return a.x_max < e.x_min; }),
                  active_.end());
    for (const Edge& a : active_) {
      if (a.y_max < e.y_min || e.y_max < a.y_min) continue;
      const std::size_t i = std::min(a.index, e.index), j = std::max(a.index, e.index);
      if (polygon_edges_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n], i + 1 == j, (j + 1) % n == i) && found(i, j))
        return;
    }
    active_.push_back(e);
  }
}

bool Simplicity_sweep::is_simple(const Point_2d* p, std::size_t n) {
  bool simple = true;
  sweep(p, n, [&](std::size_t, std::size_t) { return !(simple = false); });
  return simple;
}

std::pair<std::size_t, std::size_t> Simplicity_sweep::smallest_meeting_pair(const Point_2d* p, std::size_t n) {
  std::pair<std::size_t, std::size_t> first{npos, npos};
  sweep(p, n, [&](std::size_t i, std::size_t j) {
    first = std::min(first, std::make_pair(i, j));
    return false;
  });
  return first;
}

}  // namespace internal
}  // namespace polyblend
