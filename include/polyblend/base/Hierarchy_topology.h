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

/// The topology of a compatible hierarchy: vertex counts, the event log and
/// the triangles (one per removal, in event order, then the root).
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
        triangles_(std::move(triangles)) {}

  /// N, the vertex count of every input shape.
  std::size_t input_vertex_count() const noexcept { return input_vertex_count_; }
  /// V = N plus the inserted vertices: the size of every shape's point array.
  std::size_t vertex_count() const noexcept { return vertex_count_; }
  /// The refinement vertices, ids N to V - 1.
  std::size_t inserted_vertex_count() const noexcept { return vertex_count_ - input_vertex_count_; }
  /// The construction log, in order.
  const std::vector<Hierarchy_event>& events() const noexcept { return events_; }
  /// One triangle per removal event, in event order, then the root.
  const std::vector<Hierarchy_triangle>& triangles() const noexcept { return triangles_; }
  /// Index of the root triangle (the last one).
  std::size_t root() const noexcept { return triangles_.empty() ? 0 : triangles_.size() - 1; }
  /// The number of levels above level 0: the level of the root.
  int level_count() const noexcept { return triangles_.empty() ? 0 : triangles_.back().level; }

  /// The vertex ids of the polygon at `level` (0 = the input, `level_count()`
  /// = the root triangle), in boundary order starting at the smallest id.
  /// Level L is the state after every event whose level is at most L.
  std::vector<Vertex_id> polygon_at_level(int level) const;

 private:
  std::size_t input_vertex_count_ = 0;
  std::size_t vertex_count_ = 0;
  std::vector<Hierarchy_event> events_;
  std::vector<Hierarchy_triangle> triangles_;
};

/// Replays `events` on a ring of `input_vertex_count` vertices and derives the
/// triangles, levels, parents and root by the rules of doc/hierarchy.md.
/// Throws Topology_error at the first event that cannot be replayed.
Hierarchy_topology derive_topology(std::size_t input_vertex_count, std::vector<Hierarchy_event> events);

}  // namespace polyblend

#endif
