/// \file
/// The shape-independent part of a compatible hierarchy.
///
/// A hierarchy is the log of a construction: insertions of refinement
/// vertices and removals of vertices, shared by all shapes. Triangles, levels,
/// parents and the root follow from the events by the rules of doc/hierarchy.md;
/// `derive_topology` applies them, and the verifier compares a stored topology
/// against the derived one. No CGAL here: the numeric stage uses this too.
#ifndef POLYBLEND_HIERARCHY_TOPOLOGY_H
#define POLYBLEND_HIERARCHY_TOPOLOGY_H

#include <polyblend/base/Error.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace polyblend {

/// Vertex ids: `0..N-1` are the input vertices in input order, inserted
/// vertices get `N, N+1, ...` in creation order.
using Vertex_id = std::uint32_t;

/// One step of the construction log.
struct Hierarchy_event {
  /// A refinement vertex entering the polygon, or a vertex leaving it with its triangle.
  enum class Kind { insert, remove };
  Kind kind = Kind::remove;  ///< what happens
  Vertex_id vertex = 0;      ///< the vertex inserted or removed
  /// insert: the consecutive alive vertices the new vertex goes between.
  Vertex_id after = 0;
  Vertex_id before = 0;  ///< insert: the successor of `after`; see `after`
  /// remove: the level of the triangle. insert: the level of the removal that
  /// follows it (an insertion belongs to the step of that removal).
  int level = 0;

  /// Vertex v enters between the alive neighbours `after` and `before`.
  static Hierarchy_event insertion(Vertex_id v, Vertex_id after, Vertex_id before, int level) {
    return {Kind::insert, v, after, before, level};
  }
  /// Vertex v leaves, making the triangle of `level` with its two neighbours.
  static Hierarchy_event removal(Vertex_id v, int level) { return {Kind::remove, v, 0, 0, level}; }
};

/// A triangle of the hierarchy: the detail vertex, the directed base edge
/// (from the detail vertex's predecessor to its successor), the level and the
/// index of the parent triangle (`no_parent` for the root).
struct Hierarchy_triangle {
  /// The parent of the root.
  static constexpr std::size_t no_parent = static_cast<std::size_t>(-1);
  Vertex_id detail = 0;                   ///< the removed vertex
  std::array<Vertex_id, 2> base{{0, 0}};  ///< its predecessor and successor when it was removed
  int level = 0;                          ///< the level of its removal
  std::size_t parent = no_parent;         ///< the triangle whose removal later removes a base vertex (or the root)

  /// All four members equal; the verifier compares stored triangles with derived ones.
  friend bool operator==(const Hierarchy_triangle& a, const Hierarchy_triangle& b) {
    return a.detail == b.detail && a.base == b.base && a.level == b.level && a.parent == b.parent;
  }
};

/// The rings of a hierarchy's shapes (doc/hierarchy.md, Rings): ring j
/// holds the next `sizes[j]` input vertex ids after ring j - 1's, and
/// `part_of[j]` names the outer ring that ring j is a hole of, or is `outer`
/// (as in Shape_2d). Every shape has these rings; a polygon is one outer ring.
struct Hierarchy_rings {
  /// `part_of` of an outer ring.
  static constexpr std::size_t outer = static_cast<std::size_t>(-1);
  std::vector<std::size_t> sizes;    ///< input vertices per ring
  std::vector<std::size_t> part_of;  ///< per ring, its part, or `outer`

  /// One outer ring of n vertices.
  static Hierarchy_rings one_ring(std::size_t n) { return {{n}, {outer}}; }
  /// The number of rings.
  std::size_t count() const noexcept { return sizes.size(); }
  /// Whether ring j is a hole.
  bool is_hole(std::size_t j) const { return part_of[j] != outer; }
  /// The input vertices of all rings.
  std::size_t vertex_count() const noexcept;
  /// The first input vertex id of ring j.
  std::size_t first_vertex(std::size_t j) const;
  /// The first outer ring, whose root triangle is the hierarchy's root.
  std::size_t first_part() const;
  /// The ring whose root triangle places ring j's (doc/hierarchy.md, Rings):
  /// a hole's part; for another part the first part; for the first part `outer`.
  std::size_t placing_ring(std::size_t j) const;
  /// An empty string if the rings can be a hierarchy's (at least one ring,
  /// every ring of at least 3 vertices, `part_of` as long as `sizes`, every
  /// hole naming an outer ring), else why not.
  std::string problem() const;

