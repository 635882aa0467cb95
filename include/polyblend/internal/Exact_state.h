// polyblend internal: the alive polygon of every shape, with its spatial
// indices and the exact local tests of removal and insertion.
//
// Construction and verification both replay events on this state; every
// decision here is an exact predicate on the stored kernel points.
#ifndef POLYBLEND_INTERNAL_EXACT_STATE_H
#define POLYBLEND_INTERNAL_EXACT_STATE_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/internal/Alive_ring.h>
#include <polyblend/internal/Bbox_grid.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/enum.h>

#include <cstddef>
#include <vector>

namespace polyblend {
namespace internal {

/// Returned by the tests when nothing blocks.
constexpr Vertex_id no_vertex = static_cast<Vertex_id>(-1);

template <class Traits>
class Exact_state {
 public:
  using Point_2 = typename Traits::Point_2;

  /// The input shapes (already validated), each its rings' points ring after
  /// ring with `ring_sizes` vertices per ring, as the alive rings. The
  /// indices hold every ring, so that the local tests see the other rings too.
  Exact_state(std::vector<std::vector<Point_2>> input, const std::vector<std::size_t>& ring_sizes, const Traits& traits)
      : traits_(traits), ring_(ring_sizes), shapes_(input.size()) {
    for (std::size_t s = 0; s < shapes_.size(); ++s) {
      Shape& shape = shapes_[s];
      shape.points = std::move(input[s]);
      for (const Point_2& p : shape.points) shape.boxes.push_back(traits_.construct_bbox_2_object()(p));
      for (const CGAL::Bbox_2& b : shape.boxes) shape.extent += b;
    }
    rebuild_indices();
  }

  const Traits& traits() const { return traits_; }
  const Alive_ring& ring() const { return ring_; }
  std::size_t shape_count() const { return shapes_.size(); }
  const Point_2& point(std::size_t s, Vertex_id v) const { return shapes_[s].points[v]; }
  const std::vector<Point_2>& points(std::size_t s) const { return shapes_[s].points; }
  std::vector<std::vector<Point_2>> take_points() {
    std::vector<std::vector<Point_2>> out;
    for (Shape& shape : shapes_) out.push_back(std::move(shape.points));
    return out;
  }

  CGAL::Orientation orientation(const Point_2& p, const Point_2& q, const Point_2& r) const {
    return traits_.orientation_2_object()(p, q, r);
  }

  /// The vertex of shape s that keeps v from being removed (it lies in the
  /// closed triangle (prev(v), v, next(v))), or no_vertex when the removal
  /// keeps the polygon simple and its orientation (doc/hierarchy.md).
  Vertex_id removal_blocker(std::size_t s, Vertex_id v) {
    const Vertex_id u = ring_.prev(v), w = ring_.next(v);
    const Shape& shape = shapes_[s];
    const Point_2 &pu = shape.points[u], &pv = shape.points[v], &pw = shape.points[w];
    const CGAL::Orientation o = orientation(pu, pv, pw);
    if (o == CGAL::COLLINEAR)
      return traits_.collinear_are_strictly_ordered_along_line_2_object()(pu, pv, pw) ? no_vertex : u;
    Vertex_id blocker = no_vertex;
    const CGAL::Bbox_2 box = shape.boxes[u] + shape.boxes[v] + shape.boxes[w];
    shapes_[s].vertex_index.any_of(box, [&](Vertex_id x) {
      if (x == u || x == v || x == w || !in_closed_triangle(o, pu, pv, pw, shape.points[x])) return false;
      blocker = x;
      return true;
    });
    return blocker;
  }

  /// The first shape in which v cannot be removed, with its blocker.
  std::pair<std::size_t, Vertex_id> removal_blocker(Vertex_id v) {
    for (std::size_t s = 0; s < shapes_.size(); ++s) {
      const Vertex_id b = removal_blocker(s, v);
      if (b != no_vertex) return {s, b};
    }
    return {shapes_.size(), no_vertex};
  }

  /// Whether point m of shape s may go between the consecutive alive vertices
  /// a and next(a): always on the open edge; off it, only when the closed
  /// triangle (a, m, b) meets no other vertex and no other edge.
  bool insertion_valid(std::size_t s, Vertex_id a, const Point_2& m) {
    const Vertex_id b = ring_.next(a);
    Shape& shape = shapes_[s];
    const Point_2 &pa = shape.points[a], &pb = shape.points[b];
    const CGAL::Orientation o = orientation(pa, m, pb);
    if (o == CGAL::COLLINEAR) return traits_.collinear_are_strictly_ordered_along_line_2_object()(pa, m, pb);
    const CGAL::Bbox_2 box = shape.boxes[a] + shape.boxes[b] + traits_.construct_bbox_2_object()(m);
    const bool vertex_inside = shape.vertex_index.any_of(
        box, [&](Vertex_id x) { return x != a && x != b && in_closed_triangle(o, pa, m, pb, shape.points[x]); });
    if (vertex_inside) return false;
    const Vertex_id before_a = ring_.prev(a);
    const bool edge_meets = shape.edge_index.any_of(box, [&](Vertex_id e) {
      if (e == a) return false;
      const Point_2 &p = shape.points[e], &q = shape.points[ring_.next(e)];
      if (e == before_a) return in_closed_cone(pa, pb, m, p);  // edge (p, a) leaves a
      if (e == b) return in_closed_cone(pb, pa, m, q);         // edge (b, q) leaves b
      return segment_meets_closed_triangle(o, pa, m, pb, p, q);
    });
    return !edge_meets;
  }

