// polyblend internals: the level polygon of the repair, as a ring over
// vertex ids whose edges, and the guarded shadows of whose inserted
// vertices, are indexed in uniform grids (doc/blending.md, "Self-intersection
// repair").
#ifndef POLYBLEND_SRC_BLEND_REPAIR_INDEXED_RING_H
#define POLYBLEND_SRC_BLEND_REPAIR_INDEXED_RING_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/internal/Bbox_grid.h>

#include <cstddef>
#include <vector>

namespace polyblend::internal::repair {

constexpr Vertex_id none = static_cast<Vertex_id>(-1);
constexpr std::size_t npos = static_cast<std::size_t>(-1);

/// The point a fraction f of the way from a to b.
inline Point_2d between(const Point_2d& a, const Point_2d& b, double f) {
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}
inline Point_2d midpoint(const Point_2d& a, const Point_2d& b) { return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}; }

/// The ring of the level polygon over the positions of a Blender's state
/// (vertex id i at state[2 i], state[2 i + 1]). Its edges are indexed by
/// the id they start at. The shadow of an alive inserted vertex x is the
/// segment between its neighbours, the edge its drop would make; a shadow
/// clear of the other edges is guarded: indexed too, so that the changes
/// that would make it meet an edge are found and undone, and x stays
/// droppable.
class Indexed_ring {
 public:
  Indexed_ring(std::size_t vertex_count, std::size_t input_vertex_count);

  /// An empty ring on the state of a new frame.
  void reset(double* state);
  /// The same ring on `state` (the Blender's buffer may have moved).
  void use_state(double* state) { state_ = state; }

  Point_2d at(Vertex_id v) const { return {state_[2 * v], state_[2 * v + 1]}; }
  /// Sets the position of v without touching the indexes (v not in the ring, or about to be re-indexed).
  void set(Vertex_id v, const Point_2d& p) {
    state_[2 * v] = p.x;
    state_[2 * v + 1] = p.y;
  }
  bool alive(Vertex_id v) const { return next_[v] != none; }
  bool inserted(Vertex_id v) const { return v >= input_vertex_count_; }
  bool guarded(Vertex_id v) const { return guarded_[v] != 0; }
  Vertex_id next(Vertex_id v) const { return next_[v]; }
  Vertex_id prev(Vertex_id v) const { return prev_[v]; }
  /// The number of vertices of the ring.
  std::size_t size() const { return size_; }
  /// The ids of the ring in order, from its smallest.
  std::vector<Vertex_id> vertices() const;

  /// The ring of the root triangle u, v, w; its inserted vertices wait to be guarded.
  void start(Vertex_id u, Vertex_id v, Vertex_id w);
  /// Puts v between u and its successor, at p.
  void insert_after(Vertex_id u, Vertex_id v, const Point_2d& p);
  /// Puts v in the place and at the position of x, the successor of u, which leaves the ring.
  void take_over(Vertex_id u, Vertex_id v);
  /// Takes x out of the ring; its neighbours are joined.
  void unlink(Vertex_id x);
  /// Moves v, keeping the indexes of its edges and of the shadows it bounds.
  void move(Vertex_id v, const Point_2d& p);
  /// Indexes the edges of the ring afresh, at once, and no shadow: for
  /// changes of the positions that did not keep the indexes.
  void index_afresh(const std::vector<Vertex_id>& ring);

  /// Whether the edge from a meets another edge; `meeting` collects their starts.
  bool edge_meets(Vertex_id a, std::vector<Vertex_id>* meeting = nullptr);
  /// Whether the shadow of x meets an edge other than the two it replaces.
  bool shadow_meets(Vertex_id x, std::vector<Vertex_id>* meeting = nullptr);
  /// Whether the segment a -> b, an edge of the ring or about to become one
  /// in place of the edges around `replaced`, meets a guarded shadow other
  /// than those of a, b and `replaced`, whose shadows change with it;
  /// `meeting` collects their vertices.
  bool segment_meets_shadow(Vertex_id a, Vertex_id b, Vertex_id replaced, std::vector<Vertex_id>* meeting);
  bool edge_meets_shadow(Vertex_id a, std::vector<Vertex_id>* meeting) {
    return segment_meets_shadow(a, next_[a], a, meeting);
  }

  /// Where the changes since the last call touched the ring, and for the
  /// shadows that were not clear before: guarded exactly where clear.
  void guard_clear_shadows();
  /// Guards the waiting shadows that are clear now.
  void guard_waiting();

 private:
  struct Box {
    double x0, y0, x1, y1;
    double xmin() const { return x0; }
    double ymin() const { return y0; }
    double xmax() const { return x1; }
    double ymax() const { return y1; }
  };

  Box edge_box(Vertex_id a, Vertex_id b) const;
  static Box loose_box(const Box& b);
  static bool covers(const Box& outer, const Box& inner);
  void index_edge(Vertex_id a);
  void refit_edge(Vertex_id a);
  void unindex_edge(Vertex_id a) { edges_.erase(a); }
  void index_grids(Vertex_id v);
  void link(Vertex_id a, Vertex_id b) {
    next_[a] = b;
    prev_[b] = a;
  }
  template <std::size_t K>
  bool segment_meets(Vertex_id a, Vertex_id b, const Vertex_id (&skip)[K], std::vector<Vertex_id>* meeting);
  void refresh_shadow(Vertex_id v);
  void refresh_shadows_around(Vertex_id v);
  void guard_if_clear(Vertex_id v);

  double* state_ = nullptr;
  std::size_t input_vertex_count_;
  std::vector<Vertex_id> next_, prev_;
  std::vector<Box> box_;  // the indexed box of the edge that starts at each id (loose_box)
  Bbox_grid edges_;       // edges by the id they start at
  std::size_t size_ = 0;
  std::size_t indexed_size_ = 0;  // the ring's size when the grids were laid out
  std::vector<Box> shadow_box_;
  std::vector<char> guarded_;
  Bbox_grid shadows_;                 // guarded shadows by their vertex
  std::vector<Vertex_id> unguarded_;  // alive inserted vertices whose shadows are not guarded (yet)
  std::vector<Vertex_id> touched_;    // vertices whose shadows the changes since guard_clear_shadows changed
};

}  // namespace polyblend::internal::repair

#endif
