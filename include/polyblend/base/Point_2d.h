/// \file
/// The plain double point of the numeric world (no CGAL).
#ifndef POLYBLEND_POINT_2D_H
#define POLYBLEND_POINT_2D_H

#include <vector>

namespace polyblend {

/// A point with double coordinates. The numeric stage (blending, pictures,
/// file output) works on these; the exact stage works on kernel points.
struct Point_2d {
  double x = 0.0;  ///< the x coordinate
  double y = 0.0;  ///< the y coordinate
  /// Equal coordinates, compared exactly (no tolerance).
  friend bool operator==(const Point_2d& a, const Point_2d& b) { return a.x == b.x && a.y == b.y; }
  /// Some coordinate differs.
  friend bool operator!=(const Point_2d& a, const Point_2d& b) { return !(a == b); }
};

/// A polygon as its vertex sequence, without a closing duplicate.
using Polygon_2d = std::vector<Point_2d>;

}  // namespace polyblend

#endif