  /// Inserts the new vertex with one point per shape after alive vertex a;
  /// no test is made here. Returns its id.
  Vertex_id insert(Vertex_id a, const std::vector<Point_2>& points) {
    const Vertex_id b = ring_.next(a);
    for (std::size_t s = 0; s < shapes_.size(); ++s) {
      Shape& shape = shapes_[s];
      shape.points.push_back(points[s]);
      shape.boxes.push_back(traits_.construct_bbox_2_object()(points[s]));
      shape.edge_index.erase(a);
    }
    const Vertex_id m = ring_.insert_after(a);
    for (Shape& shape : shapes_) {
      shape.vertex_index.insert(m, shape.boxes[m]);
      shape.edge_index.insert(a, shape.boxes[a] + shape.boxes[m]);
      shape.edge_index.insert(m, shape.boxes[m] + shape.boxes[b]);
    }
    return m;
  }

  /// Undoes the last `insert` (used to try a refinement before committing it).
  void undo_insert() {
    const Vertex_id m = static_cast<Vertex_id>(ring_.capacity() - 1);
    const Vertex_id a = ring_.prev(m), b = ring_.next(m);
    for (Shape& shape : shapes_) {
      join_edges_around(shape, a, m, b);
      shape.points.pop_back();
      shape.boxes.pop_back();
    }
    ring_.drop_last_inserted();
  }

  /// Removes alive vertex v from every shape; no test is made here.
  void erase(Vertex_id v) {
    const Vertex_id u = ring_.prev(v), w = ring_.next(v);
    for (Shape& shape : shapes_) join_edges_around(shape, u, v, w);
    ring_.erase(v);
    // Keeps the cells about as many as the alive vertices, so that the late,
    // large triangles do not scan a grid made for the input's density.
    if (ring_.size() * 4 < indexed_size_ && ring_.size() > 16) rebuild_indices();
  }

 private:
  struct Shape {
    std::vector<Point_2> points;
    std::vector<CGAL::Bbox_2> boxes;
    CGAL::Bbox_2 extent;
    Bbox_grid vertex_index;
    Bbox_grid edge_index;  // an edge is stored under the id it starts at
  };

  bool in_closed_triangle(CGAL::Orientation o, const Point_2& p, const Point_2& q, const Point_2& r,
                          const Point_2& x) const {
    const CGAL::Orientation away = CGAL::opposite(o);
    return orientation(p, q, x) != away && orientation(q, r, x) != away && orientation(r, p, x) != away;
  }

  // Whether segment (p, q) meets the closed triangle (a, m, b) of orientation
  // o: an end inside, or a side met. Predicates only: the triangle of a
  // midpoint is a sliver, on which a constructive test would compute with
  // exact rationals.
  bool segment_meets_closed_triangle(CGAL::Orientation o, const Point_2& a, const Point_2& m, const Point_2& b,
                                     const Point_2& p, const Point_2& q) const {
    if (in_closed_triangle(o, a, m, b, p) || in_closed_triangle(o, a, m, b, q)) return true;
    using Segment_2 = typename Traits::Segment_2;
    const auto meets = traits_.do_intersect_2_object();
    const Segment_2 pq(p, q);
    return meets(pq, Segment_2(a, m)) || meets(pq, Segment_2(m, b)) || meets(pq, Segment_2(b, a));
  }

  // Whether the ray from apex through x lies in the closed cone spanned by the
  // rays to a and b (an angle below pi): how an edge that leaves a corner of
  // an insertion triangle would enter it.
  bool in_closed_cone(const Point_2& apex, const Point_2& a, const Point_2& b, const Point_2& x) const {
    const CGAL::Orientation o = orientation(apex, a, b);
    const CGAL::Orientation sa = orientation(apex, a, x), sb = orientation(apex, b, x);
    return (sa == o || sa == CGAL::COLLINEAR) && (sb == CGAL::opposite(o) || sb == CGAL::COLLINEAR);
  }

  // Takes vertex `gone` between a and b out of a shape's indexes: its edge
  // and a's go, the edge a -> b comes.
  static void join_edges_around(Shape& shape, Vertex_id a, Vertex_id gone, Vertex_id b) {
    shape.vertex_index.erase(gone);
    shape.edge_index.erase(gone);
    shape.edge_index.erase(a);
    shape.edge_index.insert(a, shape.boxes[a] + shape.boxes[b]);
  }

  void rebuild_indices() {
    indexed_size_ = ring_.size();
    const std::vector<Vertex_id> alive = ring_.sequence();
    for (Shape& shape : shapes_) {
      shape.vertex_index.reset(shape.extent, alive.size());
      shape.edge_index.reset(shape.extent, alive.size());
      for (Vertex_id v : alive) {
        shape.vertex_index.insert(v, shape.boxes[v]);
        shape.edge_index.insert(v, shape.boxes[v] + shape.boxes[ring_.next(v)]);
      }
    }
  }

  Traits traits_;
  Alive_ring ring_;
  std::vector<Shape> shapes_;
  std::size_t indexed_size_ = 0;
};

}  // namespace internal
}  // namespace polyblend

#endif
