// polyblend internal: a uniform grid over boxes, for the local exact tests
// of the construction and of the blend's repair.
//
// Vertices and edges are stored in every cell their (conservative) bounding
// box overlaps, so a query by box finds every item whose exact geometry can
// meet the query's exact geometry; the exact predicates then decide. Cell
// indices come from one monotone function of the box bounds, which keeps the
// lookup conservative even when a bound lies outside the grid's extent.
// A box is anything with xmin(), ymin(), xmax() and ymax() (CGAL::Bbox_2,
// or the repair's own), so that the grid needs no CGAL.
#ifndef POLYBLEND_INTERNAL_BBOX_GRID_H
#define POLYBLEND_INTERNAL_BBOX_GRID_H

#include <polyblend/base/Hierarchy_topology.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace polyblend {
namespace internal {

class Bbox_grid {
 public:
  /// An empty grid of about `cells` cells over `extent`. The cells keep
  /// their memory, for the next items.
  template <class Box>
  void reset(const Box& extent, std::size_t cells) {
    side_ = std::max<int>(1, static_cast<int>(std::sqrt(static_cast<double>(std::max<std::size_t>(cells, 1)))));
    x0_ = extent.xmin();
    y0_ = extent.ymin();
    const double w = extent.xmax() - extent.xmin(), h = extent.ymax() - extent.ymin();
    inv_x_ = w > 0 ? side_ / w : 0.0;
    inv_y_ = h > 0 ? side_ / h : 0.0;
    cells_.resize(static_cast<std::size_t>(side_) * side_);
    for (Cell& c : cells_) c.clear();
    for (auto& slot : where_) slot = Range{};
  }

  template <class Box>
  void insert(Vertex_id id, const Box& box) {
    if (id >= where_.size()) where_.resize(id + 1);
    const Range r = range_of(box);
    where_[id] = r;
    for (int j = r.j0; j <= r.j1; ++j)
      for (int i = r.i0; i <= r.i1; ++i) cell(i, j).push_back(id);
  }

  /// Takes the item out; an id never inserted, or erased, is no item.
  void erase(Vertex_id id) {
    if (id >= where_.size()) return;
    Range& r = where_[id];
    for (int j = r.j0; j <= r.j1; ++j)
      for (int i = r.i0; i <= r.i1; ++i) {
        Cell& c = cell(i, j);
        auto it = std::find(c.begin(), c.end(), id);
        *it = c.back();
        c.pop_back();
      }
    r = Range{};
  }

  /// Calls f(id) once for every item whose box may meet `box`; stops early
  /// when f returns true, and then returns true.
  template <class Box, class F>
  bool any_of(const Box& box, F&& f) {
    const Range r = range_of(box);
    if (++stamp_ == 0) {
      std::fill(seen_.begin(), seen_.end(), 0);
      stamp_ = 1;
    }
    if (seen_.size() < where_.size()) seen_.resize(where_.size(), 0);
    for (int j = r.j0; j <= r.j1; ++j)
      for (int i = r.i0; i <= r.i1; ++i)
        for (Vertex_id id : cell(i, j)) {
          if (seen_[id] == stamp_) continue;
          seen_[id] = stamp_;
          if (f(id)) return true;
        }
    return false;
  }

 private:
  using Cell = std::vector<Vertex_id>;
  struct Range {
    int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
  };

  int clamp_index(double t) const {
    if (!(t > 0)) return 0;  // also catches NaN
    if (t >= side_) return side_ - 1;
    return static_cast<int>(t);
  }
  template <class Box>
  Range range_of(const Box& b) const {
    return {clamp_index((b.xmin() - x0_) * inv_x_), clamp_index((b.xmax() - x0_) * inv_x_),
            clamp_index((b.ymin() - y0_) * inv_y_), clamp_index((b.ymax() - y0_) * inv_y_)};
  }
  Cell& cell(int i, int j) { return cells_[static_cast<std::size_t>(j) * side_ + i]; }

  int side_ = 1;
  double x0_ = 0, y0_ = 0, inv_x_ = 0, inv_y_ = 0;
  std::vector<Cell> cells_;
  std::vector<Range> where_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

}  // namespace internal
}  // namespace polyblend

#endif
