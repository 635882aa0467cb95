#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/limits.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include "blend/Numeric_layout.h"
#include "blend/blend_triangle.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

namespace polyblend {

namespace {

[[noreturn]] void refuse_topology(const std::string& reason) {
  throw Invalid_input(Invalid_input::npos, Invalid_input::npos, "topology: " + reason);
}

using internal::Numeric_layout;
using internal::Slot_pair;

void check_points(const Numeric_layout& layout) {
  const Hierarchy_topology& topology = layout.topology;
  const std::vector<Polygon_2d>& points = layout.points;
  if (points.empty()) throw Invalid_input(Invalid_input::npos, Invalid_input::npos, "no shape");
  const std::size_t v_count = topology.vertex_count();
  for (std::size_t s = 0; s < points.size(); ++s) {
    if (points[s].size() != v_count)
      throw Invalid_input(s, Invalid_input::npos,
                          "has " + std::to_string(points[s].size()) + " points, the hierarchy has " +
                              std::to_string(v_count) + " vertices");
    for (std::size_t v = 0; v < v_count; ++v) {
      const Point_2d& p = points[s][v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Invalid_input(s, v, "coordinate is not finite");
      if (std::max(std::abs(p.x), std::abs(p.y)) > max_blend_coordinate)
        throw Invalid_input(s, v,
                            "a coordinate is beyond 1e75 in magnitude, the range of the blend; scale the shapes down");
    }
  }
}

// A stored or imported topology is taken as it is, so check what the blend
// relies on to stay in bounds: ids exist and every parent is placed first.
void check_topology(const Hierarchy_topology& topology) {
  const std::vector<Hierarchy_triangle>& triangles = topology.triangles();
  if (triangles.empty()) refuse_topology("no triangle");
  const Hierarchy_rings& rings = topology.rings();
  if (const std::string problem = rings.problem(); !problem.empty()) refuse_topology(problem);
  if (topology.input_vertex_count() < 3 || topology.vertex_count() < topology.input_vertex_count() ||
      rings.vertex_count() != topology.input_vertex_count() || triangles.size() < rings.count())
    refuse_topology("inconsistent vertex counts");
  const std::size_t root = topology.root(), first_root = topology.ring_root(0);
  if (triangles[root].level < 1) refuse_topology("the root has a level below 1");
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Hierarchy_triangle& tri = triangles[t];
    const std::string name = "triangle " + std::to_string(t);
    for (Vertex_id v : {tri.detail, tri.base[0], tri.base[1]})
      if (v >= topology.vertex_count()) refuse_topology(name + " has vertex id " + std::to_string(v) + " out of range");
    if (t >= first_root) {
      // The roots are placed by the rule of doc/hierarchy.md, Rings.
      const std::size_t placing = rings.placing_ring(t - first_root);
      const std::size_t parent =
          placing == Hierarchy_rings::outer ? Hierarchy_triangle::no_parent : topology.ring_root(placing);
      if (tri.parent != parent || tri.level != triangles[root].level)
        refuse_topology(name + ", the root of ring " + std::to_string(t - first_root) +
                        ", is not at the top level with the parent that its ring's place gives it");
      continue;
    }
    if (tri.level < 1) refuse_topology(name + " has level " + std::to_string(tri.level) + " below 1");
    if (tri.parent >= triangles.size()) refuse_topology(name + " has no valid parent");
    if (triangles[tri.parent].level <= tri.level)
      refuse_topology(name + " has a parent at level " + std::to_string(triangles[tri.parent].level) +
                      ", not above its level " + std::to_string(tri.level));
    if (tri.level >= triangles[root].level) refuse_topology(name + " is not below the root's level");
  }
}

void lay_out_slots(Numeric_layout& l) {
  const std::vector<Hierarchy_triangle>& triangles = l.topology.triangles();
  const std::size_t count = triangles.size();
  std::vector<std::size_t>&order = l.order, &slot = l.slot, &parent_slot = l.parent_slot;
  std::vector<Vertex_id>&detail = l.detail, &base_start = l.base_start, &base_end = l.base_end;
  order.resize(count);
  std::iota(order.begin(), order.end(), std::size_t(0));
  // Reconstruction undoes the construction: higher levels first, and within
  // a level the latest removal first. The roots come first, each after the
  // root that places it: the first part's, the other parts', the holes'.
  const Hierarchy_rings& rings = l.topology.rings();
  const std::size_t first_root = l.topology.ring_root(0);
  const auto root_rank = [&](std::size_t t) {
    const std::size_t j = t - first_root;
    return std::pair<int, std::size_t>(j == rings.first_part() ? 0 : rings.is_hole(j) ? 2 : 1, j);
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (a >= first_root && b >= first_root) return root_rank(a) < root_rank(b);
    return triangles[a].level != triangles[b].level ? triangles[a].level > triangles[b].level : a > b;
  });
  l.root_count = rings.count();
  slot.resize(count);
  detail.resize(count);
  base_start.resize(count);
  base_end.resize(count);
  parent_slot.resize(count);
  for (std::size_t k = 0; k < count; ++k) slot[order[k]] = k;
  for (std::size_t k = 0; k < count; ++k) {
    const Hierarchy_triangle& tri = triangles[order[k]];
    detail[k] = tri.detail;
    base_start[k] = tri.base[0];
    base_end[k] = tri.base[1];
    parent_slot[k] = tri.parent == Hierarchy_triangle::no_parent ? k : slot[tri.parent];
  }
  const int top = l.topology.level_count();
  std::vector<std::size_t> per_level(static_cast<std::size_t>(top) + 1, 0);
  for (const Hierarchy_triangle& tri : triangles) ++per_level[tri.level];
  // The slots of level L follow those of every level above L.
  l.level_first_slot.assign(per_level.size(), 0);
  for (int level = top - 1; level >= 0; --level)
    l.level_first_slot[level] = l.level_first_slot[level + 1] + per_level[level + 1];
}

Point_2d base_midpoint(const Polygon_2d& points, const Numeric_layout& l, std::size_t k) {
  const Point_2d &u = points[l.base_start[k]], &w = points[l.base_end[k]];
  return {0.5 * (u.x + w.x), 0.5 * (u.y + w.y)};
}

void measure_triangles(Numeric_layout& l) {
  const std::size_t n = l.shape_count(), count = l.order.size();
  std::vector<Slot_pair>& pairs = l.pairs;
  std::vector<unsigned char>& close_angles = l.close_angles;
  const std::vector<Polygon_2d>& points = l.points;
  const std::vector<Vertex_id>&base_start = l.base_start, &base_end = l.base_end, &detail = l.detail;
  const std::vector<std::size_t>&order = l.order, &parent_slot = l.parent_slot;
  pairs.assign((count + 1) / 2 * n, Slot_pair());
  std::vector<double> base_angle(count * n);
  // Slot order puts every parent before its children.
  for (std::size_t k = 0; k < count; ++k)
    for (std::size_t s = 0; s < n; ++s) {
      const Polygon_2d& p = points[s];
      const internal::Triangle_measure m = internal::measure_triangle(p[base_start[k]], p[detail[k]], p[base_end[k]]);
      if (!(0.5 * (m.at_start + m.at_end) >= min_blend_length))
        throw Invalid_input(s, Invalid_input::npos,
                            "triangle " + std::to_string(order[k]) +
                                " has a base shorter than 1e-75, the shortest the blend takes; scale the shapes up");
      Slot_pair& pair = pairs[k / 2 * n + s];
      const std::size_t lane = k % 2;
      pair.at_apex[lane] = m.at_apex;
      pair.at_start[lane] = m.at_start;
      pair.at_end[lane] = m.at_end;
      pair.left[lane] = m.apex_left ? ~std::uint64_t(0) : 0;
      pair.base[lane] = m.base;
      pair.apex_x[lane] = m.apex_x;
      pair.apex_y[lane] = m.apex_y;
      base_angle[k * n + s] = m.base_angle;
      const double reference = k == 0 ? 0.0 : base_angle[parent_slot[k] * n + s];
      pair.angle[lane] = internal::wrap_angle(m.base_angle - reference);
    }
  close_angles.assign(pairs.size() / n, 1);
  for (std::size_t p = 0; p < close_angles.size(); ++p)
    for (std::size_t lane = 0; lane < 2; ++lane)
      for (std::size_t s = 0; s < n; ++s)
        for (std::size_t r = 0; r < n; ++r) {
          const double difference = pairs[p * n + s].angle[lane] - pairs[p * n + r].angle[lane];
          if (internal::wrap_angle(difference) != difference) close_angles[p] = 0;
        }
  l.root_midpoint.resize(n);
  for (std::size_t s = 0; s < n; ++s) l.root_midpoint[s] = base_midpoint(points[s], l, 0);
  l.root_offset.assign(l.root_count * n, {0.0, 0.0});
  for (std::size_t k = 1; k < l.root_count; ++k)
    for (std::size_t s = 0; s < n; ++s) {
      const std::size_t p = parent_slot[k];
      const Point_2d &u = points[s][base_start[p]], &w = points[s][base_end[p]];
      const Point_2d from = base_midpoint(points[s], l, p), to = base_midpoint(points[s], l, k);
      const Point_2d uw{w.x - u.x, w.y - u.y}, d{to.x - from.x, to.y - from.y};
      const double b = std::hypot(uw.x, uw.y);  // at least min_blend_length, as checked above
      l.root_offset[k * n + s] = {(d.x * uw.x + d.y * uw.y) / b, (uw.x * d.y - uw.y * d.x) / b};
    }
}

std::shared_ptr<const Numeric_layout> lay_out(Hierarchy_topology topology, std::vector<Polygon_2d> points) {
  auto layout = std::make_shared<Numeric_layout>();
  layout->topology = std::move(topology);
  layout->points = std::move(points);
  check_points(*layout);
  check_topology(layout->topology);
  lay_out_slots(*layout);
  measure_triangles(*layout);
  internal::centre_shapes(layout->points, internal::First_ids{layout->topology.input_vertex_count()},
                          layout->centred_inputs);
  return layout;
}

}  // namespace

