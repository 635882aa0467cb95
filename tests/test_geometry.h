// Small double-precision geometry helpers shared by the blending tests.
#ifndef POLYBLEND_TEST_GEOMETRY_H
#define POLYBLEND_TEST_GEOMETRY_H

#include <polyblend/base/Point_2d.h>
#include <polyblend/base/shape_measures.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace polyblend_test {

using polyblend::Point_2d;
using polyblend::Polygon_2d;

inline double distance(const Point_2d& a, const Point_2d& b) { return std::hypot(a.x - b.x, a.y - b.y); }

inline Point_2d rotated(const Point_2d& p, const Point_2d& centre, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), x = p.x - centre.x, y = p.y - centre.y;
  return {centre.x + c * x - s * y, centre.y + s * x + c * y};
}

using polyblend::signed_area;

inline Point_2d centroid(const Polygon_2d& polygon) {
  Point_2d c;
  for (const Point_2d& p : polygon) {
    c.x += p.x / polygon.size();
    c.y += p.y / polygon.size();
  }
  return c;
}

/// The largest distance of corresponding vertices (the polygons must have equal sizes).
inline double max_distance(const Polygon_2d& a, const Polygon_2d& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::max(d, distance(a[i], b[i]));
  return d;
}

/// The largest distance of corresponding vertices once the vertex centroids coincide.
inline double distance_up_to_translation(const Polygon_2d& a, const Polygon_2d& b) {
  EXPECT_EQ(a.size(), b.size());
  const Point_2d ca = centroid(a), cb = centroid(b);
  double d = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    d = std::max(d, distance({a[i].x - ca.x, a[i].y - ca.y}, {b[i].x - cb.x, b[i].y - cb.y}));
  return d;
}

}  // namespace polyblend_test

#endif
