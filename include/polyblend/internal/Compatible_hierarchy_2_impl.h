// polyblend internal: definitions of Compatible_hierarchy_2's templates.
#ifndef POLYBLEND_INTERNAL_COMPATIBLE_HIERARCHY_2_IMPL_H
#define POLYBLEND_INTERNAL_COMPATIBLE_HIERARCHY_2_IMPL_H

#include <polyblend/base/Shape_2d.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/internal/Hierarchy_builder.h>

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace polyblend {

namespace internal {

template <class Traits>
void validate_vertex_counts(const std::vector<std::vector<typename Traits::Point_2>>& shapes) {
  if (shapes.empty()) throw Invalid_input(Invalid_input::npos, Invalid_input::npos, "no shapes given");
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    if (shapes[s].size() < 3)
      throw Invalid_input(s, Invalid_input::npos,
                          "has " + std::to_string(shapes[s].size()) + " vertices; a polygon needs at least 3");
    if (shapes[s].size() != shapes[0].size())
      throw Invalid_input(s, Invalid_input::npos,
                          "has " + std::to_string(shapes[s].size()) + " vertices but shape 0 has " +
                              std::to_string(shapes[0].size()) + "; corresponding shapes need the same count");
  }
}

template <class Traits>
void validate_polygon(std::size_t s, const std::vector<typename Traits::Point_2>& pts, const Traits& traits) {
  using Point_2 = typename Traits::Point_2;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!std::isfinite(CGAL::to_double(pts[i].x())) || !std::isfinite(CGAL::to_double(pts[i].y())))
      throw Invalid_input(s, i, "has a non-finite coordinate");
  std::vector<std::size_t> order(pts.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const auto compare = traits.compare_xy_2_object();
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const CGAL::Comparison_result c = compare(pts[a], pts[b]);
    return c == CGAL::SMALLER || (c == CGAL::EQUAL && a < b);
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (compare(pts[order[k - 1]], pts[order[k]]) == CGAL::EQUAL)
      throw Invalid_input(s, order[k], "repeats vertex " + std::to_string(order[k - 1]));
  const auto orientation = traits.orientation_2_object();
  const Point_2 &p = pts[order.front()], &q = pts[order.back()];  // distinct: no repeats
  const bool all_collinear =
      std::all_of(pts.begin(), pts.end(), [&](const Point_2& x) { return orientation(p, q, x) == CGAL::COLLINEAR; });
  if (all_collinear) throw Invalid_input(s, Invalid_input::npos, "has zero area: all its vertices are collinear");
  if (!CGAL::is_simple_2(pts.begin(), pts.end(), traits.kernel()))
    throw Invalid_input(s, Invalid_input::npos, "is not a simple polygon: two of its edges cross or touch");
}

}  // namespace internal

template <class Traits>
void validate_shapes(const std::vector<std::vector<typename Traits::Point_2>>& shapes, const Traits& traits) {
  internal::validate_vertex_counts<Traits>(shapes);
  for (std::size_t s = 0; s < shapes.size(); ++s) internal::validate_polygon(s, shapes[s], traits);
}

namespace internal {

// Shape s as a Shape_2d, whose exact checks work on doubles: coordinates
// that are not doubles are refused rather than rounded.
template <class Traits>
Shape_2d shape_of_doubles(std::size_t s, const std::vector<std::vector<typename Traits::Point_2>>& rings,
                          const std::vector<std::size_t>& part_of, const Traits& traits) {
  Shape_2d shape{{}, part_of};
  std::size_t vertex = 0;
  for (std::size_t j = 0; j < rings.size(); ++j) {
    shape.rings.emplace_back();
    for (const auto& p : rings[j]) {
      const Point_2d d{CGAL::to_double(p.x()), CGAL::to_double(p.y())};
      if (traits.compare_xy_2_object()(typename Traits::Point_2(d.x, d.y), p) != CGAL::EQUAL)
        throw Invalid_input(s, vertex,
                            "ring " + std::to_string(j) +
                                " has a coordinate that is not a double, and shapes of several rings need doubles");
      shape.rings.back().push_back(d);
      ++vertex;
    }
  }
  return shape;
}

}  // namespace internal

