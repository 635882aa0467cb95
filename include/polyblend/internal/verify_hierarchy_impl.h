// polyblend internal: definitions of verify_hierarchy's templates.
#ifndef POLYBLEND_INTERNAL_VERIFY_HIERARCHY_IMPL_H
#define POLYBLEND_INTERNAL_VERIFY_HIERARCHY_IMPL_H

#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/internal/Exact_state.h>

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Surface_sweep_2_algorithms.h>

#include <algorithm>
#include <string>

namespace polyblend {
namespace internal {

template <class Traits>
class Hierarchy_verifier {
 public:
  using Point_2 = typename Traits::Point_2;
  using Points = std::vector<std::vector<Point_2>>;

  Hierarchy_verifier(const Hierarchy_topology& topology, const Points& points, const Verification_options& options,
                     const Traits& traits)
      : topology_(topology), points_(points), options_(options), traits_(traits) {}

  Verification_result run() {
    result_.level_count = topology_.level_count();
    stride_ = second_opinion_stride();
    const int levels = topology_.level_count();
    steps_ = topology_.events().size() + static_cast<std::size_t>(levels / stride_ + 1 + (levels % stride_ != 0));
    check_sizes() && check_input() && check_topology() && replay_events() && second_opinion();
    return result_;
  }

 private:
  using Result = Verification_result;

  bool fail(std::string reason, std::size_t shape = Result::npos, std::size_t event = Result::npos,
            std::size_t vertex = Result::npos, std::size_t triangle = Result::npos) {
    result_.valid = false;
    result_.reason = std::move(reason);
    result_.shape = shape;
    result_.event = event;
    result_.vertex = vertex;
    result_.triangle = triangle;
    return false;
  }

  const Hierarchy_rings& rings() const { return topology_.rings(); }
  bool several_rings() const { return rings().count() > 1; }

  bool check_sizes() {
    const std::size_t n = topology_.input_vertex_count(), v = topology_.vertex_count();
    if (points_.empty()) return fail("the hierarchy has no shapes");
    if (const std::string problem = rings().problem(); !problem.empty())
      return fail("the rings are invalid: " + problem);
    if (rings().vertex_count() != n)
      return fail("the rings hold " + std::to_string(rings().vertex_count()) + " vertices, not the input's " +
                  std::to_string(n));
    if (n < 3) return fail("the input has " + std::to_string(n) + " vertices; a polygon needs at least 3");
    if (v < n)
      return fail("vertex_count " + std::to_string(v) + " is below the input vertex count " + std::to_string(n));
    for (std::size_t s = 0; s < points_.size(); ++s)
      if (points_[s].size() != v)
        return fail("has " + std::to_string(points_[s].size()) + " points, not vertex_count " + std::to_string(v), s);
    return true;
  }

  std::vector<Point_2> input_polygon(std::size_t s) const {
    return std::vector<Point_2>(points_[s].begin(), points_[s].begin() + topology_.input_vertex_count());
  }

  // Ring j of shape s at level 0.
  std::vector<Point_2> input_ring(std::size_t s, std::size_t j) const {
    const auto begin = points_[s].begin() + rings().first_vertex(j);
    return std::vector<Point_2>(begin, begin + rings().sizes[j]);
  }

  bool check_input() {
    if (several_rings()) return check_ring_input();
    for (std::size_t s = 0; s < points_.size(); ++s) {
      try {
        validate_polygon(s, input_polygon(s), traits_);
      } catch (const Invalid_input& e) {
        return fail("level 0 is invalid: the input " + e.reason(), s, Result::npos, e.vertex());
      }
      const std::vector<Point_2> input = input_polygon(s);
      orientations_.push_back(CGAL::orientation_2(input.begin(), input.end(), traits_.kernel()));
    }
    return true;
  }

  // Orientations are kept per ring and shape, at [j * shapes + s].
  bool check_ring_input() {
    std::vector<std::vector<std::vector<Point_2>>> shapes(points_.size());
    for (std::size_t s = 0; s < points_.size(); ++s)
      for (std::size_t j = 0; j < rings().count(); ++j) shapes[s].push_back(input_ring(s, j));
    try {
      validate_ring_shapes(shapes, rings().part_of, traits_);
    } catch (const Invalid_input& e) {
      return fail("level 0 is invalid: " + e.reason(), e.shape(), Result::npos, e.vertex());
    }
    for (std::size_t j = 0; j < rings().count(); ++j)
      for (std::size_t s = 0; s < points_.size(); ++s)
        orientations_.push_back(CGAL::orientation_2(shapes[s][j].begin(), shapes[s][j].end(), traits_.kernel()));
    return true;
  }

