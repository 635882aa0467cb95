#include <polyblend/base/numbers.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <thread>
#include <utility>

namespace polyblend {

namespace {

// The turning function assumes a total turn of +-2 pi; a resampled copy of a
// wiggly outline can cross itself or fold back (a turn of nearly pi whose
// sign is a matter of rounding), and then its turning function says nothing
// about the shape.
bool turns_once(const Polygon_2d& p) {
  double total = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const Point_2d &a = p[(i + n - 1) % n], &b = p[i], &c = p[(i + 1) % n];
    const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
    total += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  }
  return std::abs(std::abs(total) - 2 * pi) < 1e-6;
}

// The copy the distance is computed on: the shape, or its resampling when
// the shape is larger than `size` and the resampling still turns once.
Polygon_2d measured_copy(const Polygon_2d& shape, std::size_t size) {
  if (shape.size() <= size) return shape;
  Polygon_2d copy = resample_by_arc_length(shape, size);
  return turns_once(copy) ? copy : shape;
}

}  // namespace

// The pairs are independent and each takes O(m n log(m n)): they are shared
// among the threads. The maximum does not depend on the order.
double largest_turning_distance(const std::vector<Polygon_2d>& shapes, std::size_t resample_size, std::size_t threads) {
  std::vector<Polygon_2d> copies;
  for (const Polygon_2d& shape : shapes) copies.push_back(measured_copy(shape, resample_size));
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < copies.size(); ++a)
    for (std::size_t b = a + 1; b < copies.size(); ++b) pairs.push_back({a, b});
  const std::size_t allowed = threads > 0 ? threads : std::thread::hardware_concurrency();
  const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(allowed, pairs.size()));
  const auto largest_of_every = [&](std::size_t first) {
    double largest = 0.0;
    for (std::size_t k = first; k < pairs.size(); k += workers)
      largest = std::max(largest, turning_function_distance(copies[pairs[k].first], copies[pairs[k].second]));
    return largest;
  };
  std::vector<std::future<double>> others;
  for (std::size_t w = 1; w < workers; ++w) others.push_back(std::async(std::launch::async, largest_of_every, w));
  double largest = largest_of_every(0);
  for (std::future<double>& f : others) largest = std::max(largest, f.get());
  return largest;
}

}  // namespace polyblend
