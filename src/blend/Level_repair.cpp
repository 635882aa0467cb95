#include <polyblend/blend/Blender.h>
#include "blend/Level_repair.h"
#include <polyblend/internal/Simplicity_sweep.h>
#include "base/exact_segments.h"
#include <polyblend/base/shape_measures.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace polyblend {
namespace internal {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using Box_point = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<Box_point>;
using Indexed_edge = std::pair<Box, Vertex_id>;  // an edge by the id it starts at

constexpr Vertex_id none = static_cast<Vertex_id>(-1);
constexpr std::size_t npos = static_cast<std::size_t>(-1);
// Bisection steps of a pull-back: the blend factor to 2^-24.
constexpr int bisection_steps = 24;
// Of the return to the unrepaired polygon, which moves every vertex:
// the factor to 2^-10, a thousandth of each vertex's way, is enough.
constexpr int return_bisection_steps = 10;
// A detail vertex sliding to free a drop: from the midpoint of its base
// edge to 1/4, 1/8, ... of it, then over a grid of 1/64 steps along it.
constexpr int slide_steps = 30;
constexpr int slide_grid = 64;
// The last resort's search: a grid of 1/64 steps, then bisection to 2^-22.
constexpr int pull_grid = 64;
constexpr int pull_bisection_steps = 16;

// What the reconstruction of one level changes.
struct Level_plan {
  std::vector<Vertex_id> bases;                  // the base vertices, each once
  std::vector<std::array<Vertex_id, 3>> details;  // detail vertex, base start, base end
  std::vector<std::array<std::size_t, 2>> detail_bases;  // per detail: its base vertices' indices in `bases`
  std::vector<Vertex_id> drops;                  // inserted vertices, latest insertion first
};

}  // namespace

struct Level_repair::Engine {
  const Numeric_hierarchy& h;
  std::vector<Level_plan> plans;  // by level
  double* state = nullptr;
  std::size_t heaviest = 0;  // the shape of the last resort
  // The level polygon: a ring over vertex ids, its edges in an R-tree.
  std::vector<Vertex_id> next, prev;
  std::vector<Box> box;  // of the edge that starts at each id
  bgi::rtree<Indexed_edge, bgi::quadratic<16>> edges;
  std::size_t size = 0;
  std::vector<Vertex_id> deferred;  // inserted vertices whose drop would have broken the polygon
  // The detail vertices of the level still at their fallback, and the base
  // edge each was put on (its two ends' positions then).
  std::vector<char> fresh;
  std::vector<std::array<Point_2d, 2>> fresh_base;
  // The shadow of an alive inserted vertex x: the segment between its
  // neighbours, the edge its drop would make. A shadow clear of the other
  // edges is guarded: the pull-backs keep it clear, so that x stays
  // droppable (doc/blending.md).
  std::vector<Box> shadow_box;
  std::vector<char> guarded;
  bgi::rtree<Indexed_edge, bgi::quadratic<16>> shadows;
  std::vector<Vertex_id> unguarded;  // alive inserted vertices whose shadows are not guarded (yet)
  std::vector<Vertex_id> touched;    // vertices whose shadows the level's fallback changed
  // Per level: the base vertices' positions before it, the movers of a pull-back.
  std::vector<Point_2d> before;
  std::vector<Vertex_id> movers;
  std::vector<Point_2d> fallback, target;
  std::vector<std::size_t> mover_of;  // per vertex id: its index in `movers`, or npos
  std::vector<char> marked;           // per mover
  std::vector<Indexed_edge> hits, shadow_hits;
  std::vector<Vertex_id> meeting;

  explicit Engine(const Numeric_hierarchy& hierarchy)
      : h(hierarchy),
        plans(hierarchy.level_count() + 1),
        next(hierarchy.topology().vertex_count(), none),
        prev(next.size(), none),
        box(next.size()),
        fresh(next.size(), 0),
        fresh_base(next.size()),
        shadow_box(next.size()),
        guarded(next.size(), 0),
        mover_of(next.size(), npos) {
    const auto& triangles = h.topology().triangles();
    std::vector<int> listed_at(next.size(), -1);  // the level whose bases list a vertex
    std::vector<std::size_t> listed_as(next.size());  // and its index there
    for (std::size_t t : h.reconstruction_order()) {
      const Hierarchy_triangle& tri = triangles[t];
      if (t == h.topology().root()) continue;
      Level_plan& plan = plans[tri.level];
      plan.details.push_back({tri.detail, tri.base[0], tri.base[1]});
      for (Vertex_id b : tri.base)
        if (listed_at[b] != tri.level) listed_at[b] = tri.level, listed_as[b] = plan.bases.size(), plan.bases.push_back(b);
      plan.detail_bases.push_back({listed_as[tri.base[0]], listed_as[tri.base[1]]});
    }
    const auto& events = h.topology().events();
    for (auto e = events.rbegin(); e != events.rend(); ++e)
      if (e->kind == Hierarchy_event::Kind::insert) plans[e->level].drops.push_back(e->vertex);
  }

