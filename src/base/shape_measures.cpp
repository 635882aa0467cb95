#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/shape_measures.h>

#include <algorithm>
#include <string>

namespace polyblend {

double signed_area(const Polygon_2d& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Point_2d &a = polygon[i], &b = polygon[(i + 1) % n];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

double absolute_turning(const Polygon_2d& polygon) {
  double total = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Point_2d &a = polygon[(i + n - 1) % n], &b = polygon[i], &c = polygon[(i + 1) % n];
    const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
    total += std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
  }
  return total;
}

double bounding_box_diagonal(const Polygon_2d& polygon) {
  if (polygon.empty()) return 0.0;
  Point_2d low = polygon.front(), high = polygon.front();
  for (const Point_2d& p : polygon) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y)};
  }
  return std::hypot(high.x - low.x, high.y - low.y);
}

Rigid_motion rigid_fit(const Polygon_2d& from, const Polygon_2d& to) {
  if (from.empty() || from.size() != to.size())
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "a rigid fit needs two point sequences of the same positive length, not " +
                            std::to_string(from.size()) + " and " + std::to_string(to.size()));
  return rigid_fit(
      from.size(), [&](std::size_t i) { return from[i]; }, [&](std::size_t i) { return to[i]; });
}

}  // namespace polyblend
