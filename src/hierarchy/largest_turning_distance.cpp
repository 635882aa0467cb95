#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/limits.h>
#include <polyblend/base/numbers.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <string>
#include <thread>
#include <utility>
#include <vector>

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

// Calls work(w) for w = 0 .. workers - 1, w = 0 on the calling thread.
template <class Work>
void run_on_threads(std::size_t workers, const Work& work) {
  std::vector<std::future<void>> others;
  for (std::size_t w = 1; w < workers; ++w) others.push_back(std::async(std::launch::async, work, w));
  work(0);
  for (std::future<void>& f : others) f.get();
}

// The copy the distance is computed on: the shape when it has at most
// `size` vertices, else its resampling to `size`, 2 size or 4 size vertices,
// the first that still turns once, or the shape itself if it has no more
// than 4 size. Beyond that the cost would be quadratic in a huge count, so
// the shape is refused (d_max can be given instead).
Polygon_2d measured_copy(const Polygon_2d& shape, std::size_t index, std::size_t size) {
  if (shape.size() <= size) return shape;
  for (std::size_t finer = size; finer < shape.size() && finer <= 4 * size; finer *= 2) {
    Polygon_2d copy = resample_by_arc_length(shape, finer);
    if (turns_once(copy)) return copy;
  }
  if (shape.size() <= 4 * size) return shape;
  throw Invalid_input(index, Invalid_input::npos,
                      "computing d_max: resampled to " + std::to_string(size) + " to " + std::to_string(4 * size) +
                          " points by arc length, the outline folds back on itself, and measuring its " +
                          std::to_string(shape.size()) +
                          " vertices would take hours; give d_max (--dmax), or resample the shapes first");
}

// The largest distance from shape `from` to each of `copies`, its pairs
// shared among `workers` threads (the calling one included); the index of
// the farthest shape too.
std::pair<double, std::size_t> farthest_from(const std::vector<Polygon_2d>& copies, std::size_t from,
                                             std::size_t workers) {
  std::vector<double> distance(copies.size(), 0.0);
  const auto measure_every = [&](std::size_t first) {
    for (std::size_t k = first; k < copies.size(); k += workers)
      // In the order of the pairs of the exact rule: the distance is symmetric, its rounding is not.
      if (k != from) distance[k] = turning_function_distance(copies[std::min(from, k)], copies[std::max(from, k)]);
  };
  run_on_threads(workers, measure_every);
  const std::size_t far =
      static_cast<std::size_t>(std::max_element(distance.begin(), distance.end()) - distance.begin());
  return {distance[far], far};
}

}  // namespace

// Every pair up to `exact_d_max_shapes` shapes; beyond, two sweeps, each
// linear in the shape count: the farthest shape a from shape 0, then the
// largest distance from a. The turning distance is a metric (Arkin et al.
// 1991), so for any pair (b, c), d(b, c) <= d(b, a) + d(a, c) <= 2 max_x d(a, x)
// (the triangle inequality through a): the sweeps give at least half of the
// largest distance, and never more than it.
double largest_turning_distance(const std::vector<Polygon_2d>& shapes, std::size_t resample_size, std::size_t threads) {
  std::vector<Polygon_2d> copies;
  for (std::size_t s = 0; s < shapes.size(); ++s) copies.push_back(measured_copy(shapes[s], s, resample_size));
  const std::size_t allowed = threads > 0 ? threads : std::thread::hardware_concurrency();
  if (copies.size() > exact_d_max_shapes) {
    const std::size_t workers = std::max<std::size_t>(1, std::min(allowed, copies.size()));
    return farthest_from(copies, farthest_from(copies, 0, workers).second, workers).first;
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < copies.size(); ++a)
    for (std::size_t b = a + 1; b < copies.size(); ++b) pairs.push_back({a, b});
  const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(allowed, pairs.size()));
  std::vector<double> largest(workers, 0.0);
  run_on_threads(workers, [&](std::size_t first) {
    for (std::size_t k = first; k < pairs.size(); k += workers)
      largest[first] =
          std::max(largest[first], turning_function_distance(copies[pairs[k].first], copies[pairs[k].second]));
  });
  return *std::max_element(largest.begin(), largest.end());
}

}  // namespace polyblend
