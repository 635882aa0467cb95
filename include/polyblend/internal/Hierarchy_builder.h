// polyblend internal: the construction of compatible hierarchies.
//
// One alive ring shared by all shapes; a heap of candidates ordered by angle
// vector with lazy deletion (an entry is current while its version is); a
// vertex found blocked is parked under its blocker and comes back when the
// blocker goes or its own neighbours change, since until then the same
// blocker still lies in the same triangle.
#ifndef POLYBLEND_INTERNAL_HIERARCHY_BUILDER_H
#define POLYBLEND_INTERNAL_HIERARCHY_BUILDER_H

#include <polyblend/base/numbers.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/internal/Exact_state.h>

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <vector>

namespace polyblend {
namespace internal {

template <class Traits>
class Hierarchy_builder {
 public:
  using Point_2 = typename Traits::Point_2;

  /// `shapes[s]` holds shape s's rings' points, ring after ring, as `rings` says.
  Hierarchy_builder(std::vector<std::vector<Point_2>> shapes, const Hierarchy_rings& rings,
                    const Compatible_hierarchy_options& options, const Traits& traits)
      : n_(shapes.size()),
        input_count_(shapes.front().size()),
        state_(std::move(shapes), rings.sizes, traits),
        options_(options),
        rings_(rings),
        hole_cuts_(rings.count(), 0),
        area_(n_, 0.0),
        folded_angle_sum_(n_, 0.0),
        threshold_(n_, 0.0) {
    for (std::size_t j = 0; j < rings.count(); ++j) {
      const std::size_t first = rings.first_vertex(j);
      for (std::size_t s = 0; s < n_; ++s) {
        const auto begin = state_.points(s).begin() + first, end = begin + rings.sizes[j];
        const CGAL::Orientation o = CGAL::orientation_2(begin, end, state_.traits().kernel());
        // The shape's interior lies inside an outer ring and outside a hole.
        interior_orientation_.push_back(rings.is_hole(j) ? CGAL::opposite(o) : o);
        Polygon_2d rounded;
        for (auto p = begin; p != end; ++p) rounded.push_back({CGAL::to_double(p->x()), CGAL::to_double(p->y())});
        area_[s] += orientation_sign(j, s) * polyblend::signed_area(rounded);  // the selection's scale: doubles do
      }
    }
    d_max_ = std::max(0.0, options_.d_max.value_or(0.0));
    statistics_.d_max = options_.size_restriction ? d_max_ : 0.0;
    const double size_budget = options_.size_restriction ? std::round(input_count_ * d_max_) : 0.0;
    size_budget_ = static_cast<std::size_t>(std::min(size_budget, 1e12));
    cap_ = options_.max_created_vertices ? options_.max_created_vertices : 4 * input_count_ + 1024 + size_budget_;
  }

  void run() {
    grow_to(state_.ring().capacity());
    for (Vertex_id v = 0; v < input_count_; ++v) refresh(v);
    std::size_t steps = 0;
    // Every ring keeps at least 3 vertices, so this waits for all to reach their roots.
    while (state_.ring().size() > 3 * state_.ring().ring_count()) {
      step();
      if ((++steps & 1023) == 0) report(options_.progress, state_.ring().size(), input_count_);
    }
    report(options_.progress, state_.ring().size(), input_count_);
  }

  std::vector<Hierarchy_event> take_events() { return std::move(events_); }
  std::vector<std::vector<Point_2>> take_points() { return state_.take_points(); }
  const Construction_statistics& statistics() const { return statistics_; }

 private:
  struct Entry {
    Vertex_id v;
    std::uint32_t version;
    std::vector<double> key;
  };
  // The heap's top is the smallest key; ties go to the smallest id.
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      // One pass over the keys, which have one length (removal_key).
      for (std::size_t i = 0; i < a.key.size(); ++i)
        if (a.key[i] != b.key[i]) return b.key[i] < a.key[i];
      return b.v < a.v;
    }
  };

