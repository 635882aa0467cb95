#include "blend/repair/Indexed_ring.h"

#include "base/exact_segments.h"

#include <algorithm>
#include <iterator>

namespace polyblend::internal::repair {

Indexed_ring::Indexed_ring(std::size_t vertex_count, std::size_t input_vertex_count)
    : input_vertex_count_(input_vertex_count),
      next_(vertex_count, none),
      prev_(vertex_count, none),
      box_(vertex_count),
      shadow_box_(vertex_count),
      guarded_(vertex_count, 0) {}

void Indexed_ring::reset(double* state) {
  state_ = state;
  size_ = indexed_size_ = 0;
  edges_.reset(Box{0, 0, 0, 0}, 1);
  shadows_.reset(Box{0, 0, 0, 0}, 1);
  std::fill(guarded_.begin(), guarded_.end(), 0);
  unguarded_.clear();
  touched_.clear();
  std::fill(next_.begin(), next_.end(), none);
  std::fill(prev_.begin(), prev_.end(), none);
}

std::vector<Vertex_id> Indexed_ring::vertices() const {
  Vertex_id first = 0;
  while (!alive(first)) ++first;
  std::vector<Vertex_id> ring;
  for (Vertex_id v = first; ring.empty() || v != first; v = next_[v]) ring.push_back(v);
  return ring;
}

void Indexed_ring::start(Vertex_id u, Vertex_id v, Vertex_id w) {
  link(u, v), link(v, w), link(w, u);
  for (Vertex_id a : {u, v, w}) index_edge(a);
  size_ = 3;
  for (Vertex_id a : {u, v, w})
    if (inserted(a)) unguarded_.push_back(a);
}

void Indexed_ring::insert_after(Vertex_id u, Vertex_id v, const Point_2d& p) {
  const Vertex_id w = next_[u];
  link(u, v), link(v, w);
  set(v, p);
  refit_edge(u), index_edge(v);
  ++size_;
  refresh_shadows_around(v);
  if (size_ > 2 * indexed_size_) index_grids(v);
}

void Indexed_ring::take_over(Vertex_id u, Vertex_id v) {
  const Vertex_id x = next_[u];
  unindex_edge(x);
  link(u, v), link(v, next_[x]);
  next_[x] = prev_[x] = none;
  refresh_shadow(x);
  set(v, at(x));
  refit_edge(u), index_edge(v);
  refresh_shadows_around(v);
}

void Indexed_ring::unlink(Vertex_id x) {
  const Vertex_id a = prev_[x], b = next_[x];
  unindex_edge(x);
  link(a, b);
  next_[x] = prev_[x] = none;
  refresh_shadow(x);
  refit_edge(a);
  --size_;
  refresh_shadow(a), refresh_shadow(b);
  touched_.insert(touched_.end(), {a, b});
}

void Indexed_ring::move(Vertex_id v, const Point_2d& p) {
  set(v, p);
  refit_edge(prev_[v]), refit_edge(v);
  refresh_shadow(prev_[v]), refresh_shadow(next_[v]);
}

void Indexed_ring::index_afresh(const std::vector<Vertex_id>& ring) {
  std::fill(guarded_.begin(), guarded_.end(), 0);
  for (Vertex_id v : ring) box_[v] = loose_box(edge_box(v, next_[v]));
  index_grids(ring.front());
}

// Lays the grids out anew over the indexed boxes of the ring through v,
// with four cells per edge of the ring (of one, two and four, four repaired
// the 20,000-vertex frames fastest): the ring grows level by level, and a
// grid laid out for the coarse polygon would hold the fine one's edges in
// few cells.
void Indexed_ring::index_grids(Vertex_id v) {
  Box extent = box_[v];
  Vertex_id a = v;
  do {
    const Box& b = box_[a];
    extent = {std::min(extent.x0, b.x0), std::min(extent.y0, b.y0), std::max(extent.x1, b.x1),
              std::max(extent.y1, b.y1)};
    a = next_[a];
  } while (a != v);
  edges_.reset(extent, 4 * size_);
  shadows_.reset(extent, 4 * size_);
  do {
    edges_.insert(a, box_[a]);
    if (guarded_[a]) shadows_.insert(a, shadow_box_[a]);
    a = next_[a];
  } while (a != v);
  indexed_size_ = size_;
}

Indexed_ring::Box Indexed_ring::edge_box(Vertex_id a, Vertex_id b) const {
  const Point_2d p = at(a), q = at(b);
  return {std::min(p.x, q.x), std::min(p.y, q.y), std::max(p.x, q.x), std::max(p.y, q.y)};
}

// An edge or a shadow is indexed with its box grown on every side by a
// thirty-second of its width plus height: the small moves of its vertices,
// the pull-back's bisection steps above all, then leave it inside, and the
// index does not change. Queries find a few more candidates, which the
// exact tests turn down. (Of the margins 1/8 to 1/64, 1/32 repaired the
// corpus frames fastest.)
Indexed_ring::Box Indexed_ring::loose_box(const Box& b) {
  const double margin = 0.03125 * ((b.x1 - b.x0) + (b.y1 - b.y0));
  return {b.x0 - margin, b.y0 - margin, b.x1 + margin, b.y1 + margin};
}

bool Indexed_ring::covers(const Box& outer, const Box& inner) {
  return outer.x0 <= inner.x0 && outer.y0 <= inner.y0 && inner.x1 <= outer.x1 && inner.y1 <= outer.y1;
}

void Indexed_ring::index_edge(Vertex_id a) {
  box_[a] = loose_box(edge_box(a, next_[a]));
  edges_.insert(a, box_[a]);
}

// After a move of its ends or a change of its end: indexed again only when
// it left its indexed box.
void Indexed_ring::refit_edge(Vertex_id a) {
  if (covers(box_[a], edge_box(a, next_[a]))) return;
  unindex_edge(a);
  index_edge(a);
}

// Whether the segment a -> b, an edge of the ring or about to become one,
// meets an indexed edge other than those starting at the ids in `skip`
// (the edges it replaces); `meeting` collects them.
template <std::size_t K>
bool Indexed_ring::segment_meets(Vertex_id a, Vertex_id b, const Vertex_id (&skip)[K],
                                 std::vector<Vertex_id>* meeting) {
  bool met = false;
  const Point_2d p = at(a), q = at(b);
  edges_.any_of(edge_box(a, b), [&](Vertex_id c) {
    const Vertex_id d = next_[c];
    if (std::find(std::begin(skip), std::end(skip), c) != std::end(skip)) return false;
    if (!polygon_edges_meet(p, q, at(c), at(d), c == b, d == a)) return false;
    met = true;
    if (meeting) meeting->push_back(c);
    return meeting == nullptr;  // the first answers a yes-or-no question
  });
  return met;
}

bool Indexed_ring::edge_meets(Vertex_id a, std::vector<Vertex_id>* meeting) {
  const Vertex_id skip[] = {a};
  return segment_meets(a, next_[a], skip, meeting);
}

bool Indexed_ring::shadow_meets(Vertex_id x, std::vector<Vertex_id>* meeting) {
  const Vertex_id replaced[] = {prev_[x], x};
  return segment_meets(prev_[x], next_[x], replaced, meeting);
}

bool Indexed_ring::segment_meets_shadow(Vertex_id a, Vertex_id b, Vertex_id replaced, std::vector<Vertex_id>* meeting) {
  bool met = false;
  shadows_.any_of(edge_box(a, b), [&](Vertex_id x) {
    const Vertex_id c = prev_[x], d = next_[x];
    if (x == a || x == b || x == replaced) return false;
    if (!polygon_edges_meet(at(a), at(b), at(c), at(d), b == c, d == a)) return false;
    met = true;
    if (meeting) meeting->push_back(x);
    return meeting == nullptr;
  });
  return met;
}

// Re-indexes the guarded shadow of v after v's neighbours moved or
// changed; a dropped vertex's shadow goes.
void Indexed_ring::refresh_shadow(Vertex_id v) {
  if (!guarded_[v]) return;
  if (alive(v) && covers(shadow_box_[v], edge_box(prev_[v], next_[v]))) return;
  shadows_.erase(v);
  guarded_[v] = alive(v);
  if (!guarded_[v]) return;
  shadow_box_[v] = loose_box(edge_box(prev_[v], next_[v]));
  shadows_.insert(v, shadow_box_[v]);
}

void Indexed_ring::refresh_shadows_around(Vertex_id v) {
  refresh_shadow(prev_[v]), refresh_shadow(v), refresh_shadow(next_[v]);
  touched_.insert(touched_.end(), {prev_[v], v, next_[v]});
}

// Guards the shadow of v if it is clear, unguards it if not.
void Indexed_ring::guard_if_clear(Vertex_id v) {
  if (!inserted(v) || !alive(v)) return;
  const bool clear = size_ > 3 && !shadow_meets(v);
  if (clear == static_cast<bool>(guarded_[v])) return;
  if (clear) {
    guarded_[v] = 1;
    shadow_box_[v] = loose_box(edge_box(prev_[v], next_[v]));
    shadows_.insert(v, shadow_box_[v]);
    unguarded_.erase(std::find(unguarded_.begin(), unguarded_.end(), v));
  } else {
    shadows_.erase(v);
    guarded_[v] = 0;
    unguarded_.push_back(v);
  }
}

void Indexed_ring::guard_clear_shadows() {
  for (Vertex_id v : touched_)
    if (!guarded_[v] && inserted(v) && alive(v) &&
        std::find(unguarded_.begin(), unguarded_.end(), v) == unguarded_.end())
      unguarded_.push_back(v);
  for (Vertex_id v : touched_)
    if (guarded_[v]) guard_if_clear(v);
  touched_.clear();
  guard_waiting();
}

void Indexed_ring::guard_waiting() {
  unguarded_.erase(std::remove_if(unguarded_.begin(), unguarded_.end(), [&](Vertex_id v) { return !alive(v); }),
                   unguarded_.end());
  const std::vector<Vertex_id> waiting = unguarded_;
  for (Vertex_id v : waiting) guard_if_clear(v);
}

}  // namespace polyblend::internal::repair