namespace internal {
const Numeric_layout& layout_of(const Numeric_hierarchy& hierarchy) { return *hierarchy.layout_; }
}  // namespace internal

Numeric_hierarchy::Numeric_hierarchy(Hierarchy_topology topology, std::vector<Polygon_2d> points)
    : layout_(lay_out(std::move(topology), std::move(points))) {}

std::size_t Numeric_hierarchy::shape_count() const noexcept { return layout_->shape_count(); }
std::size_t Numeric_hierarchy::input_vertex_count() const noexcept { return layout_->topology.input_vertex_count(); }
std::size_t Numeric_hierarchy::triangle_count() const noexcept { return layout_->order.size(); }
int Numeric_hierarchy::level_count() const noexcept { return layout_->topology.level_count(); }
const Hierarchy_topology& Numeric_hierarchy::topology() const noexcept { return layout_->topology; }
const Polygon_2d& Numeric_hierarchy::points(std::size_t s) const { return layout_->points[s]; }
const std::vector<std::size_t>& Numeric_hierarchy::reconstruction_order() const noexcept { return layout_->order; }
std::size_t Numeric_hierarchy::slot(std::size_t t) const { return layout_->slot[t]; }
const Point_2d& Numeric_hierarchy::root_base_midpoint(std::size_t s) const { return layout_->root_midpoint[s]; }