  static double cross(const Point_2& p, const Point_2& q) {
    return CGAL::to_double(p.x()) * CGAL::to_double(q.y()) - CGAL::to_double(p.y()) * CGAL::to_double(q.x());
  }
  static double triangle_area(const Point_2& a, const Point_2& b, const Point_2& c) {
    return (cross(a, b) + cross(b, c) + cross(c, a)) / 2;
  }
  // The orientation that has the shape's interior on its left, +1 for
  // counterclockwise, of ring j in shape s, or of v's ring.
  CGAL::Orientation interior_orientation(std::size_t j, std::size_t s) const {
    return interior_orientation_[j * n_ + s];
  }
  double orientation_sign(std::size_t j, std::size_t s) const {
    return interior_orientation(j, s) == CGAL::COUNTERCLOCKWISE ? 1.0 : -1.0;
  }
  double orientation_sign_of(Vertex_id v, std::size_t s) const { return orientation_sign(state_.ring().ring_of(v), s); }
  // Whether v's ring is down to its root triangle: then v is never removed.
  bool ring_done(Vertex_id v) const { return state_.ring().ring_size_of(v) <= 3; }

  // ----- angle vectors -------------------------------------------------

  // The interior angle of v in shape s, on the side of the shape's interior.
  // The exact orientation decides convex, reflex or exactly pi; the double
  // value only orders vertices within those classes.
  double interior_angle(std::size_t s, Vertex_id v) const {
    const Alive_ring& ring = state_.ring();
    const Point_2 &pu = state_.point(s, ring.prev(v)), &pv = state_.point(s, v), &pw = state_.point(s, ring.next(v));
    const CGAL::Orientation o = state_.orientation(pu, pv, pw);
    if (o == CGAL::COLLINEAR) return pi;
    const double vx = CGAL::to_double(pv.x()), vy = CGAL::to_double(pv.y());
    const double ax = CGAL::to_double(pw.x()) - vx, ay = CGAL::to_double(pw.y()) - vy;
    const double bx = CGAL::to_double(pu.x()) - vx, by = CGAL::to_double(pu.y()) - vy;
    const std::size_t j = ring.ring_of(v);
    double theta = std::atan2(orientation_sign(j, s) * (ax * by - ay * bx), ax * bx + ay * by);
    if (theta < 0) theta += 2 * pi;
    const bool convex = (o == interior_orientation(j, s));
    return convex ? std::min(theta, std::nextafter(pi, 0.0)) : std::max(theta, std::nextafter(pi, 4.0));
  }
  static double folded(double theta) { return std::min(theta, 2 * pi - theta); }

  void grow_to(std::size_t capacity) {
    angles_.resize(capacity * n_, 0.0);
    version_.resize(capacity, 0);
    blocked_by_.resize(capacity);
    touched_at_.resize(capacity, 0);
  }

  // Recomputes v's angles (after its neighbours changed) and queues it.
  void refresh(Vertex_id v) {
    for (std::size_t s = 0; s < n_; ++s) {
      double& theta = angles_[v * n_ + s];
      const double updated = interior_angle(s, v);
      folded_angle_sum_[s] += folded(updated) - folded(theta);
      theta = updated;
    }
    queue(v);
  }

  void forget_angles(Vertex_id v) {
    for (std::size_t s = 0; s < n_; ++s) {
      folded_angle_sum_[s] -= folded(angles_[v * n_ + s]);
      angles_[v * n_ + s] = 0.0;
    }
    ++version_[v];
  }

  // The key of Removal_order::flat_first: the worst over the shapes of the
  // triangle's area over its base squared (how far from flat) plus its area
  // over the shape's (how much of the shape it holds), from the stored points
  // in doubles: the key orders removals, it decides nothing.
  double flatness(Vertex_id v) const {
    const Alive_ring& ring = state_.ring();
    double worst = 0;
    for (std::size_t s = 0; s < n_; ++s) {
      const Point_2 &pu = state_.point(s, ring.prev(v)), &pv = state_.point(s, v), &pw = state_.point(s, ring.next(v));
      const double area = std::abs(triangle_area(pu, pv, pw));
      const double bx = CGAL::to_double(pw.x()) - CGAL::to_double(pu.x());
      const double by = CGAL::to_double(pw.y()) - CGAL::to_double(pu.y());
      const double key = area / (bx * bx + by * by) + area / std::abs(area_[s]);
      // Doubles that underflow give 0 / 0: such a vertex goes last, and the
      // heap's order stays strict.
      worst = std::max(worst, std::isnan(key) ? std::numeric_limits<double>::infinity() : key);
    }
    return worst;
  }

  // The removal order's key of v; for Removal_order::angle_vector, the angles
  // below pi ascending, then those at or above pi descending (paper Eq. 1).
  std::vector<double> removal_key(Vertex_id v) const {
    if (options_.removal_order == Removal_order::flat_first) return {flatness(v)};
    std::vector<double> key(angles_.begin() + v * n_, angles_.begin() + (v + 1) * n_);
    const auto mid = std::partition(key.begin(), key.end(), [](double a) { return a < pi; });
    std::sort(key.begin(), mid);
    std::sort(mid, key.end(), [](double a, double b) { return a > b; });
    return key;
  }

