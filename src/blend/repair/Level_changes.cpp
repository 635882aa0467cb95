#include "blend/repair/Level_changes.h"

#include <polyblend/blend/Blender.h>

#include <algorithm>
#include <cmath>

namespace polyblend::internal::repair {

namespace {
// A detail vertex sliding to free a drop: from the midpoint of its base
// edge to 1/4, 1/8, ... of it, then over a grid of 1/64 steps along it.
constexpr int slide_steps = 30;
constexpr int slide_grid = 64;
}  // namespace

Level_changes::Level_changes(const Numeric_hierarchy& h, Indexed_ring& ring, Pull_back& pull)
    : ring_(ring),
      pull_(pull),
      plans_(h.level_count() + 1),
      fresh_(h.topology().vertex_count(), 0),
      fresh_base_(h.topology().vertex_count()) {
  const auto& triangles = h.topology().triangles();
  std::vector<int> listed_at(fresh_.size(), -1);      // the level whose bases list a vertex
  std::vector<std::size_t> listed_as(fresh_.size());  // and its index there
  for (std::size_t t : h.reconstruction_order()) {
    const Hierarchy_triangle& tri = triangles[t];
    if (t == h.topology().root()) continue;
    Plan& plan = plans_[tri.level];
    plan.details.push_back({tri.detail, tri.base[0], tri.base[1]});
    for (Vertex_id b : tri.base)
      if (listed_at[b] != tri.level)
        listed_at[b] = tri.level, listed_as[b] = plan.bases.size(), plan.bases.push_back(b);
    plan.detail_bases.push_back({listed_as[tri.base[0]], listed_as[tri.base[1]]});
  }
  const auto& events = h.topology().events();
  for (auto e = events.rbegin(); e != events.rend(); ++e)
    if (e->kind == Hierarchy_event::Kind::insert) plans_[e->level].drops.push_back(e->vertex);
}

void Level_changes::reset() {
  std::fill(fresh_.begin(), fresh_.end(), 0);
  deferred_.clear();
}

void Level_changes::begin_level(int level, const double* state) {
  before_.clear();
  for (Vertex_id v : plans_[level].bases) before_.push_back({state[2 * v], state[2 * v + 1]});
}

// Every change of a level starts from its fallback, where the polygon is
// the one before the level: the base vertices where they were, each detail
// vertex on the midpoint of its base edge (or on the deferred inserted
// vertex it takes over). The level's inserted vertices are dropped there
// if that keeps the polygon simple, or sliding a detail vertex beside them
// along its base edge lets it, and deferred otherwise; the edges the drops
// leave are then kept simple with the rest. Then the base vertices move to
// their placed mean, the detail vertices following their base edges'
// midpoints, and are pulled back as far as needed; then the detail
// vertices move to their placed positions and are pulled back likewise.
void Level_changes::end_level(int level, Repair_report& report) {
  const Plan& plan = plans_[level];
  std::vector<Point_2d> placed_bases(plan.bases.size()), placed_details(plan.details.size());
  for (std::size_t k = 0; k < plan.bases.size(); ++k) {
    placed_bases[k] = ring_.at(plan.bases[k]);
    ring_.set(plan.bases[k], before_[k]);
  }
  for (std::size_t k = 0; k < plan.details.size(); ++k) placed_details[k] = ring_.at(plan.details[k][0]);
  const std::vector<char> taken_over = insert_details_at_fallback(plan, report);
  drop_or_defer(plan, report);
  move_bases_then_details(plan, placed_bases, placed_details, taken_over, report);
  ring_.guard_waiting();
}

void Level_changes::drop_or_defer(const Plan& plan, Repair_report& report) {
  for (Vertex_id x : plan.drops) {
    if (drop(x)) continue;
    if (drop_after_sliding(x))
      ++report.details_slid;
    else
      deferred_.push_back(x), ++report.drops_deferred;
  }
  retry_deferred();
  for (const auto& detail : plan.details) fresh_[detail[0]] = 0;
  ring_.guard_clear_shadows();
}

void Level_changes::move_bases_then_details(const Plan& plan, const std::vector<Point_2d>& placed_bases,
                                            const std::vector<Point_2d>& placed_details,
                                            const std::vector<char>& taken_over, Repair_report& report) {
  pull_.clear();
  for (std::size_t k = 0; k < plan.bases.size(); ++k)
    if (placed_bases[k].x != before_[k].x || placed_bases[k].y != before_[k].y)
      pull_.add(plan.bases[k], before_[k], placed_bases[k]);
  const std::size_t base_movers = pull_.size();
  for (std::size_t k = 0; k < plan.details.size(); ++k) {
    const auto& [u, w] = plan.detail_bases[k];
    const Vertex_id v = plan.details[k][0];
    if (!taken_over[k]) pull_.add(v, ring_.at(v), midpoint(placed_bases[u], placed_bases[w]));
  }
  pull_.move_to_targets();
  for (std::size_t k : pull_.pull()) (k < base_movers ? report.base_vertices_pulled : report.detail_vertices_pulled)++;

  pull_.clear();
  for (std::size_t k = 0; k < plan.details.size(); ++k) {
    const Vertex_id v = plan.details[k][0];
    pull_.add(v, ring_.at(v), placed_details[k]);
  }
  pull_.move_to_targets();
  report.detail_vertices_pulled += pull_.pull().size();
}

// Puts each detail vertex in between its base vertices, at its fallback.
// Returns which ones took a deferred inserted vertex's place.
std::vector<char> Level_changes::insert_details_at_fallback(const Plan& plan, Repair_report& report) {
  std::vector<char> taken_over(plan.details.size(), 0);
  for (std::size_t k = 0; k < plan.details.size(); ++k) {
    const auto& [v, u, w] = plan.details[k];
    while (ring_.next(u) != w && drop_deferred(ring_.next(u))) {
    }
    if (ring_.next(u) == w) {
      ring_.insert_after(u, v, midpoint(ring_.at(u), ring_.at(w)));
      fresh_[v] = 1, fresh_base_[v] = {ring_.at(u), ring_.at(w)};
    } else {
      deferred_.erase(std::find(deferred_.begin(), deferred_.end(), ring_.next(u)));
      ring_.take_over(u, v);
      taken_over[k] = 1;
      ++report.deferred_drops_taken_over;
    }
  }
  return taken_over;
}

// Drops the inserted vertex x if the polygon stays simple without it and
// the edge it leaves crosses no guarded shadow.
bool Level_changes::drop(Vertex_id x) {
  if (ring_.size() <= 3 || ring_.shadow_meets(x) ||
      ring_.segment_meets_shadow(ring_.prev(x), ring_.next(x), x, nullptr))
    return false;
  ring_.unlink(x);
  return true;
}

// A drop blocked at the fallback can often go when a detail vertex just
// put next to x slides along its base edge: toward x, the pocket between
// x's edges and its shortcut shrinks toward the one before the level;
// elsewhere on the edge, the shortcut may pass what blocked it.
bool Level_changes::drop_after_sliding(Vertex_id x) {
  for (const bool after : {true, false}) {
    const Vertex_id n = after ? ring_.next(x) : ring_.prev(x);
    if (!fresh_[n]) continue;
    const Point_2d home = ring_.at(n), toward = fresh_base_[n][after ? 0 : 1];
    const auto slide_frees_x = [&](const Point_2d& p) {
      ring_.move(n, p);
      return !offends(n, x) && drop(x);
    };
    for (int k = 1; k <= slide_steps; ++k)
      if (slide_frees_x(between(toward, home, std::ldexp(1.0, -k)))) return true;
    for (int k = 1; k < slide_grid; ++k)
      if (slide_frees_x(between(fresh_base_[n][0], fresh_base_[n][1], static_cast<double>(k) / slide_grid)))
        return true;
    ring_.move(n, home);
  }
  return false;
}

// Whether the edges at v, but the one to `dropping` (which its drop
// removes), meet another edge or a guarded shadow, or the guarded shadows
// of v's neighbours but `dropping` meet an edge.
bool Level_changes::offends(Vertex_id v, Vertex_id dropping) {
  for (Vertex_id a : {ring_.prev(v), v}) {
    if (a == dropping || ring_.next(a) == dropping) continue;
    if (ring_.edge_meets(a) || ring_.edge_meets_shadow(a, nullptr)) return true;
  }
  for (Vertex_id s : {ring_.prev(v), ring_.next(v)})
    if (s != dropping && ring_.guarded(s) && ring_.shadow_meets(s)) return true;
  return false;
}

bool Level_changes::drop_deferred(Vertex_id x) {
  if (!drop(x)) return false;
  deferred_.erase(std::find(deferred_.begin(), deferred_.end(), x));
  return true;
}

// Until no more go: a drop can free the next one.
void Level_changes::retry_deferred() {
  for (std::size_t count = deferred_.size() + 1; deferred_.size() < count;) {
    count = deferred_.size();
    deferred_.erase(std::remove_if(deferred_.begin(), deferred_.end(), [&](Vertex_id x) { return drop(x); }),
                    deferred_.end());
  }
}

std::vector<Vertex_id> Level_changes::force_deferred_drops() {
  std::vector<Vertex_id> shortcut_starts, out, meeting;
  for (Vertex_id x : deferred_) shortcut_starts.push_back(ring_.prev(x)), ring_.unlink(x);
  deferred_.clear();
  for (Vertex_id a : shortcut_starts) {
    meeting.clear();
    if (!ring_.alive(a) || !ring_.edge_meets(a, &meeting)) continue;
    out.push_back(a), out.push_back(ring_.next(a));
    for (Vertex_id c : meeting) out.push_back(c), out.push_back(ring_.next(c));
  }
  return out;
}

}  // namespace polyblend::internal::repair
