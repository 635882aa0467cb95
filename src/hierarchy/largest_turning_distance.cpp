#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/limits.h>
#include <polyblend/base/numbers.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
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

// The distances of every copy from one pivot, and the shift of each copy
// against it (Turning_distance_result::shift, with the copy as P).
struct Pivot_row {
  std::vector<double> distance, shift;
};

// The row of `pivot`, whose distances from the earlier pivots their rows
// already hold (the same pair in the same order, so the same value).
Pivot_row row_from(const std::vector<Polygon_2d>& copies, std::size_t pivot, const std::vector<std::size_t>& pivots,
                   const std::vector<Pivot_row>& rows, std::size_t workers) {
  Pivot_row row{std::vector<double>(copies.size(), 0.0), std::vector<double>(copies.size(), 0.0)};
  std::vector<unsigned char> known(copies.size(), 0);
  known[pivot] = 1;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::size_t earlier = pivots[r];
    known[earlier] = 1;
    row.distance[earlier] = rows[r].distance[pivot];
    // Moving P's start by t against Q is moving Q's by 1 - t against P.
    row.shift[earlier] = rows[r].shift[pivot] > 0 ? 1.0 - rows[r].shift[pivot] : 0.0;
  }
  if (std::find(known.begin(), known.end(), 0) == known.end()) return row;
  run_on_threads(workers, [&](std::size_t first) {
    for (std::size_t k = first; k < copies.size(); k += workers) {
      if (known[k]) continue;
      // In the order of the pairs of every other distance: the distance is symmetric, its rounding is not.
      const Turning_distance_result r =
          turning_function_distance_details(copies[std::min(k, pivot)], copies[std::max(k, pivot)]);
      row.distance[k] = r.distance;
      row.shift[k] = k < pivot ? r.shift : (r.shift > 0 ? 1.0 - r.shift : 0.0);
    }
  });
  return row;
}

// Whether a pair whose distance is at most `bound` can beat `best` by more
// than the rounding of the distances and the bounds: a billionth, and 1e-12
// for distances near 0 (similar copies are about 1e-8 apart).
bool may_exceed(double bound, double best) { return bound > best * (1 + 1e-9) + 1e-12; }

struct Candidate {
  double bound;
  std::size_t a, b;
};

// The pairs that no pivot row holds and whose triangle bound (the smallest
// over the pivots) may beat `best`, by that bound, the largest first (ties
// in pair order).
std::vector<Candidate> candidates(std::size_t count, const std::vector<std::size_t>& pivots,
                                  const std::vector<Pivot_row>& rows, double best) {
  std::vector<unsigned char> is_pivot(count, 0);
  for (std::size_t p : pivots) is_pivot[p] = 1;
  std::vector<Candidate> out;
  for (std::size_t a = 0; a < count; ++a)
    for (std::size_t b = a + 1; b < count; ++b) {
      if (is_pivot[a] || is_pivot[b]) continue;
      double bound = std::numeric_limits<double>::infinity();
      for (const Pivot_row& row : rows) bound = std::min(bound, row.distance[a] + row.distance[b]);
      if (may_exceed(bound, best)) out.push_back({bound, a, b});
    }
  std::sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) {
    return x.bound != y.bound ? x.bound > y.bound : std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
  });
  return out;
}

// A second upper bound on d(a, b), at about a hundredth of its cost: the
// objective at the shift that the pivots compose (a aligned to a pivot,
// the pivot to b), the smallest over the pivots, which is at least the
// minimum over all shifts.
double composed_shift_bound(const std::vector<Turning_function>& functions, const std::vector<Pivot_row>& rows,
                            std::size_t a, std::size_t b) {
  double bound = std::numeric_limits<double>::infinity();
  for (const Pivot_row& row : rows) {
    double shift = row.shift[a] - row.shift[b];
    if (shift < 0) shift += 1.0;
    if (shift >= 1.0) shift = 0.0;
    bound = std::min(bound, turning_function_distance_at(functions[a], functions[b], shift));
  }
  return bound;
}

