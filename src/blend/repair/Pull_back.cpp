#include "blend/repair/Pull_back.h"

#include <algorithm>

namespace polyblend::internal::repair {

void Pull_back::add(Vertex_id v, const Point_2d& from, const Point_2d& to) {
  if (!ring_.alive(v)) return ring_.set(v, to);
  movers_.push_back(v), fallback_.push_back(from), target_.push_back(to);
}

void Pull_back::move_to_targets() {
  for (std::size_t k = 0; k < movers_.size(); ++k) ring_.move(movers_[k], target_[k]);
}

// The movers at the ends of mover edges that meet another edge, and at the
// ends of the edges they meet, as indices into `movers_`: the vertices to
// pull back. `candidates` lists the movers whose edges are tested.
std::vector<std::size_t> Pull_back::offenders(const std::vector<std::size_t>& candidates) {
  std::vector<std::size_t> out;
  const auto add = [&](Vertex_id v) {
    const std::size_t k = mover_of_[v];
    if (k != npos && !marked_[k]) marked_[k] = 1, out.push_back(k);
  };
  // An edge and the edges it meets, a shadow's three vertices and the
  // edges it meets. Neighbouring movers share edges and shadows: each is
  // tested once, since a second test would find what the first found.
  if (++stamp_ == 0) {  // after 2^32 calls
    std::fill(edge_tested_.begin(), edge_tested_.end(), 0);
    std::fill(shadow_tested_.begin(), shadow_tested_.end(), 0);
    stamp_ = 1;
  }
  const auto test_edge = [&](Vertex_id a) {
    if (edge_tested_[a] == stamp_) return;
    edge_tested_[a] = stamp_;
    meeting_.clear();
    if (ring_.edge_meets(a, &meeting_)) {
      add(a), add(ring_.next(a));
      for (Vertex_id c : meeting_) add(c), add(ring_.next(c));
    }
    meeting_.clear();
    if (ring_.edge_meets_shadow(a, &meeting_)) {
      add(a), add(ring_.next(a));
      for (Vertex_id x : meeting_) add(ring_.prev(x)), add(x), add(ring_.next(x));
    }
  };
  const auto test_shadow = [&](Vertex_id x) {
    if (shadow_tested_[x] == stamp_) return;
    shadow_tested_[x] = stamp_;
    meeting_.clear();
    if (!ring_.guarded(x) || !ring_.shadow_meets(x, &meeting_)) return;
    add(ring_.prev(x)), add(x), add(ring_.next(x));
    for (Vertex_id c : meeting_) add(c), add(ring_.next(c));
  };
  for (std::size_t k : candidates) {
    const Vertex_id v = movers_[k];
    test_edge(ring_.prev(v)), test_edge(v);
    test_shadow(ring_.prev(v)), test_shadow(v), test_shadow(ring_.next(v));
  }
  for (std::size_t k : out) marked_[k] = 0;
  return out;
}

void Pull_back::place(const std::vector<std::size_t>& set, double f) {
  for (std::size_t k : set) {
    const Point_2d& a = fallback_[k];
    const Point_2d& b = target_[k];
    ring_.move(movers_[k], f == 0 ? a : f == 1 ? b : between(a, b, f));
  }
}

std::vector<std::size_t> Pull_back::pull(int steps) {
  for (std::size_t k = 0; k < movers_.size(); ++k) mover_of_[movers_[k]] = k;
  marked_.assign(movers_.size(), 0);
  std::vector<char> in_pulled(movers_.size(), 0);
  std::vector<std::size_t> all(movers_.size()), pulled;
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  // Only the edges at the movers just pulled changed: only they can meet
  // an edge they did not meet before.
  for (std::vector<std::size_t> found = offenders(all), added; !found.empty(); found = offenders(added)) {
    added.clear();
    for (std::size_t k : found)
      if (!in_pulled[k]) in_pulled[k] = 1, added.push_back(k);
    if (added.empty()) break;  // only where a fallback is not simple either
    pulled.insert(pulled.end(), added.begin(), added.end());
    place(added, 0);
  }
  double simple = 0, broken = 1;
  for (int step = 0; step < steps && !pulled.empty(); ++step) {
    const double f = 0.5 * (simple + broken);
    place(pulled, f);
    (offenders(pulled).empty() ? simple : broken) = f;
  }
  if (!pulled.empty()) place(pulled, simple);
  for (Vertex_id v : movers_) mover_of_[v] = npos;
  return pulled;
}

}  // namespace polyblend::internal::repair