  /// The same sizes and nesting.
  friend bool operator==(const Hierarchy_rings& a, const Hierarchy_rings& b) {
    return a.sizes == b.sizes && a.part_of == b.part_of;
  }
};

/// Events that cannot be replayed (a vertex that is not alive, a level out of
/// order, ...). `event()` is the index of the offending event.
class Topology_error : public Error {
 public:
  /// `what()` becomes "event E: reason".
  Topology_error(std::size_t event, const std::string& reason)
      : Error("event " + std::to_string(event) + ": " + reason), event_(event), reason_(reason) {}
  /// The index of the event that cannot be replayed.
  std::size_t event() const noexcept { return event_; }
  /// Why, without the event index.
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::size_t event_;
  std::string reason_;
};

/// The topology of a compatible hierarchy: vertex counts, the rings, the
/// event log and the triangles (one per removal, in event order, then one
/// root per ring, in ring order).
class Hierarchy_topology {
 public:
  /// The empty topology, of no vertices.
  Hierarchy_topology() = default;
  /// Takes the parts as they are; `derive_topology` builds a consistent one.
  Hierarchy_topology(std::size_t input_vertex_count, std::size_t vertex_count, std::vector<Hierarchy_event> events,
                     std::vector<Hierarchy_triangle> triangles)
      : input_vertex_count_(input_vertex_count),
        vertex_count_(vertex_count),
        events_(std::move(events)),
        triangles_(std::move(triangles)),
        rings_(Hierarchy_rings::one_ring(input_vertex_count)) {}
  /// The same, of shapes with `rings`.
  Hierarchy_topology(Hierarchy_rings rings, std::size_t vertex_count, std::vector<Hierarchy_event> events,
                     std::vector<Hierarchy_triangle> triangles)
      : input_vertex_count_(rings.vertex_count()),
        vertex_count_(vertex_count),
        events_(std::move(events)),
        triangles_(std::move(triangles)),
        rings_(std::move(rings)) {}

  /// N, the vertex count of every input shape.
  std::size_t input_vertex_count() const noexcept { return input_vertex_count_; }
  /// V = N plus the inserted vertices: the size of every shape's point array.
  std::size_t vertex_count() const noexcept { return vertex_count_; }
  /// The refinement vertices, ids N to V - 1.
  std::size_t inserted_vertex_count() const noexcept { return vertex_count_ - input_vertex_count_; }
  /// The construction log, in order.
  const std::vector<Hierarchy_event>& events() const noexcept { return events_; }
  /// One triangle per removal event, in event order, then one root per ring.
  const std::vector<Hierarchy_triangle>& triangles() const noexcept { return triangles_; }
  /// The rings of every shape.
  const Hierarchy_rings& rings() const noexcept { return rings_; }
  /// Index of ring j's root triangle.
  std::size_t ring_root(std::size_t j) const noexcept { return triangles_.size() - rings_.count() + j; }
  /// Index of the root triangle, the first part's ring root (the last
  /// triangle when there is one ring).
  std::size_t root() const noexcept { return triangles_.empty() ? 0 : ring_root(rings_.first_part()); }
  /// The number of levels above level 0: the level of the roots.
  int level_count() const noexcept { return triangles_.empty() ? 0 : triangles_.back().level; }

  /// The vertex ids of the polygon at `level` (0 = the input, `level_count()`
  /// = the root triangle), in boundary order starting at the smallest id.
  /// Level L is the state after every event whose level is at most L. With
  /// several rings, ring after ring, each as in `rings_at_level`.
  std::vector<Vertex_id> polygon_at_level(int level) const;
  /// The vertex ids of every ring at `level`, each in boundary order
  /// starting at its smallest id.
  std::vector<std::vector<Vertex_id>> rings_at_level(int level) const;

 private:
  std::size_t input_vertex_count_ = 0;
  std::size_t vertex_count_ = 0;
  std::vector<Hierarchy_event> events_;
  std::vector<Hierarchy_triangle> triangles_;
  Hierarchy_rings rings_;
};

/// Replays `events` on a ring of `input_vertex_count` vertices and derives the
/// triangles, levels, parents and root by the rules of doc/hierarchy.md.
/// Throws Topology_error at the first event that cannot be replayed.
Hierarchy_topology derive_topology(std::size_t input_vertex_count, std::vector<Hierarchy_event> events);

/// The same on shapes of `rings`; the rings' problem(), if any, is a
/// Topology_error of event 0.
Hierarchy_topology derive_topology(Hierarchy_rings rings, std::vector<Hierarchy_event> events);

}  // namespace polyblend

#endif