// Takes the candidates in batches of 16, largest triangle bound first: their
// composed-shift bounds, then the distances of those whose bounds may still
// beat the largest distance found, until none can or a budget is spent
// (max(120, shapes) pairs measured, 32 times as many bounded); adds to
// `search` what it measured and whether the rest is ruled out.
void measure_candidates(const std::vector<Polygon_2d>& copies, const std::vector<Pivot_row>& rows,
                        const std::vector<Candidate>& left, std::size_t workers,
                        Largest_turning_distance_details& search) {
  const std::size_t budget = std::max(exact_d_max_shapes * (exact_d_max_shapes - 1) / 2, copies.size());
  const std::size_t bound_budget = 32 * budget;
  constexpr std::size_t batch = 16;
  if (left.empty()) return;
  std::vector<Turning_function> functions(copies.size());
  run_on_threads(workers, [&](std::size_t first) {
    for (std::size_t k = first; k < functions.size(); k += workers) functions[k] = turning_function(copies[k]);
  });
  std::vector<double> bound(batch), distance(batch);
  std::vector<std::size_t> open;
  std::size_t next = 0, bounded = 0, measured = 0;
  for (; next < left.size() && may_exceed(left[next].bound, search.d_max); next += batch) {
    const std::size_t size = std::min(batch, left.size() - next);
    if (bounded + size > bound_budget) break;
    bounded += size;
    const std::size_t lanes = std::min(workers, size);
    run_on_threads(lanes, [&](std::size_t first) {
      for (std::size_t i = first; i < size; i += lanes)
        bound[i] = composed_shift_bound(functions, rows, left[next + i].a, left[next + i].b);
    });
    open.clear();
    for (std::size_t i = 0; i < size; ++i)
      if (may_exceed(bound[i], search.d_max)) open.push_back(next + i);
    if (measured + open.size() > budget) break;
    measured += open.size();
    const std::size_t open_lanes = std::max<std::size_t>(1, std::min(workers, open.size()));
    run_on_threads(open_lanes, [&](std::size_t first) {
      for (std::size_t i = first; i < open.size(); i += open_lanes)
        distance[i] = turning_function_distance(copies[left[open[i]].a], copies[left[open[i]].b]);
    });
    for (std::size_t i = 0; i < open.size(); ++i) search.d_max = std::max(search.d_max, distance[i]);
  }
  search.measured += measured;
  search.exact = next >= left.size() || !may_exceed(left[next].bound, search.d_max);
}

// The largest distance of every pair, the pairs shared among `allowed`
// threads at most.
double largest_of_every_pair(const std::vector<Polygon_2d>& copies, std::size_t allowed) {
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

}  // namespace

// Every pair up to exact_d_max_shapes shapes, in one round of threads.
// Beyond, three pivot rows, then the pairs their triangle bounds leave, the
// largest bound first, in batches of a fixed size (so that what is measured
// does not depend on the thread count): each pair's composed-shift bound,
// then the distance of those whose bounds may still beat the largest
// distance found, until none can or a budget (of pairs measured, or
// bounded) is spent. The first two pivots are shape 0 and the shape farthest
// from it; the third the farthest from both. The turning distance is a
// metric (Arkin et al. 1991): without the budget the result is the largest
// distance of every pair; with it, still at least max_x d(p, x) >= half of
// it, p the second pivot, since d(b, c) <= d(b, p) + d(p, c) for every pair.
Largest_turning_distance_details largest_turning_distance_details(const std::vector<Polygon_2d>& shapes,
                                                                  std::size_t resample_size, std::size_t threads) {
  std::vector<Polygon_2d> copies;
  for (std::size_t s = 0; s < shapes.size(); ++s) copies.push_back(measured_copy(shapes[s], s, resample_size));
  Largest_turning_distance_details search;
  const std::size_t count = copies.size();
  if (count < 2) return search;
  const std::size_t allowed = threads > 0 ? threads : std::thread::hardware_concurrency();
  if (count <= exact_d_max_shapes) {
    search.d_max = largest_of_every_pair(copies, allowed);
    search.measured = count * (count - 1) / 2;
    return search;
  }
  const std::size_t workers = std::max<std::size_t>(1, std::min(allowed, count));
  std::vector<std::size_t> pivots;
  std::vector<Pivot_row> rows;
  const auto add_pivot = [&](std::size_t pivot) {
    rows.push_back(row_from(copies, pivot, pivots, rows, workers));
    pivots.push_back(pivot);
  };
  add_pivot(0);
  // The shape of the largest `from` that is no pivot yet, the first on a tie.
  const auto farthest = [&](std::vector<double> from) {
    for (std::size_t p : pivots) from[p] = -1.0;
    return static_cast<std::size_t>(std::max_element(from.begin(), from.end()) - from.begin());
  };
  add_pivot(farthest(rows[0].distance));
  std::vector<double> nearest(count);
  for (std::size_t k = 0; k < count; ++k) nearest[k] = std::min(rows[0].distance[k], rows[1].distance[k]);
  add_pivot(farthest(nearest));
  for (const Pivot_row& row : rows)
    search.d_max = std::max(search.d_max, *std::max_element(row.distance.begin(), row.distance.end()));
  search.measured = pivots.size() * (count - 1) - pivots.size() * (pivots.size() - 1) / 2;

  measure_candidates(copies, rows, candidates(count, pivots, rows, search.d_max), workers, search);
  return search;
}

double largest_turning_distance(const std::vector<Polygon_2d>& shapes, std::size_t resample_size, std::size_t threads) {
  return largest_turning_distance_details(shapes, resample_size, threads).d_max;
}

}  // namespace polyblend
