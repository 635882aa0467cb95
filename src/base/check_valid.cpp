#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Shape_2d.h>

#include "base/Simplicity_sweep.h"
#include "base/exact_segments.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace polyblend {

std::size_t Shape_2d::part_count() const {
  return static_cast<std::size_t>(std::count(part_of.begin(), part_of.end(), outer));
}

Hierarchy_rings rings_of(const Shape_2d& shape) {
  Hierarchy_rings rings{{}, shape.part_of};
  for (const Polygon_2d& ring : shape.rings) rings.sizes.push_back(ring.size());
  return rings;
}

Polygon_2d joined_points(const Shape_2d& shape) {
  Polygon_2d out;
  for (const Polygon_2d& ring : shape.rings) out.insert(out.end(), ring.begin(), ring.end());
  return out;
}

Shape_2d shape_of(const Hierarchy_rings& rings, const Polygon_2d& points) {
  if (points.size() < rings.vertex_count())
    throw Invalid_input(
        Invalid_input::npos, Invalid_input::npos,
        std::to_string(points.size()) + " points for rings of " + std::to_string(rings.vertex_count()) + " vertices");
  Shape_2d shape{{}, rings.part_of};
  auto next = points.begin();
  for (std::size_t size : rings.sizes) {
    shape.rings.emplace_back(next, next + static_cast<std::ptrdiff_t>(size));
    next += static_cast<std::ptrdiff_t>(size);
  }
  return shape;
}

namespace {

std::string ring_name(const Shape_2d& shape, std::size_t j) {
  return "ring " + std::to_string(j) +
         (shape.is_hole(j) ? " (a hole of ring " + std::to_string(shape.part_of[j]) + ")" : " (outer)");
}

Shape_report fault(std::size_t ring, std::size_t other_ring, std::string reason) {
  return {false, ring, other_ring, std::move(reason)};
}

Shape_report check_structure(const Shape_2d& shape) {
  if (shape.rings.empty()) return fault(Shape_report::npos, Shape_report::npos, "a shape needs at least one ring");
  if (shape.part_of.size() != shape.rings.size())
    return fault(Shape_report::npos, Shape_report::npos,
                 "part_of has " + std::to_string(shape.part_of.size()) + " entries for " +
                     std::to_string(shape.rings.size()) + " rings");
  for (std::size_t j = 0; j < shape.rings.size(); ++j) {
    const std::size_t part = shape.part_of[j];
    if (part != Shape_2d::outer && (part >= shape.rings.size() || shape.is_hole(part)))
      return fault(
          j, Shape_report::npos,
          "ring " + std::to_string(j) + " is a hole of ring " + std::to_string(part) + ", which is not an outer ring");
    const Polygon_2d& ring = shape.rings[j];
    if (ring.size() < 3)
      return fault(j, Shape_report::npos,
                   ring_name(shape, j) + " needs at least 3 vertices, it has " + std::to_string(ring.size()));
    for (std::size_t i = 0; i < ring.size(); ++i)
      if (!std::isfinite(ring[i].x) || !std::isfinite(ring[i].y))
        return fault(j, Shape_report::npos,
                     ring_name(shape, j) + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  return {};
}

// One sweep over the edges of all rings: the first pair that meets, of one
// ring (not simple) or of two.
Shape_report check_meeting(const Shape_2d& shape) {
  std::vector<Point_2d> points;
  std::vector<std::size_t> starts{0}, ring_of;
  for (std::size_t j = 0; j < shape.rings.size(); ++j) {
    points.insert(points.end(), shape.rings[j].begin(), shape.rings[j].end());
    starts.push_back(points.size());
    ring_of.insert(ring_of.end(), shape.rings[j].size(), j);
  }
  const auto [e, f] = internal::Simplicity_sweep().smallest_meeting_pair(points.data(), starts);
  if (e == internal::Simplicity_sweep::npos) return {};
  const std::size_t r = ring_of[e], s = ring_of[f];
  const auto edge = [&](std::size_t global) {
    const std::size_t ring = ring_of[global], i = global - starts[ring], n = shape.rings[ring].size();
    return "edge " + std::to_string(i) + " (" + std::to_string(i) + "-" + std::to_string((i + 1) % n) + ")";
  };
  if (r == s)
    return fault(r, Shape_report::npos,
                 ring_name(shape, r) + " is not simple: " + edge(e) + " and " + edge(f) + " meet");
  return fault(r, s,
               ring_name(shape, r) + " and " + ring_name(shape, s) + " meet: " + edge(e) + " of the one and " +
                   edge(f) + " of the other");
}

// Disjoint rings nest as their first vertices do: a ring that does not
// meet another lies wholly inside it or wholly outside.
Shape_report check_nesting(const Shape_2d& shape) {
  const std::size_t rings = shape.rings.size();
  for (std::size_t j = 0; j < rings; ++j) {
    const Point_2d& q = shape.rings[j].front();
    if (shape.is_hole(j) && !internal::inside_ring(q, shape.rings[shape.part_of[j]]))
      return fault(j, shape.part_of[j], ring_name(shape, j) + " lies outside its outer ring");
    for (std::size_t k = 0; k < rings; ++k) {
      if (k == j || (shape.is_hole(j) && k == shape.part_of[j]) || !internal::inside_ring(q, shape.rings[k])) continue;
      if (shape.is_hole(j))
        return fault(j, k, ring_name(shape, j) + " lies inside " + ring_name(shape, k) + ", not only in its own part");
      return fault(j, k,
                   ring_name(shape, j) + " lies inside " + ring_name(shape, k) +
                       " (a part inside another ring, such as an island in a lake, is not supported)");
    }
  }
  return {};
}

}  // namespace

Shape_report check_valid(const Shape_2d& shape) {
  for (Shape_report (*check)(const Shape_2d&) : {check_structure, check_meeting, check_nesting}) {
    Shape_report report = check(shape);
    if (!report) return report;
  }
  return {};
}

}  // namespace polyblend