  Point_2d at(Vertex_id v) const { return {state[2 * v], state[2 * v + 1]}; }
  void set(Vertex_id v, const Point_2d& p) {
    state[2 * v] = p.x;
    state[2 * v + 1] = p.y;
  }

  // ----- the indexed ring --------------------------------------------------------

  Box edge_box(Vertex_id a, Vertex_id b) const {
    const Point_2d p = at(a), q = at(b);
    return Box(Box_point(std::min(p.x, q.x), std::min(p.y, q.y)), Box_point(std::max(p.x, q.x), std::max(p.y, q.y)));
  }
  void index_edge(Vertex_id a) {
    box[a] = edge_box(a, next[a]);
    edges.insert({box[a], a});
  }
  void unindex_edge(Vertex_id a) { edges.remove(Indexed_edge{box[a], a}); }
  void link(Vertex_id a, Vertex_id b) {
    next[a] = b;
    prev[b] = a;
  }

  // Whether the segment a -> b, an edge of the ring or about to become one,
  // meets an indexed edge other than those starting at the ids in `skip`
  // (the edges it replaces); `meeting` collects them.
  template <std::size_t K>
  bool segment_meets(Vertex_id a, Vertex_id b, const Vertex_id (&skip)[K], std::vector<Vertex_id>* meeting) {
    hits.clear();
    edges.query(bgi::intersects(edge_box(a, b)), std::back_inserter(hits));
    bool met = false;
    const Point_2d p = at(a), q = at(b);
    for (const Indexed_edge& hit : hits) {
      const Vertex_id c = hit.second, d = next[c];
      if (std::find(std::begin(skip), std::end(skip), c) != std::end(skip)) continue;
      if (!polygon_edges_meet(p, q, at(c), at(d), c == b, d == a)) continue;
      met = true;
      if (!meeting) return true;
      meeting->push_back(c);
    }
    return met;
  }
  bool edge_meets(Vertex_id a, std::vector<Vertex_id>* meeting = nullptr) {
    const Vertex_id skip[] = {a};
    return segment_meets(a, next[a], skip, meeting);
  }

  bool alive(Vertex_id v) const { return next[v] != none; }
  bool inserted(Vertex_id v) const { return v >= h.input_vertex_count(); }

  // Re-indexes the guarded shadow of v after v's neighbours moved or
  // changed; a dropped vertex's shadow goes.
  void refresh_shadow(Vertex_id v) {
    if (!guarded[v]) return;
    shadows.remove(Indexed_edge{shadow_box[v], v});
    guarded[v] = alive(v);
    if (!guarded[v]) return;
    shadow_box[v] = edge_box(prev[v], next[v]);
    shadows.insert({shadow_box[v], v});
  }
  void refresh_shadows_around(Vertex_id v) {
    refresh_shadow(prev[v]), refresh_shadow(v), refresh_shadow(next[v]);
    touched.insert(touched.end(), {prev[v], v, next[v]});
  }

  // Guards the shadow of v if it is clear, unguards it if not.
  void guard_if_clear(Vertex_id v) {
    if (!inserted(v) || !alive(v)) return;
    const bool clear = size > 3 && !shadow_meets(v);
    if (clear == static_cast<bool>(guarded[v])) return;
    if (clear) {
      guarded[v] = 1;
      shadow_box[v] = edge_box(prev[v], next[v]);
      shadows.insert({shadow_box[v], v});
      unguarded.erase(std::find(unguarded.begin(), unguarded.end(), v));
    } else {
      shadows.remove(Indexed_edge{shadow_box[v], v});
      guarded[v] = 0;
      unguarded.push_back(v);
    }
  }
  // Where the level's fallback changed the ring, and for the shadows that
  // were not clear before: guarded exactly where clear.
  void guard_clear_shadows() {
    for (Vertex_id v : touched)
      if (!guarded[v] && inserted(v) && alive(v) &&
          std::find(unguarded.begin(), unguarded.end(), v) == unguarded.end())
        unguarded.push_back(v);
    for (Vertex_id v : touched)
      if (guarded[v]) guard_if_clear(v);
    touched.clear();
    guard_waiting();
  }
  void guard_waiting() {
    unguarded.erase(std::remove_if(unguarded.begin(), unguarded.end(), [&](Vertex_id v) { return !alive(v); }),
                    unguarded.end());
    const std::vector<Vertex_id> waiting = unguarded;
    for (Vertex_id v : waiting) guard_if_clear(v);
  }

