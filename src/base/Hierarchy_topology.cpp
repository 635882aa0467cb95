#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/internal/Alive_ring.h>

namespace polyblend {

namespace {

std::string id_text(Vertex_id v) { return std::to_string(v); }

// Replays the events one by one, checking that each can happen, and records
// the triangle of every removal.
class Replay {
 public:
  explicit Replay(std::size_t n) : ring_(n), last_level_(0), touched_at_(n, 0) {}

  void apply(std::size_t index, const Hierarchy_event& e) {
    if (e.kind == Hierarchy_event::Kind::insert)
      apply_insert(index, e);
    else
      apply_remove(index, e);
  }

  void finish(std::size_t end) {
    if (!pending_inserts_.empty())
      throw Topology_error(pending_inserts_.back(), "an insertion is not followed by a removal");
    if (ring_.size() != 3)
      throw Topology_error(end, "the events end with " + std::to_string(ring_.size()) +
                                    " alive vertices, not the 3 of the root triangle");
  }

  std::vector<Hierarchy_triangle> take_triangles() {
    add_root();
    assign_parents();
    return std::move(triangles_);
  }

  std::size_t vertex_count() const { return ring_.capacity(); }

 private:
  void apply_insert(std::size_t index, const Hierarchy_event& e) {
    if (e.vertex != ring_.capacity())
      throw Topology_error(index, "inserted vertex " + id_text(e.vertex) + " is not the next free id " +
                                      std::to_string(ring_.capacity()));
    if (!ring_.contains(e.after))
      throw Topology_error(index, "insertion after vertex " + id_text(e.after) + ", which is not alive");
    if (ring_.next(e.after) != e.before)
      throw Topology_error(
          index, "vertices " + id_text(e.after) + " and " + id_text(e.before) + " are not consecutive alive vertices");
    if (e.level < last_level_ || e.level > last_level_ + 1)
      throw Topology_error(index, "insertion level " + std::to_string(e.level) + " out of order after level " +
                                      std::to_string(last_level_));
    ring_.insert_after(e.after);
    touched_at_.push_back(0);
    pending_inserts_.push_back(index);
    pending_levels_.push_back(e.level);
  }

  void apply_remove(std::size_t index, const Hierarchy_event& e) {
    const Vertex_id v = e.vertex;
    if (!ring_.contains(v)) throw Topology_error(index, "removed vertex " + id_text(v) + " is not alive");
    if (ring_.size() <= 3) throw Topology_error(index, "removal with only 3 alive vertices (the root)");
    const int expected_first = last_level_ == 0 ? 1 : last_level_;
    if (e.level != expected_first && e.level != last_level_ + 1)
      throw Topology_error(index, "removal level " + std::to_string(e.level) + " does not follow level " +
                                      std::to_string(last_level_) + " (levels start at 1 and grow by 1)");
    for (int level : pending_levels_)
      if (level != e.level)
        throw Topology_error(index, "an insertion of level " + std::to_string(level) + " precedes a removal of level " +
                                        std::to_string(e.level));
    pending_inserts_.clear();
    pending_levels_.clear();
    if (touched_at_[v] == e.level)
      throw Topology_error(index, "vertex " + id_text(v) + " is adjacent to a vertex removed at the same level " +
                                      std::to_string(e.level));
    const Vertex_id u = ring_.prev(v), w = ring_.next(v);
    touched_at_[u] = touched_at_[w] = e.level;
    triangles_.push_back({v, {{u, w}}, e.level, Hierarchy_triangle::no_parent});
    ring_.erase(v);
    last_level_ = e.level;
  }

  void add_root() {
    const std::vector<Vertex_id> rest = ring_.sequence();  // starts at the smallest id
    const Vertex_id d = rest.front();
    triangles_.push_back({d, {{ring_.prev(d), ring_.next(d)}}, last_level_ + 1, Hierarchy_triangle::no_parent});
  }

  // The parent is the triangle of a base vertex with the smallest level above
  // the child's; on a tie the one of the first base vertex.
  void assign_parents() {
    const std::size_t root = triangles_.size() - 1;
    std::vector<std::size_t> triangle_of(ring_.capacity(), root);
    for (std::size_t t = 0; t < root; ++t) triangle_of[triangles_[t].detail] = t;
    for (std::size_t t = 0; t < root; ++t) {
      Hierarchy_triangle& tri = triangles_[t];
      const std::size_t a = triangle_of[tri.base[0]], b = triangle_of[tri.base[1]];
      tri.parent = triangles_[b].level < triangles_[a].level ? b : a;
    }
  }

  internal::Alive_ring ring_;
  int last_level_;
  std::vector<Hierarchy_triangle> triangles_;
  std::vector<std::size_t> pending_inserts_;
  std::vector<int> pending_levels_;
  // Per vertex id: the last level at which a neighbour of it was removed (0:
  // none), so that a level's removals are checked for adjacency in O(1).
  std::vector<int> touched_at_;
};

}  // namespace

Hierarchy_topology derive_topology(std::size_t input_vertex_count, std::vector<Hierarchy_event> events) {
  if (input_vertex_count < 3) throw Topology_error(0, "fewer than 3 input vertices");
  Replay replay(input_vertex_count);
  for (std::size_t i = 0; i < events.size(); ++i) replay.apply(i, events[i]);
  replay.finish(events.size());
  const std::size_t vertex_count = replay.vertex_count();
  std::vector<Hierarchy_triangle> triangles = replay.take_triangles();
  return Hierarchy_topology(input_vertex_count, vertex_count, std::move(events), std::move(triangles));
}

std::vector<Vertex_id> Hierarchy_topology::polygon_at_level(int level) const {
  internal::Alive_ring ring(input_vertex_count_);
  for (std::size_t i = 0; i < events_.size() && events_[i].level <= level; ++i) {
    const Hierarchy_event& e = events_[i];
    if (e.kind == Hierarchy_event::Kind::insert)
      ring.insert_after(e.after);
    else
      ring.erase(e.vertex);
  }
  return ring.sequence();
}

}  // namespace polyblend
