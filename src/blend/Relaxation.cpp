#include "blend/Relaxation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace polyblend::internal {

namespace {

// An order of elimination with little fill: minimum degree (the vertex with
// the fewest neighbours left goes first, the lowest id on a tie), on the
// graph of the triangles' edges without the held vertex.
std::vector<Vertex_id> minimum_degree_order(const Numeric_layout& layout, Vertex_id held) {
  const std::size_t vertices = layout.topology.vertex_count();
  std::vector<std::set<Vertex_id>> neighbours(vertices);
  for (std::size_t k = 0; k < layout.detail.size(); ++k) {
    const Vertex_id c[3] = {layout.base_start[k], layout.base_end[k], layout.detail[k]};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (a != b && c[a] != held && c[b] != held) neighbours[c[a]].insert(c[b]);
  }
  std::set<std::pair<std::size_t, Vertex_id>> queue;
  for (Vertex_id v = 0; v < vertices; ++v)
    if (v != held) queue.insert({neighbours[v].size(), v});
  std::vector<Vertex_id> order;
  order.reserve(vertices);
  while (!queue.empty()) {
    const Vertex_id v = queue.begin()->second;
    queue.erase(queue.begin());
    order.push_back(v);
    for (Vertex_id a : neighbours[v]) {
      queue.erase({neighbours[a].size(), a});
      neighbours[a].erase(v);
      for (Vertex_id b : neighbours[v])
        if (b != a) neighbours[a].insert(b);
      queue.insert({neighbours[a].size(), a});
    }
    neighbours[v].clear();
  }
  return order;
}

}  // namespace

Relaxation::Relaxation(const Numeric_layout& layout) {
  const std::size_t count = layout.detail.size(), vertices = layout.topology.vertex_count();
  const Vertex_id held = layout.base_start[0];
  vertex_ = minimum_degree_order(layout, held);
  unknowns_ = static_cast<std::uint32_t>(vertex_.size());
  vertex_.push_back(held);
  std::vector<std::uint32_t> position(vertices);
  for (std::uint32_t i = 0; i < vertex_.size(); ++i) position[vertex_[i]] = i;

  std::vector<double> diagonal(unknowns_, 0.0);
  std::vector<std::map<std::uint32_t, double>> upper(unknowns_);
  std::map<std::uint32_t, double> to_held;
  const auto add_edge = [&](std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    diagonal[a] += 1;
    if (b == unknowns_) {
      to_held[a] += 1;
    } else {
      diagonal[b] += 1;
      upper[a][b] -= 1;
    }
  };
  corners_.reserve(3 * count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t u = position[layout.base_start[k]], w = position[layout.base_end[k]],
                        v = position[layout.detail[k]];
    corners_.insert(corners_.end(), {u, w, v});
    add_edge(u, w);
    add_edge(u, v);
    add_edge(w, v);
  }
  held_edges_.assign(to_held.begin(), to_held.end());

  inverse_diagonal_.resize(unknowns_);
  column_start_.reserve(unknowns_ + 1);
  for (std::uint32_t i = 0; i < unknowns_; ++i) {
    const double inverse = 1.0 / diagonal[i];
    inverse_diagonal_[i] = inverse;
    column_start_.push_back(static_cast<std::uint32_t>(column_row_.size()));
    for (auto j = upper[i].begin(); j != upper[i].end(); ++j) {
      column_row_.push_back(j->first);
      column_value_.push_back(j->second * inverse);
      diagonal[j->first] -= j->second * j->second * inverse;
      for (auto k = std::next(j); k != upper[i].end(); ++k)
        upper[j->first][k->first] -= j->second * k->second * inverse;
    }
    upper[i].clear();
  }
  column_start_.push_back(static_cast<std::uint32_t>(column_row_.size()));
  rhs_.resize(unknowns_ + 1);
  x_.resize(unknowns_ + 1);
}

void Relaxation::solve() {
  for (std::uint32_t i = 0; i < unknowns_; ++i) {
    const Point_2d y = rhs_[i];
    for (std::uint32_t e = column_start_[i]; e < column_start_[i + 1]; ++e) {
      Point_2d& r = rhs_[column_row_[e]];
      r.x -= column_value_[e] * y.x;
      r.y -= column_value_[e] * y.y;
    }
    rhs_[i] = {y.x * inverse_diagonal_[i], y.y * inverse_diagonal_[i]};
  }
  for (std::uint32_t i = unknowns_; i-- > 0;) {
    Point_2d x = rhs_[i];
    for (std::uint32_t e = column_start_[i]; e < column_start_[i + 1]; ++e) {
      const Point_2d& s = rhs_[column_row_[e]];
      x.x -= column_value_[e] * s.x;
      x.y -= column_value_[e] * s.y;
    }
    rhs_[i] = x;
  }
}

void Relaxation::relax(double* state, const std::vector<Local_triangle>& local, int steps) {
  for (std::size_t i = 0; i < vertex_.size(); ++i) x_[i] = {state[2 * vertex_[i]], state[2 * vertex_[i] + 1]};
  const Point_2d held = x_[unknowns_];
  for (int step = 0; step < steps; ++step) {
    std::fill(rhs_.begin(), rhs_.end(), Point_2d{0.0, 0.0});
    for (std::size_t k = 0; k < local.size(); ++k) {
      const std::uint32_t* c = &corners_[3 * k];
      const Point_2d u = x_[c[0]], w = x_[c[1]], v = x_[c[2]];
      const Local_triangle& t = local[k];
      // The edges u -> w, u -> v, w -> v of the local triangle and of the current one.
      const Point_2d l[3] = {{t.base, 0.0}, {t.apex_x + 0.5 * t.base, t.apex_y}, {t.apex_x - 0.5 * t.base, t.apex_y}};
      const Point_2d d[3] = {{w.x - u.x, w.y - u.y}, {v.x - u.x, v.y - u.y}, {v.x - w.x, v.y - w.y}};
      double cos = 0.0, sin = 0.0;
      for (int e = 0; e < 3; ++e) {
        cos += l[e].x * d[e].x + l[e].y * d[e].y;
        sin += l[e].x * d[e].y - l[e].y * d[e].x;
      }
      // The best rotation of the local triangle onto the current one; none
      // for a current triangle that has collapsed to a point.
      const double norm = std::sqrt(cos * cos + sin * sin);
      if (norm > 0)
        cos /= norm, sin /= norm;
      else
        cos = 1.0, sin = 0.0;
      static constexpr int from[3] = {0, 0, 1}, to[3] = {1, 2, 2};
      for (int e = 0; e < 3; ++e) {
        const double tx = cos * l[e].x - sin * l[e].y, ty = sin * l[e].x + cos * l[e].y;
        rhs_[c[to[e]]].x += tx, rhs_[c[to[e]]].y += ty;
        rhs_[c[from[e]]].x -= tx, rhs_[c[from[e]]].y -= ty;
      }
    }
    for (const auto& [p, edges] : held_edges_) rhs_[p].x += edges * held.x, rhs_[p].y += edges * held.y;
    solve();
    std::copy(rhs_.begin(), rhs_.begin() + unknowns_, x_.begin());
  }
  for (std::size_t i = 0; i < unknowns_; ++i) state[2 * vertex_[i]] = x_[i].x, state[2 * vertex_[i] + 1] = x_[i].y;
}

}  // namespace polyblend::internal