  // Whether the shadow of x meets an edge other than the two it replaces.
  bool shadow_meets(Vertex_id x, std::vector<Vertex_id>* meeting = nullptr) {
    const Vertex_id replaced[] = {prev[x], x};
    return segment_meets(prev[x], next[x], replaced, meeting);
  }

  // Whether the segment a -> b, an edge of the ring or about to become one
  // in place of the edges around `replaced`, meets a guarded shadow other
  // than those of a, b and `replaced`, whose shadows change with it;
  // `meeting` collects their vertices.
  bool segment_meets_shadow(Vertex_id a, Vertex_id b, Vertex_id replaced, std::vector<Vertex_id>* meeting) {
    shadow_hits.clear();
    shadows.query(bgi::intersects(edge_box(a, b)), std::back_inserter(shadow_hits));
    bool met = false;
    for (const Indexed_edge& hit : shadow_hits) {
      const Vertex_id x = hit.second, c = prev[x], d = next[x];
      if (x == a || x == b || x == replaced) continue;
      if (!polygon_edges_meet(at(a), at(b), at(c), at(d), b == c, d == a)) continue;
      met = true;
      if (!meeting) return true;
      meeting->push_back(x);
    }
    return met;
  }
  bool edge_meets_shadow(Vertex_id a, std::vector<Vertex_id>* meeting) {
    return segment_meets_shadow(a, next[a], a, meeting);
  }

  // Moves vertex v, keeping the index of its two edges and of the shadows
  // it bounds up to date.
  void move(Vertex_id v, const Point_2d& p) {
    unindex_edge(prev[v]);
    unindex_edge(v);
    set(v, p);
    index_edge(prev[v]);
    index_edge(v);
    refresh_shadow(prev[v]), refresh_shadow(next[v]);
  }

  // ----- pull-backs --------------------------------------------------------------

  // The movers at the ends of mover edges that meet another edge, and at
  // the ends of the edges they meet, as indices into `movers`: the vertices
  // to pull back. `candidates` lists the movers whose edges are tested.
  std::vector<std::size_t> offenders(const std::vector<std::size_t>& candidates) {
    std::vector<std::size_t> out;
    const auto add = [&](Vertex_id v) {
      const std::size_t k = mover_of[v];
      if (k != npos && !marked[k]) marked[k] = 1, out.push_back(k);
    };
    // An edge and the edges it meets, a shadow's three vertices and the
    // edges it meets.
    const auto test_edge = [&](Vertex_id a) {
      meeting.clear();
      if (edge_meets(a, &meeting)) {
        add(a), add(next[a]);
        for (Vertex_id c : meeting) add(c), add(next[c]);
      }
      meeting.clear();
      if (edge_meets_shadow(a, &meeting)) {
        add(a), add(next[a]);
        for (Vertex_id x : meeting) add(prev[x]), add(x), add(next[x]);
      }
    };
    const auto test_shadow = [&](Vertex_id x) {
      meeting.clear();
      if (!guarded[x] || !shadow_meets(x, &meeting)) return;
      add(prev[x]), add(x), add(next[x]);
      for (Vertex_id c : meeting) add(c), add(next[c]);
    };
    for (std::size_t k : candidates) {
      const Vertex_id v = movers[k];
      test_edge(prev[v]), test_edge(v);
      test_shadow(prev[v]), test_shadow(v), test_shadow(next[v]);
    }
    for (std::size_t k : out) marked[k] = 0;
    return out;
  }

  void place_movers(const std::vector<std::size_t>& set, double f) {
    for (std::size_t k : set) {
      const Point_2d& a = fallback[k];
      const Point_2d& b = target[k];
      move(movers[k], f == 0 ? a : f == 1 ? b : between(a, b, f));
    }
  }