double Numeric_hierarchy::apex_along(std::size_t t, std::size_t s) const {
  return layout_->record(t, s).apex_x[layout_->lane(t)];
}
double Numeric_hierarchy::apex_across(std::size_t t, std::size_t s) const {
  return layout_->record(t, s).apex_y[layout_->lane(t)];
}
bool Numeric_hierarchy::apex_left(std::size_t t, std::size_t s) const {
  return layout_->record(t, s).left[layout_->lane(t)] != 0;
}
double Numeric_hierarchy::relative_angle(std::size_t t, std::size_t s) const {
  return layout_->record(t, s).angle[layout_->lane(t)];
}

double Numeric_hierarchy::base_length(std::size_t t, std::size_t s) const {
  const Slot_pair& r = layout_->record(t, s);
  const std::size_t lane = layout_->lane(t);
  return 0.5 * (r.at_start[lane] + r.at_end[lane]);
}

double Numeric_hierarchy::leg_p(std::size_t t, std::size_t s) const {
  const Slot_pair& r = layout_->record(t, s);
  const std::size_t lane = layout_->lane(t);
  return 0.5 * (r.at_apex[lane] + r.at_start[lane]);
}

double Numeric_hierarchy::leg_q(std::size_t t, std::size_t s) const {
  const Slot_pair& r = layout_->record(t, s);
  const std::size_t lane = layout_->lane(t);
  return 0.5 * (r.at_apex[lane] + r.at_end[lane]);
}

}  // namespace polyblend