  bool check_topology() {
    Hierarchy_topology derived;
    try {
      derived = derive_topology(rings(), topology_.events());
    } catch (const Topology_error& e) {
      return fail(e.reason(), Result::npos, e.event());
    }
    if (derived.vertex_count() != topology_.vertex_count())
      return fail("vertex_count is " + std::to_string(topology_.vertex_count()) + " but the events create " +
                  std::to_string(derived.vertex_count()) + " vertices");
    const auto &mine = topology_.triangles(), &rules = derived.triangles();
    if (mine.size() != rules.size())
      return fail("there are " + std::to_string(mine.size()) + " triangles; the events give " +
                  std::to_string(rules.size()) + " (one per removal, then the root)");
    for (std::size_t t = 0; t < mine.size(); ++t)
      if (!(mine[t] == rules[t]))
        return fail(triangle_mismatch(mine[t], rules[t]), Result::npos, Result::npos, mine[t].detail, t);
    return true;
  }

  static std::string triangle_mismatch(const Hierarchy_triangle& mine, const Hierarchy_triangle& rule) {
    auto parent = [](std::size_t p) {
      return p == Hierarchy_triangle::no_parent ? std::string("none") : std::to_string(p);
    };
    if (mine.detail != rule.detail)
      return "the detail vertex is " + std::to_string(mine.detail) + "; the events give " + std::to_string(rule.detail);
    if (mine.base != rule.base)
      return "the base is (" + std::to_string(mine.base[0]) + ", " + std::to_string(mine.base[1]) +
             "); the events give (" + std::to_string(rule.base[0]) + ", " + std::to_string(rule.base[1]) + ")";
    if (mine.level != rule.level)
      return "the level is " + std::to_string(mine.level) + "; the events give " + std::to_string(rule.level);
    return "the parent is " + parent(mine.parent) + "; the rules give " + parent(rule.parent);
  }

  bool replay_events() {
    Points input;
    for (std::size_t s = 0; s < points_.size(); ++s) input.push_back(input_polygon(s));
    Exact_state<Traits> state(std::move(input), rings().sizes, traits_);
    const auto& events = topology_.events();
    for (std::size_t i = 0; i < events.size(); ++i) {
      if (i % 256 == 0) step(i);
      const Hierarchy_event& e = events[i];
      if (e.kind == Hierarchy_event::Kind::insert) {
        std::vector<Point_2> at;
        for (std::size_t s = 0; s < points_.size(); ++s) {
          at.push_back(points_[s][e.vertex]);
          if (!state.insertion_valid(s, e.after, at.back()))
            return fail("inserting vertex " + std::to_string(e.vertex) + " between " + std::to_string(e.after) +
                            " and " + std::to_string(e.before) + " makes the polygon non-simple",
                        s, i, e.vertex);
        }
        state.insert(e.after, at);
      } else {
        const Vertex_id u = state.ring().prev(e.vertex), w = state.ring().next(e.vertex);
        const auto [s, blocker] = state.removal_blocker(e.vertex);
        if (blocker != no_vertex)
          return fail("removing vertex " + std::to_string(e.vertex) + " breaks simplicity or orientation: vertex " +
                          std::to_string(blocker) + " lies in the closed triangle (" + std::to_string(u) + ", " +
                          std::to_string(e.vertex) + ", " + std::to_string(w) + ")",
                      s, i, e.vertex);
        state.erase(e.vertex);
      }
    }
    return true;
  }

  void step(std::size_t done) const { report(options_.progress, done, steps_); }

  // 1 when the second opinion can check every level within its budget, else
  // the spacing of the levels it checks.
  int second_opinion_stride() const {
    const auto& events = topology_.events();
    const int levels = topology_.level_count();
    std::vector<std::size_t> size_at(levels + 1, 0);
    {
      std::size_t alive = topology_.input_vertex_count(), k = 0;
      for (int level = 0; level <= levels; ++level) {
        for (; k < events.size() && events[k].level <= level; ++k)
          alive += events[k].kind == Hierarchy_event::Kind::insert ? 1 : std::size_t(-1);
        size_at[level] = alive;
      }
    }
    std::size_t total = 0;
    for (std::size_t s : size_at) total += s * points_.size();
    const std::size_t stride = total <= options_.second_opinion_budget
                                   ? 1
                                   : total / std::max<std::size_t>(options_.second_opinion_budget, 1) + 1;
    return static_cast<int>(std::min<std::size_t>(stride, static_cast<std::size_t>(levels) + 1));
  }

