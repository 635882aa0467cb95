#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/internal/Alive_ring.h>

namespace polyblend {

namespace {

std::string id_text(Vertex_id v) { return std::to_string(v); }

// Replays the events one by one, checking that each can happen, and records
// the triangle of every removal.
class Replay {
 public:
  explicit Replay(const Hierarchy_rings& rings)
      : rings_(rings), ring_(rings.sizes), last_level_(0), touched_at_(ring_.capacity(), 0) {}

  void apply(std::size_t index, const Hierarchy_event& e) {
    if (e.kind == Hierarchy_event::Kind::insert)
      apply_insert(index, e);
    else
      apply_remove(index, e);
  }

  void finish(std::size_t end) {
    if (!pending_inserts_.empty())
      throw Topology_error(pending_inserts_.back(), "an insertion is not followed by a removal");
    for (std::size_t j = 0; j < ring_.ring_count(); ++j)
      if (ring_.ring_size(j) != 3)
        throw Topology_error(end, "the events end with " + std::to_string(ring_.ring_size(j)) + " alive vertices" +
                                      of_ring(j) + ", not the 3 of a root triangle");
  }

  std::vector<Hierarchy_triangle> take_triangles() {
    for (std::size_t j = 0; j < ring_.ring_count(); ++j) add_root(j);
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
    if (ring_.ring_size_of(v) <= 3)
      throw Topology_error(index, "removal with only 3 alive vertices" + of_ring(ring_.ring_of(v)) + " (its root)");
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

  // " of ring j", where there are rings to tell apart.
  std::string of_ring(std::size_t j) const { return ring_.ring_count() == 1 ? "" : " in ring " + std::to_string(j); }

  void add_root(std::size_t j) {
    const Vertex_id d = ring_.ring_sequence(j).front();  // the ring's smallest id
    triangles_.push_back({d, {{ring_.prev(d), ring_.next(d)}}, last_level_ + 1, Hierarchy_triangle::no_parent});
  }

  // The parent is the triangle of a base vertex with the smallest level above
  // the child's; on a tie the one of the first base vertex. A ring's root is
  // placed by the root of its placing ring.
  void assign_parents() {
    const std::size_t removals = triangles_.size() - ring_.ring_count();
    std::vector<std::size_t> triangle_of(ring_.capacity());
    for (Vertex_id v = 0; v < ring_.capacity(); ++v) triangle_of[v] = removals + ring_.ring_of(v);
    for (std::size_t t = 0; t < removals; ++t) triangle_of[triangles_[t].detail] = t;
    for (std::size_t t = 0; t < removals; ++t) {
      Hierarchy_triangle& tri = triangles_[t];
      const std::size_t a = triangle_of[tri.base[0]], b = triangle_of[tri.base[1]];
      tri.parent = triangles_[b].level < triangles_[a].level ? b : a;
    }
    for (std::size_t j = 0; j < ring_.ring_count(); ++j) {
      const std::size_t placing = rings_.placing_ring(j);
      if (placing != Hierarchy_rings::outer) triangles_[removals + j].parent = removals + placing;
    }
  }

  const Hierarchy_rings& rings_;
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

std::size_t Hierarchy_rings::vertex_count() const noexcept {
  std::size_t total = 0;
  for (std::size_t n : sizes) total += n;
  return total;
}

std::size_t Hierarchy_rings::first_vertex(std::size_t j) const {
  std::size_t first = 0;
  for (std::size_t k = 0; k < j; ++k) first += sizes[k];
  return first;
}

std::size_t Hierarchy_rings::first_part() const {
  for (std::size_t j = 0; j < part_of.size(); ++j)
    if (!is_hole(j)) return j;
  return 0;
}

std::size_t Hierarchy_rings::placing_ring(std::size_t j) const {
  if (is_hole(j)) return part_of[j];
  const std::size_t first = first_part();
  return j == first ? outer : first;
}

std::string Hierarchy_rings::problem() const {
  if (sizes.empty()) return "there are no rings";
  if (part_of.size() != sizes.size())
    return std::to_string(sizes.size()) + " rings but " + std::to_string(part_of.size()) + " nesting entries";
  for (std::size_t j = 0; j < sizes.size(); ++j) {
    const std::string ring = sizes.size() == 1 ? "the input" : "ring " + std::to_string(j);
    if (sizes[j] < 3) return ring + " has " + std::to_string(sizes[j]) + " vertices; a ring needs at least 3";
    if (is_hole(j) && (part_of[j] >= sizes.size() || is_hole(part_of[j])))
      return ring + " is a hole of ring " + std::to_string(part_of[j]) + ", which is not an outer ring";
  }
  return {};
}

Hierarchy_topology derive_topology(std::size_t input_vertex_count, std::vector<Hierarchy_event> events) {
  if (input_vertex_count < 3) throw Topology_error(0, "fewer than 3 input vertices");
  return derive_topology(Hierarchy_rings::one_ring(input_vertex_count), std::move(events));
}

Hierarchy_topology derive_topology(Hierarchy_rings rings, std::vector<Hierarchy_event> events) {
  if (const std::string problem = rings.problem(); !problem.empty()) throw Topology_error(0, problem);
  Replay replay(rings);
  for (std::size_t i = 0; i < events.size(); ++i) replay.apply(i, events[i]);
  replay.finish(events.size());
  const std::size_t vertex_count = replay.vertex_count();
  std::vector<Hierarchy_triangle> triangles = replay.take_triangles();
  return Hierarchy_topology(std::move(rings), vertex_count, std::move(events), std::move(triangles));
}

namespace {

internal::Alive_ring replayed_to(const Hierarchy_topology& t, int level) {
  internal::Alive_ring ring(t.rings().sizes);
  for (const Hierarchy_event& e : t.events()) {
    if (e.level > level) break;
    if (e.kind == Hierarchy_event::Kind::insert)
      ring.insert_after(e.after);
    else
      ring.erase(e.vertex);
  }
  return ring;
}

}  // namespace

std::vector<Vertex_id> Hierarchy_topology::polygon_at_level(int level) const {
  return replayed_to(*this, level).sequence();
}

std::vector<std::vector<Vertex_id>> Hierarchy_topology::rings_at_level(int level) const {
  const internal::Alive_ring ring = replayed_to(*this, level);
  std::vector<std::vector<Vertex_id>> out;
  for (std::size_t j = 0; j < ring.ring_count(); ++j) out.push_back(ring.ring_sequence(j));
  return out;
}

}  // namespace polyblend