  void queue(Vertex_id v) { heap_.push(Entry{v, ++version_[v], removal_key(v)}); }

  bool top_is_current() {
    while (!heap_.empty()) {
      const Entry& e = heap_.top();
      if (state_.ring().contains(e.v) && e.version == version_[e.v]) return true;
      heap_.pop();
    }
    return false;
  }

  // ----- events ----------------------------------------------------------

  void remove(Vertex_id v) {
    const Alive_ring& ring = state_.ring();
    const Vertex_id u = ring.prev(v), w = ring.next(v);
    for (std::size_t s = 0; s < n_; ++s)
      area_[s] -= orientation_sign_of(v, s) * triangle_area(state_.point(s, u), state_.point(s, v), state_.point(s, w));
    forget_angles(v);
    events_.push_back(Hierarchy_event::removal(v, level_));
    state_.erase(v);
    ++statistics_.removals;
    touched_at_[u] = touched_at_[w] = level_;
    refresh(u);
    refresh(w);
    std::vector<Vertex_id> released;
    released.swap(blocked_by_[v]);
    for (Vertex_id x : released)
      if (state_.ring().contains(x)) queue(x);
  }

  // With several rings, which have not reached their root triangles: a ring
  // whose corners all enclose another ring's vertices cannot shrink by
  // removals and corner cuts alone (doc/hierarchy.md, Rings).
  std::string rings_left() const {
    const Alive_ring& ring = state_.ring();
    if (ring.ring_count() == 1) return "";
    std::string out;
    for (std::size_t j = 0; j < ring.ring_count(); ++j)
      if (ring.ring_size(j) > 3)
        out += (out.empty() ? "" : ", ") + std::string("ring ") + std::to_string(j) + " (" +
               std::to_string(ring.ring_size(j)) + " vertices)";
    return "; rings above their root triangle: " + out;
  }

  std::size_t created() const { return state_.ring().capacity() - input_count_; }

  Vertex_id insert(Vertex_id a, const std::vector<Point_2>& points) {
    if (created() >= cap_)
      throw Construction_error("the construction needs more than its cap of " + std::to_string(cap_) +
                               " created vertices (max_created_vertices)" + rings_left());
    const Vertex_id b = state_.ring().next(a);
    const Vertex_id m = state_.insert(a, points);
    grow_to(state_.ring().capacity());
    for (std::size_t s = 0; s < n_; ++s)
      area_[s] += orientation_sign_of(a, s) * triangle_area(state_.point(s, a), points[s], state_.point(s, b));
    events_.push_back(Hierarchy_event::insertion(m, a, b, level_));
    refresh(m);
    refresh(a);
    refresh(b);
    return m;
  }

  // The points at parameter t from `from` towards `to` in every shape.
  std::vector<Point_2> points_towards(Vertex_id from, Vertex_id to, double t) const {
    std::vector<Point_2> out;
    for (std::size_t s = 0; s < n_; ++s)
      out.push_back(state_.traits().construct_barycenter_2_object()(state_.point(s, to), t, state_.point(s, from)));
    return out;
  }

  bool insertion_valid_everywhere(Vertex_id a, const std::vector<Point_2>& points) {
    for (std::size_t s = 0; s < n_; ++s)
      if (!state_.insertion_valid(s, a, points[s])) return false;
    return true;
  }

  // ----- one step ----------------------------------------------------------

  void step() {
    if (options_.size_restriction) update_thresholds();
    std::optional<Entry> chosen = pop_removable();
    if (chosen)
      remove(chosen->v);
    else
      cut_corner();
    if (chosen) remove_more_at_level(chosen->key);
    ++level_;
    carry_trailing_insertions();
  }

  // An insertion belongs to the level of the removal that follows it: splits
  // made for a vertex that then proved blocked, after the level's last
  // removal, belong to the next level.
  void carry_trailing_insertions() {
    for (auto e = events_.rbegin(); e != events_.rend() && e->kind == Hierarchy_event::Kind::insert; ++e)
      e->level = level_;
  }

  // Pops candidates until one can be removed (after refining its edges for
  // size when asked); blocked ones are parked under their blocker.
  std::optional<Entry> pop_removable() {
    while (top_is_current()) {
      Entry e = heap_.top();
      heap_.pop();
      if (ring_done(e.v)) continue;
      if (options_.size_restriction) refine_for_size(e.v);
      const auto blocker = state_.removal_blocker(e.v).second;
      if (blocker == no_vertex) return e;
      blocked_by_[blocker].push_back(e.v);
    }
    return std::nullopt;
  }

