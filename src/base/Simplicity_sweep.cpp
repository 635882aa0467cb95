#include "base/Simplicity_sweep.h"
#include "base/exact_segments.h"

#include <algorithm>

namespace polyblend {
namespace internal {

void Simplicity_sweep::make_edges(const Point_2d* p, const std::vector<std::size_t>& starts) {
  edges_.resize(starts.back());
  for (std::size_t r = 0; r + 1 < starts.size(); ++r)
    for (std::size_t i = starts[r]; i < starts[r + 1]; ++i) {
      const std::size_t next = i + 1 == starts[r + 1] ? starts[r] : i + 1;
      const Point_2d &a = p[i], &b = p[next];
      edges_[i] = {std::min(a.x, b.x),
                   std::max(a.x, b.x),
                   std::min(a.y, b.y),
                   std::max(a.y, b.y),
                   static_cast<std::uint32_t>(i),
                   static_cast<std::uint32_t>(next)};
    }
}

// Calls found(i, j), i < j, for meeting edges until it returns true.
template <class Found>
void Simplicity_sweep::sweep(const Point_2d* p, Found&& found) {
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
      const Edge &first = a.index < e.index ? a : e, &second = a.index < e.index ? e : a;
      if (polygon_edges_meet(p[first.index], p[first.next], p[second.index], p[second.next], first.next == second.index,
                             second.next == first.index) &&
          found(first.index, second.index))
        return;
    }
    active_.push_back(e);
  }
}

bool Simplicity_sweep::is_simple(const Point_2d* p, std::size_t n) {
  make_edges(p, {0, n});
  bool simple = true;
  sweep(p, [&](std::size_t, std::size_t) { return !(simple = false); });
  return simple;
}

std::pair<std::size_t, std::size_t> Simplicity_sweep::smallest_meeting_pair(const Point_2d* p, std::size_t n) {
  return smallest_meeting_pair(p, {0, n});
}

std::pair<std::size_t, std::size_t> Simplicity_sweep::smallest_meeting_pair(const Point_2d* p,
                                                                            const std::vector<std::size_t>& starts) {
  make_edges(p, starts);
  std::pair<std::size_t, std::size_t> first{npos, npos};
  sweep(p, [&](std::size_t i, std::size_t j) {
    first = std::min(first, std::make_pair(i, j));
    return false;
  });
  return first;
}

}  // namespace internal
}  // namespace polyblend