  // The movers are at their targets; the polygon with every mover at its
  // fallback is simple. Pulls the offending movers back, all by one factor
  // in [0, 1] found by bisection, so that the polygon is simple; a mover
  // joins them when it offends with them at their fallbacks. Returns the
  // indices of the movers pulled back.
  std::vector<std::size_t> pull_back(int steps = bisection_steps) {
    for (std::size_t k = 0; k < movers.size(); ++k) mover_of[movers[k]] = k;
    marked.assign(movers.size(), 0);
    std::vector<char> in_pulled(movers.size(), 0);
    std::vector<std::size_t> all(movers.size()), pulled;
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    // Only the edges at the movers just pulled changed: only they can meet
    // an edge they did not meet before.
    for (std::vector<std::size_t> found = offenders(all), added; !found.empty(); found = offenders(added)) {
      added.clear();
      for (std::size_t k : found)
        if (!in_pulled[k]) in_pulled[k] = 1, added.push_back(k);
      if (added.empty()) break;  // only where a fallback is not simple either
      pulled.insert(pulled.end(), added.begin(), added.end());
      place_movers(added, 0);
    }
    double simple = 0, broken = 1;
    for (int step = 0; step < steps && !pulled.empty(); ++step) {
      const double f = 0.5 * (simple + broken);
      place_movers(pulled, f);
      (offenders(pulled).empty() ? simple : broken) = f;
    }
    if (!pulled.empty()) place_movers(pulled, simple);
    for (Vertex_id v : movers) mover_of[v] = npos;
    return pulled;
  }

  // ----- the changes of a level ------------------------------------------------

  // Every change of a level starts from its fallback, where the polygon is
  // the one before the level: the base vertices where they were, each detail
  // vertex on the midpoint of its base edge (or on the deferred inserted
  // vertex it takes over). The level's inserted vertices are dropped there
  // if that keeps the polygon simple, or sliding a detail vertex beside them
  // along its base edge lets it, and deferred otherwise; the edges the
  // drops leave are then kept simple with the rest. Then the base vertices
  // move to their placed mean, the detail vertices following their base
  // edges' midpoints, and are pulled back as far as needed; then the detail
  // vertices move to their placed positions and are pulled back likewise.
  void repair_level(const Level_plan& plan, Repair_report& report) {
    std::vector<Point_2d> placed_bases(plan.bases.size()), placed_details(plan.details.size());
    for (std::size_t k = 0; k < plan.bases.size(); ++k) {
      placed_bases[k] = at(plan.bases[k]);
      set(plan.bases[k], before[k]);
    }
    for (std::size_t k = 0; k < plan.details.size(); ++k) placed_details[k] = at(plan.details[k][0]);
    const std::vector<char> taken_over = insert_details_at_fallback(plan, report);
    for (Vertex_id x : plan.drops) {
      if (drop(x)) continue;
      if (drop_after_sliding(x))
        ++report.details_slid;
      else
        deferred.push_back(x), ++report.drops_deferred;
    }
    retry_deferred();
    for (const auto& detail : plan.details) fresh[detail[0]] = 0;
    guard_clear_shadows();

    clear_movers();
    for (std::size_t k = 0; k < plan.bases.size(); ++k)
      if (placed_bases[k].x != before[k].x || placed_bases[k].y != before[k].y)
        add_mover(plan.bases[k], before[k], placed_bases[k]);
    const std::size_t base_movers = movers.size();
    for (std::size_t k = 0; k < plan.details.size(); ++k) {
      const auto& [u, w] = plan.detail_bases[k];
      if (!taken_over[k]) add_mover(plan.details[k][0], at(plan.details[k][0]), midpoint(placed_bases[u], placed_bases[w]));
    }
    for (std::size_t k = 0; k < movers.size(); ++k) move(movers[k], target[k]);
    for (std::size_t k : pull_back()) (k < base_movers ? report.base_vertices_pulled : report.detail_vertices_pulled)++;

    clear_movers();
    for (std::size_t k = 0; k < plan.details.size(); ++k) add_mover(plan.details[k][0], at(plan.details[k][0]), placed_details[k]);
    for (std::size_t k = 0; k < movers.size(); ++k) move(movers[k], target[k]);
    report.detail_vertices_pulled += pull_back().size();
    guard_waiting();
  }