  // Every level's polygon by CGAL's own test, as far as the budget allows.
  bool second_opinion() {
    const auto& events = topology_.events();
    const int levels = topology_.level_count();
    Alive_ring ring(rings().sizes);
    std::size_t k = 0;
    for (int level = 0; level <= levels; ++level) {
      for (; k < events.size() && events[k].level <= level; ++k) {
        if (events[k].kind == Hierarchy_event::Kind::insert)
          ring.insert_after(events[k].after);
        else
          ring.erase(events[k].vertex);
      }
      if (level % stride_ != 0 && level != levels) continue;
      step(events.size() + static_cast<std::size_t>(result_.levels_checked_independently));
      ++result_.levels_checked_independently;
      for (std::size_t s = 0; s < points_.size(); ++s)
        if (!second_opinion_of(ring, s, level)) return false;
    }
    step(steps_);
    return true;
  }

  using Kernel_polygon = CGAL::Polygon_2<typename Traits::Kernel>;

  bool second_opinion_of(const Alive_ring& ring, std::size_t s, int level) {
    std::vector<Kernel_polygon> polygons;
    for (std::size_t j = 0; j < ring.ring_count(); ++j) {
      polygons.emplace_back();
      for (Vertex_id v : ring.ring_sequence(j)) polygons.back().push_back(points_[s][v]);
      const std::string which = several_rings() ? "ring " + std::to_string(j) + " of " : "";
      if (!polygons.back().is_simple())
        return fail("CGAL::Polygon_2::is_simple rejects " + which + "the polygon of level " + std::to_string(level), s);
      if (polygons.back().orientation() != orientations_[j * points_.size() + s])
        return fail(which + "the polygon of level " + std::to_string(level) + " has lost its orientation", s);
    }
    return !several_rings() || rings_apart(polygons, s, level);
  }

  // Simple rings are pairwise disjoint when no two edges meet inside either
  // (CGAL's surface sweep, in exact constructions: it computes the points
  // where edges meet, and rounded ones find rings meeting that do not) and
  // no two vertices coincide; disjoint rings nest as one vertex of each says
  // (CGAL::bounded_side_2).
  bool rings_apart(const std::vector<Kernel_polygon>& polygons, std::size_t s, int level) {
    using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
    using Segment_traits = CGAL::Arr_segment_traits_2<Exact>;
    const CGAL::Cartesian_converter<typename Traits::Kernel, Exact> to_exact;
    std::vector<typename Segment_traits::Curve_2> edges;
    std::vector<Point_2> vertices;
    for (const Kernel_polygon& polygon : polygons) {
      for (auto e = polygon.edges_begin(); e != polygon.edges_end(); ++e)
        edges.emplace_back(to_exact(e->source()), to_exact(e->target()));
      vertices.insert(vertices.end(), polygon.vertices_begin(), polygon.vertices_end());
    }
    const std::string at = " at level " + std::to_string(level);
    Segment_traits segment_traits;
    if (CGAL::do_curves_intersect(edges.begin(), edges.end(), segment_traits))
      return fail("CGAL's surface sweep finds two rings meeting" + at, s);
    std::sort(vertices.begin(), vertices.end(),
              [&](const Point_2& a, const Point_2& b) { return traits_.compare_xy_2_object()(a, b) == CGAL::SMALLER; });
    const auto equal = [&](const Point_2& a, const Point_2& b) {
      return traits_.compare_xy_2_object()(a, b) == CGAL::EQUAL;
    };
    if (std::adjacent_find(vertices.begin(), vertices.end(), equal) != vertices.end())
      return fail("two rings share a vertex" + at, s);
    for (std::size_t j = 0; j < polygons.size(); ++j)
      for (std::size_t k = 0; k < polygons.size(); ++k) {
        if (k == j) continue;
        const bool inside = polygons[k].bounded_side(*polygons[j].vertices_begin()) == CGAL::ON_BOUNDED_SIDE;
        if (inside != (rings().part_of[j] == k))
          return fail(
              "ring " + std::to_string(j) + (inside ? " lies inside" : " has left") + " ring " + std::to_string(k) + at,
              s);
      }
    return true;
  }

  const Hierarchy_topology& topology_;
  const Points& points_;
  Verification_options options_;
  Traits traits_;
  std::vector<CGAL::Orientation> orientations_;
  Verification_result result_;
  int stride_ = 1;
  std::size_t steps_ = 0;  // events, then the levels of the second opinion
};

}  // namespace internal

template <class Traits>
Verification_result verify_hierarchy(const Hierarchy_topology& topology,
                                     const std::vector<std::vector<typename Traits::Point_2>>& points,
                                     const Verification_options& options, const Traits& traits) {
  return internal::Hierarchy_verifier<Traits>(topology, points, options, traits).run();
}

}  // namespace polyblend

#endif
