#include <polyblend/base/Invalid_input.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include "blend/blend_triangle.h"
#include <polyblend/base/limits.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace polyblend {

namespace {

[[noreturn]] void refuse_topology(const std::string& reason) {
  throw Invalid_input(Invalid_input::npos, Invalid_input::npos, "topology: " + reason);
}

}  // namespace

Numeric_hierarchy::Numeric_hierarchy(Hierarchy_topology topology, std::vector<Polygon_2d> points)
    : topology_(std::move(topology)), points_(std::move(points)) {
  check_points();
  check_topology();
  lay_out_slots();
  measure_triangles();
}

void Numeric_hierarchy::check_points() const {
  if (points_.empty()) throw Invalid_input(Invalid_input::npos, Invalid_input::npos, "no shape");
  const std::size_t v_count = topology_.vertex_count();
  for (std::size_t s = 0; s < points_.size(); ++s) {
    if (points_[s].size() != v_count)
      throw Invalid_input(s, Invalid_input::npos,
                          "has " + std::to_string(points_[s].size()) + " points, the hierarchy has " +
                              std::to_string(v_count) + " vertices");
    for (std::size_t v = 0; v < v_count; ++v) {
      const Point_2d& p = points_[s][v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Invalid_input(s, v, "coordinate is not finite");
      if (std::max(std::abs(p.x), std::abs(p.y)) > max_blend_coordinate)
        throw Invalid_input(s, v, "a coordinate is beyond 1e75 in magnitude, the range of the blend; scale the shapes down");
    }
  }
}

// A stored or imported topology is taken as it is, so check what the blend
// relies on to stay in bounds: ids exist and every parent is placed first.
void Numeric_hierarchy::check_topology() const {
  const std::vector<Hierarchy_triangle>& triangles = topology_.triangles();
  if (triangles.empty()) refuse_topology("no triangle");
  if (topology_.input_vertex_count() < 3 || topology_.vertex_count() < topology_.input_vertex_count())
    refuse_topology("inconsistent vertex counts");
  const std::size_t root = topology_.root();
  if (triangles[root].level < 1) refuse_topology("the root has a level below 1");
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Hierarchy_triangle& tri = triangles[t];
    const std::string name = "triangle " + std::to_string(t);
    for (Vertex_id v : {tri.detail, tri.base[0], tri.base[1]})
      if (v >= topology_.vertex_count()) refuse_topology(name + " has vertex id " + std::to_string(v) + " out of range");
    if (t == root) {
      if (tri.parent != Hierarchy_triangle::no_parent) refuse_topology("the root (last triangle) has a parent");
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

void Numeric_hierarchy::lay_out_slots() {
  const std::vector<Hierarchy_triangle>& triangles = topology_.triangles();
  const std::size_t count = triangles.size();
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), std::size_t(0));
  // Reconstruction undoes the construction: higher levels first, and within
  // a level the latest removal first.
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return triangles[a].level != triangles[b].level ? triangles[a].level > triangles[b].level : a > b;
  });
  slot_.resize(count);
  detail_.resize(count);
  base_start_.resize(count);
  base_end_.resize(count);
  parent_slot_.resize(count);
  for (std::size_t k = 0; k < count; ++k) slot_[order_[k]] = k;
  for (std::size_t k = 0; k < count; ++k) {
    const Hierarchy_triangle& tri = triangles[order_[k]];
    detail_[k] = tri.detail;
    base_start_[k] = tri.base[0];
    base_end_[k] = tri.base[1];
    parent_slot_[k] = tri.parent == Hierarchy_triangle::no_parent ? k : slot_[tri.parent];
  }
  const int top = topology_.level_count();
  std::vector<std::size_t> per_level(static_cast<std::size_t>(top) + 1, 0);
  for (const Hierarchy_triangle& tri : triangles) ++per_level[tri.level];
  // The slots of level L follow those of every level above L.
  level_first_slot_.assign(per_level.size(), 0);
  for (int level = top - 1; level >= 0; --level)
    level_first_slot_[level] = level_first_slot_[level + 1] + per_level[level + 1];
}

void Numeric_hierarchy::measure_triangles() {
  const std::size_t n = shape_count(), count = triangle_count();
  pairs_.assign((count + 1) / 2 * n, Slot_pair());
  std::vector<double> base_angle(count * n);
  // Slot order puts every parent before its children.
  for (std::size_t k = 0; k < count; ++k)
    for (std::size_t s = 0; s < n; ++s) {
      const Polygon_2d& p = points_[s];
      const internal::Triangle_measure m = internal::measure_triangle(p[base_start_[k]], p[detail_[k]], p[base_end_[k]]);
      if (!(0.5 * (m.at_start + m.at_end) >= min_blend_length))
        throw Invalid_input(s, Invalid_input::npos,
                            "triangle " + std::to_string(order_[k]) +
                                " has a base shorter than 1e-75, the shortest the blend takes; scale the shapes up");
      Slot_pair& pair = pairs_[k / 2 * n + s];
      const std::size_t lane = k % 2;
      pair.at_apex[lane] = m.at_apex;
      pair.at_start[lane] = m.at_start;
      pair.at_end[lane] = m.at_end;
      pair.left[lane] = m.apex_left ? ~std::uint64_t(0) : 0;
      pair.base[lane] = m.base;
      pair.apex_x[lane] = m.apex_x;
      pair.apex_y[lane] = m.apex_y;
      base_angle[k * n + s] = m.base_angle;
      const double reference = k == 0 ? 0.0 : base_angle[parent_slot_[k] * n + s];
      pair.angle[lane] = internal::wrap_angle(m.base_angle - reference);
    }
  close_angles_.assign(pairs_.size() / n, 1);
  for (std::size_t p = 0; p < close_angles_.size(); ++p)
    for (std::size_t lane = 0; lane < 2; ++lane)
      for (std::size_t s = 0; s < n; ++s)
        for (std::size_t r = 0; r < n; ++r) {
          const double difference = pairs_[p * n + s].angle[lane] - pairs_[p * n + r].angle[lane];
          if (internal::wrap_angle(difference) != difference) close_angles_[p] = 0;
        }
  root_midpoint_.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const Point_2d &u = points_[s][base_start_[0]], &w = points_[s][base_end_[0]];
    root_midpoint_[s] = {0.5 * (u.x + w.x), 0.5 * (u.y + w.y)};
  }
}

double Numeric_hierarchy::base_length(std::size_t t, std::size_t s) const {
  const Slot_pair& r = record(t, s);
  return 0.5 * (r.at_start[lane(t)] + r.at_end[lane(t)]);
}

double Numeric_hierarchy::leg_p(std::size_t t, std::size_t s) const {
  const Slot_pair& r = record(t, s);
  return 0.5 * (r.at_apex[lane(t)] + r.at_start[lane(t)]);
}

double Numeric_hierarchy::leg_q(std::size_t t, std::size_t s) const {
  const Slot_pair& r = record(t, s);
  return 0.5 * (r.at_apex[lane(t)] + r.at_end[lane(t)]);
}

}  // namespace polyblend