  static Point_2d midpoint(const Point_2d& a, const Point_2d& b) { return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}; }
  // The point a fraction f of the way from a to b.
  static Point_2d between(const Point_2d& a, const Point_2d& b, double f) {
    return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
  }

  void clear_movers() { movers.clear(), fallback.clear(), target.clear(); }
  // A vertex already dropped at this level just takes its target.
  void add_mover(Vertex_id v, const Point_2d& from, const Point_2d& to) {
    if (next[v] == none) return set(v, to);
    movers.push_back(v), fallback.push_back(from), target.push_back(to);
  }

  // Puts each detail vertex in between its base vertices, at its fallback.
  // Returns which ones took a deferred inserted vertex's place.
  std::vector<char> insert_details_at_fallback(const Level_plan& plan, Repair_report& report) {
    std::vector<char> taken_over(plan.details.size(), 0);
    for (std::size_t k = 0; k < plan.details.size(); ++k) {
      const auto& [v, u, w] = plan.details[k];
      while (next[u] != w && drop_deferred(next[u])) {
      }
      if (next[u] == w) {
        unindex_edge(u);
        link(u, v), link(v, w);
        set(v, midpoint(at(u), at(w)));
        fresh[v] = 1, fresh_base[v] = {at(u), at(w)};
      } else {
        const Vertex_id x = next[u];
        unindex_edge(u), unindex_edge(x);
        link(u, v), link(v, next[x]);
        next[x] = prev[x] = none;
        refresh_shadow(x);
        deferred.erase(std::find(deferred.begin(), deferred.end(), x));
        set(v, at(x));
        taken_over[k] = 1;
        ++report.deferred_drops_taken_over;
      }
      index_edge(u), index_edge(v);
      ++size;
      refresh_shadows_around(v);
    }
    return taken_over;
  }

  // Drops the inserted vertex x if the polygon stays simple without it and
  // the edge it leaves crosses no guarded shadow.
  bool drop(Vertex_id x) {
    if (size <= 3 || shadow_meets(x) || segment_meets_shadow(prev[x], next[x], x, nullptr)) return false;
    unlink(x);
    return true;
  }

  void unlink(Vertex_id x) {
    const Vertex_id a = prev[x], b = next[x];
    unindex_edge(a), unindex_edge(x);
    link(a, b);
    next[x] = prev[x] = none;
    refresh_shadow(x);
    index_edge(a);
    --size;
    refresh_shadow(a), refresh_shadow(b);
    touched.insert(touched.end(), {a, b});
  }

  // A drop blocked at the fallback can often go when a detail vertex just
  // put next to x slides along its base edge: toward x, the pocket between
  // x's edges and its shortcut shrinks toward the one before the level;
  // elsewhere on the edge, the shortcut may pass what blocked it.
  bool drop_after_sliding(Vertex_id x) {
    for (const bool after : {true, false}) {
      const Vertex_id n = after ? next[x] : prev[x];
      if (!fresh[n]) continue;
      const Point_2d home = at(n), toward = fresh_base[n][after ? 0 : 1];
      const auto slide_frees_x = [&](const Point_2d& p) {
        move(n, p);
        return !offends(n, x) && drop(x);
      };
      for (int k = 1; k <= slide_steps; ++k)
        if (slide_frees_x(between(toward, home, std::ldexp(1.0, -k)))) return true;
      for (int k = 1; k < slide_grid; ++k)
        if (slide_frees_x(between(fresh_base[n][0], fresh_base[n][1], static_cast<double>(k) / slide_grid)))
          return true;
      move(n, home);
    }
    return false;
  }

  // Whether the edges at v, but the one to `dropping` (which its drop
  // removes), meet another edge or a guarded shadow, or the guarded shadows
  // of v's neighbours but `dropping` meet an edge.
  bool offends(Vertex_id v, Vertex_id dropping) {
    for (Vertex_id a : {prev[v], v}) {
      if (a == dropping || next[a] == dropping) continue;
      if (edge_meets(a) || edge_meets_shadow(a, nullptr)) return true;
    }
    for (Vertex_id s : {prev[v], next[v]})
      if (s != dropping && guarded[s] && shadow_meets(s)) return true;
    return false;
  }

  bool drop_deferred(Vertex_id x) {
    if (!drop(x)) return false;
    deferred.erase(std::find(deferred.begin(), deferred.end(), x));
    return true;
  }

  // Until no more go: a drop can free the next one.
  void retry_deferred() {
    for (std::size_t count = deferred.size() + 1; deferred.size() < count;) {
      count = deferred.size();
      deferred.erase(std::remove_if(deferred.begin(), deferred.end(), [&](Vertex_id x) { return drop(x); }),
                     deferred.end());
    }
  }

  // ----- the last resort ---------------------------------------------------------

  // Drops the deferred vertices all the same; returns the vertices of the
  // edges their drops left that meet another edge, and of those edges.
  std::vector<Vertex_id> force_deferred_drops() {
    std::vector<Vertex_id> shortcut_starts, out;
    for (Vertex_id x : deferred) shortcut_starts.push_back(prev[x]), unlink(x);
    deferred.clear();
    for (Vertex_id a : shortcut_starts) {
      meeting.clear();
      if (!alive(a) || !edge_meets(a, &meeting)) continue;
      out.push_back(a), out.push_back(next[a]);
      for (Vertex_id c : meeting) out.push_back(c), out.push_back(next[c]);
    }
    return out;
  }

  // When the polygon is not simple (the forced drops broke it, or a
  // pull-back whose fallback was not simple either), a part of it around the
  // edges that meet is pulled toward the same vertices of the heaviest shape,
  // fitted to them by the least-squares similarity: the vertices within
  // `reach` steps along the ring of those edges, the reach doubling until
  // the polygon with that part at the fitted shape is simple. With the
  // whole polygon it is: the construction made every level polygon of every
  // shape simple. Then the part moves from the fitted shape toward its
  // blended place as far as the polygon stays simple. The engine's indexes
  // are not updated: the return to the unrepaired polygon rebuilds them.
  // Returns whether the polygon is simple (exact sweep).
  bool pull_toward_heaviest_shape(const std::vector<Vertex_id>& crossing, Repair_report& report) {
    const std::vector<Vertex_id> ring = alive_ring();
    const std::size_t n = ring.size();
    std::vector<Point_2d> current(n), shape(n);
    for (std::size_t k = 0; k < n; ++k) current[k] = at(ring[k]), shape[k] = h.points(heaviest)[ring[k]];
    if (!std::all_of(current.begin(), current.end(), [](const Point_2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }))
      return false;
    Simplicity_sweep sweep;
    const auto [i, j] = sweep.smallest_meeting_pair(current.data(), n);
    if (i == Simplicity_sweep::npos) return true;
    std::vector<char> crosses(next.size(), 0);
    for (Vertex_id v : crossing) crosses[v] = 1;
    std::vector<std::size_t> seeds;
    for (std::size_t k = 0; k < n; ++k)
      if (crosses[ring[k]]) seeds.push_back(k);
    if (seeds.empty()) seeds = {i, (i + 1) % n, j, (j + 1) % n};  // broken otherwise than by a forced drop
    for (std::size_t reach = 1;; reach *= 2) {
      const bool whole = 2 * reach + 1 >= n;
      const std::vector<std::size_t> part = whole ? all_indices(n) : ring_neighbourhood(seeds, reach, n);
      std::vector<Point_2d> start = current;
      fit_part(shape, part, start);
      if (whole && !sweep.is_simple(start.data(), n))
        for (std::size_t k : part) start[k] = shape[k];  // rounding broke the fitted copy
      if (!sweep.is_simple(start.data(), n)) {
        if (whole) return false;
        continue;
      }
      const double f = largest_simple_factor(start, current, part, sweep);
      for (std::size_t k : part) set(ring[k], between(start[k], current[k], f));
      report.pull_toward_heaviest_shape = 1 - f;
      report.vertices_pulled_toward_heaviest_shape = part.size();
      return true;  // the factor's polygon was swept simple
    }
  }

  static std::vector<std::size_t> all_indices(std::size_t n) {
    std::vector<std::size_t> out(n);
    for (std::size_t k = 0; k < n; ++k) out[k] = k;
    return out;
  }

  // The indices within `reach` < n / 2 steps of a seed on a ring of n, in order.
  static std::vector<std::size_t> ring_neighbourhood(const std::vector<std::size_t>& seeds, std::size_t reach,
                                                     std::size_t n) {
    std::vector<char> in(n, 0);
    for (std::size_t seed : seeds)
      for (std::size_t d = 0; d <= reach; ++d) in[(seed + d) % n] = in[(seed + n - d) % n] = 1;
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < n; ++k)
      if (in[k]) out.push_back(k);
    return out;
  }

  // Puts the points of `part` in `points` at the shape's, fitted to them.
  static void fit_part(const std::vector<Point_2d>& shape, const std::vector<std::size_t>& part,
                       std::vector<Point_2d>& points) {
    std::vector<Point_2d> from, to;
    for (std::size_t k : part) from.push_back(shape[k]), to.push_back(points[k]);
    const std::vector<Point_2d> fitted = fit_similarity(from, to);
    for (std::size_t i = 0; i < part.size(); ++i) points[part[i]] = fitted[i];
  }

  // The largest f in [0, 1] found at which the polygon with `part` at
  // (1 - f) start + f target is simple; it is at f = 0. Simplicity need not
  // hold on all of [0, f] when it holds at f: the largest simple f on a grid
  // from 1 down, then bisection above it.
  static double largest_simple_factor(const std::vector<Point_2d>& start, const std::vector<Point_2d>& target,
                                      const std::vector<std::size_t>& part, Simplicity_sweep& sweep) {
    std::vector<Point_2d> mix = start;
    const auto simple_at = [&](double f) {
      for (std::size_t k : part) mix[k] = between(start[k], target[k], f);
      return sweep.is_simple(mix.data(), mix.size());
    };
    double simple = 0, broken = 1;
    for (int k = 1; k < pull_grid; ++k) {
      const double f = 1 - static_cast<double>(k) / pull_grid;
      if (simple_at(f)) {
        simple = f;
        break;
      }
      broken = f;
    }
    for (int step = 0; step < pull_bisection_steps; ++step) {
      const double f = 0.5 * (simple + broken);
      (simple_at(f) ? simple : broken) = f;
    }
    return simple;
  }

  // The ring has at least three vertices.
  Vertex_id first_alive() const {
    Vertex_id v = 0;
    while (!alive(v)) ++v;
    return v;
  }

  // The points `from` moved by the similarity (rotation, uniform scale,
  // translation, and a reflection if that fits better) that takes them
  // closest to `to` in the least-squares sense.
  static std::vector<Point_2d> fit_similarity(const std::vector<Point_2d>& from, const std::vector<Point_2d>& to) {
    const Point_2d cf = centroid(from), ct = centroid(to);
    double dot = 0, cross = 0, dot_mirrored = 0, cross_mirrored = 0, norm = 0;
    for (std::size_t k = 0; k < from.size(); ++k) {
      const double fx = from[k].x - cf.x, fy = from[k].y - cf.y, tx = to[k].x - ct.x, ty = to[k].y - ct.y;
      dot += fx * tx + fy * ty, cross += fx * ty - fy * tx, norm += fx * fx + fy * fy;
      dot_mirrored += fx * tx - fy * ty, cross_mirrored += fx * ty + fy * tx;
    }
    if (!(norm > 0)) return to;  // the shape's points coincide: nothing to fit
    const bool mirror = dot_mirrored * dot_mirrored + cross_mirrored * cross_mirrored > dot * dot + cross * cross;
    const double a = (mirror ? dot_mirrored : dot) / norm, b = (mirror ? cross_mirrored : cross) / norm;
    std::vector<Point_2d> out(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) {
      const double fx = from[k].x - cf.x, fy = (from[k].y - cf.y) * (mirror ? -1 : 1);
      out[k] = {ct.x + a * fx - b * fy, ct.y + b * fx + a * fy};
    }
    return out;
  }

  static Point_2d centroid(const std::vector<Point_2d>& points) {
    Point_2d sum{0, 0};
    for (const Point_2d& p : points) sum.x += p.x, sum.y += p.y;
    const double n = static_cast<double>(points.size());
    return {sum.x / n, sum.y / n};
  }

  // ----- the return to the unrepaired polygon -------------------------------------

  std::vector<Vertex_id> alive_ring() const {
    std::vector<Vertex_id> ring;
    for (Vertex_id v = first_alive(), w = v; ring.empty() || w != v; w = next[w]) ring.push_back(w);
    return ring;
  }

  // From the repaired ring, and from the linear blend rigidly fitted to the
  // unrepaired polygon if that is simple: the start whose return ends
  // closer to the unrepaired polygon (sum of squared distances) wins. The
  // fitted linear blend is the better start where the pull-backs bent whole
  // strokes; the repaired ring where the linear blend is far from the
  // hierarchical one. An unrepaired polygon that left the doubles' range
  // keeps the repaired one. Returns the vertices left short of the
  // unrepaired polygon.
  std::size_t return_to_unrepaired(const double* unrepaired, const Point_2d* linear) {
    const std::vector<Vertex_id> ring = alive_ring();
    const auto plain = [&](std::size_t i) { return Point_2d{unrepaired[2 * ring[i]], unrepaired[2 * ring[i] + 1]}; };
    for (std::size_t i = 0; i < ring.size(); ++i)
      if (!std::isfinite(plain(i).x) || !std::isfinite(plain(i).y)) return ring.size();
    std::vector<Point_2d> start(ring.size());
    for (std::size_t i = 0; i < ring.size(); ++i) start[i] = at(ring[i]);
    const auto [from_repaired, left_repaired] = return_from(ring, start, plain);
    const Rigid_motion m = rigid_fit(ring.size(), [&](std::size_t i) { return linear[ring[i]]; }, plain);
    for (std::size_t i = 0; i < ring.size(); ++i) start[i] = m(linear[ring[i]]);
    Simplicity_sweep sweep;
    if (sweep.is_simple(start.data(), start.size())) {
      const auto [from_linear, left_linear] = return_from(ring, start, plain);
      if (squared_distance_sum(from_linear, plain) < squared_distance_sum(from_repaired, plain)) return left_linear;
    }
    for (std::size_t i = 0; i < ring.size(); ++i) set(ring[i], from_repaired[i]);
    return left_repaired;
  }

  // Every vertex of the ring moves from the simple polygon `start` to its
  // unrepaired position `plain(i)`, and the ones around the edges that meet
  // are pulled back toward `start`. The edge index is bulk-loaded with the
  // ring at the unrepaired positions, without shadows: no inserted vertex is
  // left to guard. Returns the ring's positions and how many vertices were
  // pulled back.
  template <class Plain>
  std::pair<std::vector<Point_2d>, std::size_t> return_from(const std::vector<Vertex_id>& ring,
                                                            const std::vector<Point_2d>& start, const Plain& plain) {
    shadows.clear();
    std::fill(guarded.begin(), guarded.end(), 0);
    clear_movers();
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point_2d p = plain(i);
      if (p.x != start[i].x || p.y != start[i].y) add_mover(ring[i], start[i], p);
      set(ring[i], p);
    }
    std::vector<Indexed_edge> ring_edges;
    ring_edges.reserve(ring.size());
    for (Vertex_id v : ring) box[v] = edge_box(v, next[v]), ring_edges.push_back({box[v], v});
    edges = decltype(edges)(ring_edges.begin(), ring_edges.end());
    const std::size_t pulled = pull_back(return_bisection_steps).size();
    std::vector<Point_2d> out(ring.size());
    for (std::size_t i = 0; i < ring.size(); ++i) out[i] = at(ring[i]);
    return {out, pulled};
  }

  template <class Plain>
  static double squared_distance_sum(const std::vector<Point_2d>& points, const Plain& plain) {
    double sum = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point_2d p = plain(i);
      sum += (points[i].x - p.x) * (points[i].x - p.x) + (points[i].y - p.y) * (points[i].y - p.y);
    }
    return sum;
  }

  // ----- the root ----------------------------------------------------------------

  // The root triangle of shape s in the frame of the placed base u -> w.
  Point_2d root_apex_of_shape(std::size_t s, const Point_2d& u, const Point_2d& w) const {
    const std::size_t t = h.topology().root();
    const double b = h.base_length(t, s), p = h.leg_p(t, s), q = h.leg_q(t, s);
    const double along = (p * p - q * q + b * b) / (2 * b);
    const double height = std::sqrt(std::max(0.0, p * p - along * along)) * (h.apex_left(t, s) ? 1 : -1);
    const double dx = w.x - u.x, dy = w.y - u.y, scale = std::hypot(dx, dy) / b;
    const double ux = dx / std::hypot(dx, dy), uy = dy / std::hypot(dx, dy);
    return {u.x + scale * (along * ux - height * uy), u.y + scale * (along * uy + height * ux)};
  }
};

