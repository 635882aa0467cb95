#include <polyblend/resample.h>

#include <cmath>
#include <vector>

namespace polyblend {

Polygon_2d resample_by_arc_length(const Polygon_2d& polygon, std::size_t n) {
  const std::size_t m = polygon.size();
  std::vector<double> length(m);
  double perimeter = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Point_2d &p = polygon[i], &q = polygon[(i + 1) % m];
    perimeter += (length[i] = std::hypot(q.x - p.x, q.y - p.y));
  }
  Polygon_2d out;
  out.reserve(n);
  std::size_t edge = 0;
  double walked = 0;  // arc length at the start of `edge`
  for (std::size_t k = 0; k < n; ++k) {
    const double target = perimeter * static_cast<double>(k) / static_cast<double>(n);
    while (edge + 1 < m && walked + length[edge] <= target) walked += length[edge++];
    const Point_2d &p = polygon[edge], &q = polygon[(edge + 1) % m];
    const double t = length[edge] > 0 ? (target - walked) / length[edge] : 0.0;
    out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
  }
  return out;
}

}  // namespace polyblend