template <class Traits>
Hierarchy_rings validate_ring_shapes(const std::vector<std::vector<std::vector<typename Traits::Point_2>>>& shapes,
                                     const std::vector<std::size_t>& part_of, const Traits& traits) {
  if (shapes.empty()) throw Invalid_input(Invalid_input::npos, Invalid_input::npos, "no shapes given");
  Hierarchy_rings rings{{}, part_of};
  for (const auto& ring : shapes.front()) rings.sizes.push_back(ring.size());
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    if (shapes[s].size() != part_of.size())
      throw Invalid_input(
          s, Invalid_input::npos,
          "has " + std::to_string(shapes[s].size()) + " rings but the nesting names " + std::to_string(part_of.size()));
    for (std::size_t j = 0; j < part_of.size(); ++j)
      if (shapes[s][j].size() != rings.sizes[j])
        throw Invalid_input(s, Invalid_input::npos,
                            "ring " + std::to_string(j) + " has " + std::to_string(shapes[s][j].size()) +
                                " vertices but shape 0's has " + std::to_string(rings.sizes[j]) +
                                "; corresponding rings need the same count");
    const Shape_report report = check_valid(internal::shape_of_doubles(s, shapes[s], part_of, traits));
    if (!report) throw Invalid_input(s, Invalid_input::npos, report.reason);
  }
  return rings;
}

template <class Traits>
Compatible_hierarchy_2<Traits>::Compatible_hierarchy_2(std::vector<Polygon> shapes,
                                                       const Compatible_hierarchy_options& options,
                                                       const Traits& traits)
    : traits_(traits) {
  validate_shapes(shapes, traits_);
  const std::size_t n = shapes.front().size();
  build(std::move(shapes), Hierarchy_rings::one_ring(n), options);
}

template <class Traits>
Compatible_hierarchy_2<Traits>::Compatible_hierarchy_2(const std::vector<std::vector<Polygon>>& shapes,
                                                       const std::vector<std::size_t>& part_of,
                                                       const Compatible_hierarchy_options& options,
                                                       const Traits& traits)
    : traits_(traits) {
  Hierarchy_rings rings = validate_ring_shapes(shapes, part_of, traits_);
  std::vector<Polygon> joined(shapes.size());
  for (std::size_t s = 0; s < shapes.size(); ++s)
    for (const Polygon& ring : shapes[s]) joined[s].insert(joined[s].end(), ring.begin(), ring.end());
  build(std::move(joined), std::move(rings), options);
}

// d_max is the largest turning distance of corresponding rings: the size
// restriction's N (1 + d_max) then allows for the least alike of them.
template <class Traits>
void Compatible_hierarchy_2<Traits>::build(std::vector<Polygon> shapes, Hierarchy_rings rings,
                                           const Compatible_hierarchy_options& options) {
  Compatible_hierarchy_options effective = options;
  if (effective.size_restriction && !effective.d_max) {
    double d_max = 0.0;
    for (std::size_t j = 0; j < rings.count(); ++j) {
      const std::size_t first = rings.first_vertex(j);
      std::vector<Polygon_2d> copies(shapes.size());
      for (std::size_t s = 0; s < shapes.size(); ++s)
        for (std::size_t i = first; i < first + rings.sizes[j]; ++i)
          copies[s].push_back({CGAL::to_double(shapes[s][i].x()), CGAL::to_double(shapes[s][i].y())});
      d_max = std::max(d_max, largest_turning_distance(copies, effective.d_max_resample_size, effective.threads));
    }
    effective.d_max = d_max;
  }
  internal::Hierarchy_builder<Traits> builder(std::move(shapes), rings, effective, traits_);
  builder.run();
  topology_ = derive_topology(std::move(rings), builder.take_events());
  points_ = builder.take_points();
  statistics_ = builder.statistics();
}

}  // namespace polyblend

#endif