Level_repair::Level_repair(const Numeric_hierarchy& hierarchy) : engine_(std::make_unique<Engine>(hierarchy)) {}

Level_repair::~Level_repair() = default;

void Level_repair::start(double* state, std::size_t heaviest, Repair_report& report) {
  Engine& e = *engine_;
  e.state = state;
  e.heaviest = heaviest;
  std::fill(e.fresh.begin(), e.fresh.end(), 0);
  e.edges.clear();
  e.shadows.clear();
  std::fill(e.guarded.begin(), e.guarded.end(), 0);
  e.unguarded.clear();
  e.touched.clear();
  std::fill(e.next.begin(), e.next.end(), none);
  std::fill(e.prev.begin(), e.prev.end(), none);
  e.deferred.clear();
  const Hierarchy_triangle& root = e.h.topology().triangles()[e.h.topology().root()];
  const Vertex_id u = root.base[0], v = root.detail, w = root.base[1];
  if (orientation(e.at(u), e.at(v), e.at(w)) == 0) {
    report.root_degenerate = true;
    e.set(v, e.root_apex_of_shape(heaviest, e.at(u), e.at(w)));
  }
  e.link(u, v), e.link(v, w), e.link(w, u);
  for (Vertex_id a : {u, v, w}) e.index_edge(a);
  e.size = 3;
  for (Vertex_id a : {u, v, w})
    if (e.inserted(a)) e.unguarded.push_back(a);
}

void Level_repair::begin_level(int level, const double* state) {
  Engine& e = *engine_;
  e.before.clear();
  for (Vertex_id v : e.plans[level].bases) e.before.push_back({state[2 * v], state[2 * v + 1]});
}

void Level_repair::end_level(int level, double* state, Repair_report& report) {
  Engine& e = *engine_;
  e.state = state;
  e.repair_level(e.plans[level], report);
}

void Level_repair::finish(double* state, Repair_report& report) {
  Engine& e = *engine_;
  e.state = state;
  e.retry_deferred();
  report.drops_forced = e.deferred.size();
  report.simple = e.pull_toward_heaviest_shape(e.force_deferred_drops(), report);
}

void Level_repair::return_to_unrepaired(double* state, const double* unrepaired, const Point_2d* linear,
                                       Repair_report& report) {
  Engine& e = *engine_;
  e.state = state;
  report.vertices_left_repaired = e.return_to_unrepaired(unrepaired, linear);
}

}  // namespace internal
}  // namespace polyblend
