// polyblend internal: definitions of Compatible_hierarchy_2's templates.
#ifndef POLYBLEND_INTERNAL_COMPATIBLE_HIERARCHY_2_IMPL_H
#define POLYBLEND_INTERNAL_COMPATIBLE_HIERARCHY_2_IMPL_H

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

template <class Traits>
Compatible_hierarchy_2<Traits>::Compatible_hierarchy_2(std::vector<Polygon> shapes,
                                                       const Compatible_hierarchy_options& options,
                                                       const Traits& traits)
    : traits_(traits) {
  validate_shapes(shapes, traits_);
  const std::size_t n = shapes.front().size();
  Compatible_hierarchy_options effective = options;
  if (effective.size_restriction && !effective.d_max) {
    std::vector<Polygon_2d> copies(shapes.size());
    for (std::size_t s = 0; s < shapes.size(); ++s)
      for (const Point_2& p : shapes[s]) copies[s].push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
    effective.d_max = largest_turning_distance(copies, effective.d_max_resample_size, effective.threads);
  }
  internal::Hierarchy_builder<Traits> builder(std::move(shapes), effective, traits_);
  builder.run();
  topology_ = derive_topology(n, builder.take_events());
  points_ = builder.take_points();
  statistics_ = builder.statistics();
}

}  // namespace polyblend

#endif