  // More removals at this level, in key order, each of a removable vertex
  // not adjacent to one removed at this level. Under Removal_schedule::greedy
  // only vertices with the first removal's key that need no split (in
  // practice refinement vertices at pi, paper Fig. 4b); under
  // Removal_schedule::rounds every such vertex, after its split for size.
  void remove_more_at_level(const std::vector<double>& key) {
    const bool rounds = options_.schedule == Removal_schedule::rounds;
    std::vector<Entry> deferred;
    while (top_is_current() && (rounds || heap_.top().key == key)) {
      Entry e = heap_.top();
      heap_.pop();
      const Vertex_id v = e.v;
      if (ring_done(v)) continue;
      const bool adjacent = touched_at_[v] == level_;
      if (adjacent || (!rounds && options_.size_restriction && needs_split(v))) {
        deferred.push_back(std::move(e));
        continue;
      }
      if (rounds && options_.size_restriction) refine_for_size(v);
      const auto blocker = state_.removal_blocker(v).second;
      if (blocker != no_vertex) {
        blocked_by_[blocker].push_back(v);
        continue;
      }
      remove(v);
    }
    for (Entry& e : deferred) heap_.push(std::move(e));
  }

  // ----- size restriction (paper 5.2) -------------------------------------

  void update_thresholds() {
    const double alive = static_cast<double>(state_.ring().size());
    for (std::size_t s = 0; s < n_; ++s) {
      const double triangle_area_target = area_[s] / (alive * (1.0 + d_max_));
      const double mean_angle = folded_angle_sum_[s] / alive;
      const double sine = std::sin(mean_angle);
      if (!(sine > 0) || !(triangle_area_target > 0)) continue;
      threshold_[s] = std::max(threshold_[s], std::sqrt(2 * triangle_area_target / sine));
    }
    if (options_.size_thresholds_observer) options_.size_thresholds_observer(threshold_);
  }

  bool too_long(Vertex_id a) const {
    const Vertex_id b = state_.ring().next(a);
    for (std::size_t s = 0; s < n_; ++s) {
      const Point_2 &p = state_.point(s, a), &q = state_.point(s, b);
      const double dx = CGAL::to_double(q.x()) - CGAL::to_double(p.x());
      const double dy = CGAL::to_double(q.y()) - CGAL::to_double(p.y());
      if (threshold_[s] > 0 && dx * dx + dy * dy > threshold_[s] * threshold_[s]) return true;
    }
    return false;
  }
  bool needs_split(Vertex_id v) const { return too_long(state_.ring().prev(v)) || too_long(v); }

  bool size_budget_left() {
    if (statistics_.size_refinement_vertices < size_budget_ && created() < cap_) return true;
    statistics_.size_budget_exhausted = true;
    return false;
  }

  // Splits v's incident edges at their midpoints until neither is longer than
  // its threshold in any shape; a midpoint that fails the exact insertion
  // test is not used, and that edge is left as it is.
  void refine_for_size(Vertex_id v) {
    bool split_before = true, split_after = true;
    while ((split_before || split_after) && size_budget_left()) {
      const Vertex_id before = state_.ring().prev(v);
      if (split_before && too_long(before))
        split_before = split_midpoint(before);
      else if (split_after && too_long(v))
        split_after = split_midpoint(v);
      else
        break;
    }
  }

  bool split_midpoint(Vertex_id a) {
    const std::vector<Point_2> mid = points_towards(a, state_.ring().next(a), 0.5);
    if (!insertion_valid_everywhere(a, mid)) {
      ++statistics_.rejected_insertions;
      return false;
    }
    insert(a, mid);
    ++statistics_.size_refinement_vertices;
    return true;
  }

  // ----- forced refinement (paper Fig. 7) -------------------------------------

  static constexpr int max_halvings = 60;

  // Whether v's corner can be cut at t = 2^-k: the points a on (u, v) and b
  // on (v, w) pass the insertion tests and v is then removable, in every shape.
  bool corner_can_be_cut(Vertex_id v, int k) {
    const double t = std::ldexp(1.0, -k);
    const Vertex_id u = state_.ring().prev(v), w = state_.ring().next(v);
    const std::vector<Point_2> a = points_towards(v, u, t), b = points_towards(v, w, t);
    if (!insertion_valid_everywhere(u, a)) return false;
    state_.insert(u, a);
    bool ok = insertion_valid_everywhere(v, b);
    if (ok) {
      state_.insert(v, b);
      ok = state_.removal_blocker(v).second == no_vertex;
      state_.undo_insert();
    }
    state_.undo_insert();
    return ok;
  }

