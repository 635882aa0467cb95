/// \file
/// Measures of polygons in doubles: area, turning, and the least-squares
/// rigid motion between two point sequences. The blend puts its output in
/// place with `rigid_fit`; `polyblend eval` (doc/quality.md) measures blends
/// with all three. No CGAL.
#ifndef POLYBLEND_SHAPE_MEASURES_H
#define POLYBLEND_SHAPE_MEASURES_H

#include <polyblend/base/Point_2d.h>

#include <cmath>
#include <cstddef>

namespace polyblend {

/// The signed area of `polygon`: positive when counterclockwise.
double signed_area(const Polygon_2d& polygon);

/// The total absolute turning of `polygon`: the sum over its vertices of the
/// absolute exterior angle, 2 pi for a convex polygon, more the more it
/// wiggles. Repeated vertices turn by 0.
double absolute_turning(const Polygon_2d& polygon);

/// The length of the diagonal of the bounding box of `polygon`.
double bounding_box_diagonal(const Polygon_2d& polygon);

/// A rotation about `from` followed by the translation of `from` to `to`.
struct Rigid_motion {
  double cos = 1.0;  ///< the cosine of the rotation angle
  double sin = 0.0;  ///< the sine of the rotation angle
  Point_2d from;     ///< the centre of the rotation
  Point_2d to;       ///< where the centre goes
  /// The rotation angle in (-pi, pi].
  double angle() const { return std::atan2(sin, cos); }
  /// The image of `p`.
  Point_2d operator()(const Point_2d& p) const {
    const double x = p.x - from.x, y = p.y - from.y;
    return {cos * x - sin * y + to.x, sin * x + cos * y + to.y};
  }
};

/// The rigid motion (rotation and translation, no scaling, no reflection)
/// that brings the points `from(i)` closest to the points `to(i)`, i <
/// `count` > 0, in least squares: centroid onto centroid, turned by
/// atan2(sum of cross products, sum of dot products) of the centred points
/// (2D Procrustes). When that angle is undefined (either set is a single
/// point), there is no rotation.
template <class From, class To>
Rigid_motion rigid_fit(std::size_t count, const From& from, const To& to) {
  Rigid_motion m;
  for (std::size_t i = 0; i < count; ++i) {
    const Point_2d p = from(i), q = to(i);
    m.from.x += p.x, m.from.y += p.y, m.to.x += q.x, m.to.y += q.y;
  }
  const double inverse = 1.0 / static_cast<double>(count);
  m.from = {m.from.x * inverse, m.from.y * inverse};
  m.to = {m.to.x * inverse, m.to.y * inverse};
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const Point_2d p = from(i), q = to(i);
    const double px = p.x - m.from.x, py = p.y - m.from.y, qx = q.x - m.to.x, qy = q.y - m.to.y;
    dot += px * qx + py * qy;
    cross += px * qy - py * qx;
  }
  const double angle = std::atan2(cross, dot);
  m.cos = std::cos(angle);
  m.sin = std::sin(angle);
  return m;
}

/// `rigid_fit` of the vertices of `from` onto those of `to`, which must have
/// as many, at least one.
Rigid_motion rigid_fit(const Polygon_2d& from, const Polygon_2d& to);

}  // namespace polyblend

#endif