  // A hole is cut this many times at most: each cut halves two of its
  // edges, and a hole shrunk further toward a point that stays in its part's
  // way would only become a sliver whose blend rounding decides.
  static constexpr int max_hole_cuts = 8;

  // A corner of a hole down to its root triangle that blocks removals, the
  // one that blocks the most (ties: the smallest id), or no_vertex. Cutting
  // it shrinks the hole inside itself, which no other vertex can block, and
  // may free its part's corners (doc/hierarchy.md, Rings).
  Vertex_id blocking_hole_corner() const {
    Vertex_id best = no_vertex;
    std::size_t most = 0;
    for (Vertex_id v : state_.ring().sequence()) {
      const std::size_t j = state_.ring().ring_of(v);
      if (!ring_done(v) || !rings_.is_hole(j) || state_.ring().ring_size(rings_.part_of[j]) <= 3 ||
          hole_cuts_[j] >= max_hole_cuts)
        continue;
      std::size_t blocked = 0;
      for (Vertex_id x : blocked_by_[v]) blocked += state_.ring().contains(x) ? 1 : 0;
      if (blocked > most) {
        best = v;
        most = blocked;
      }
    }
    return best;
  }

  // Cuts a blocking hole's corner at its middle if there is one; else the
  // corner that can be cut farthest from its vertex (ties: the smallest angle
  // vector, then the smallest id). Then removes that vertex.
  void cut_corner() {
    if (const Vertex_id h = blocking_hole_corner(); h != no_vertex && corner_can_be_cut(h, 1)) {
      ++hole_cuts_[state_.ring().ring_of(h)];
      cut_corner_at(h, 1);
      return;
    }
    Vertex_id best = no_vertex;
    int best_k = max_halvings + 1;
    std::vector<double> best_key;
    for (Vertex_id v : state_.ring().sequence()) {
      if (ring_done(v)) continue;
      const std::vector<double> key = removal_key(v);
      for (int k = 1; k <= std::min(best_k, max_halvings); ++k) {
        if (k == best_k && !(key < best_key)) break;
        if (corner_can_be_cut(v, k)) {
          best = v;
          best_k = k;
          best_key = key;
          break;
        }
      }
    }
    if (best == no_vertex)
      throw Construction_error("no vertex can be removed and no corner can be cut (" +
                               std::to_string(state_.ring().size()) + " vertices alive)" + rings_left());
    cut_corner_at(best, best_k);
  }

  void cut_corner_at(Vertex_id v, int k) {
    const double t = std::ldexp(1.0, -k);
    const Vertex_id u = state_.ring().prev(v), w = state_.ring().next(v);
    const std::vector<Point_2> a = points_towards(v, u, t), b = points_towards(v, w, t);
    insert(u, a);
    insert(v, b);
    remove(v);
    ++statistics_.forced_refinements;
    statistics_.forced_refinement_vertices += 2;
  }

  std::size_t n_;
  std::size_t input_count_;
  Exact_state<Traits> state_;
  Compatible_hierarchy_options options_;
  Hierarchy_rings rings_;
  std::vector<int> hole_cuts_;                           // per ring, the cuts of blocking_hole_corner
  std::vector<CGAL::Orientation> interior_orientation_;  // of ring j in shape s at [j * n + s]
  std::vector<double> angles_;                           // interior angle of vertex v in shape s at [v * n + s]
  std::vector<std::uint32_t> version_;
  std::vector<std::vector<Vertex_id>> blocked_by_;
  std::vector<int> touched_at_;  // the level at which a neighbour of v was last removed
  std::priority_queue<Entry, std::vector<Entry>, Later> heap_;
  std::vector<Hierarchy_event> events_;
  int level_ = 1;
  std::vector<double> area_;              // |area| of the alive polygon, per shape
  std::vector<double> folded_angle_sum_;  // sum of min(theta, 2 pi - theta), per shape
  std::vector<double> threshold_;         // l_s, never decreasing
  double d_max_ = 0.0;
  std::size_t size_budget_ = 0;
  std::size_t cap_ = 0;
  Construction_statistics statistics_;
};

}  // namespace internal
}  // namespace polyblend

#endif
