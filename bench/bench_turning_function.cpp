// The turning-function distance between two star-shaped polygons of N
// vertices each: N^2 critical shifts; between two coastlines resampled to N
// vertices, against the full sweep over every critical shift in the same
// run; and d_max of a set of stars against the shape count, in units of
// that pair (its first benchmark).
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/poly.h>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

// A star-shaped polygon with increasing angles and random radii, the same on
// every platform (std::mt19937 is fully specified, the scaling is explicit).
polyblend::Polygon_2d bench_star_polygon(std::size_t n, std::uint32_t seed) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  std::mt19937 random(seed);
  auto uniform = [&random] { return static_cast<double>(random()) / 4294967296.0; };
  polyblend::Polygon_2d polygon;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = (static_cast<double>(k) + 0.9 * uniform()) * two_pi / static_cast<double>(n);
    const double radius = 0.3 + 0.7 * uniform();
    polygon.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return polygon;
}

void BM_turning_distance(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const polyblend::Polygon_2d P = bench_star_polygon(n, 1);
  const polyblend::Polygon_2d Q = bench_star_polygon(n, 2);
  for (auto _ : state) benchmark::DoNotOptimize(polyblend::turning_function_distance(P, Q));
  state.counters["shifts/s"] =
      benchmark::Counter(static_cast<double>(n * n), benchmark::Counter::kIsIterationInvariantRate);
}

// Canada and Greenland (the 20,000-vertex corpus set) resampled to N
// vertices by arc length: real outlines, whose turns a grid of shifts bounds
// well.
std::array<polyblend::Polygon_2d, 2> coastlines(std::size_t n) {
  const std::string set = POLYBLEND_BENCH_DATA_DIR "/sets/geo-canada-usa-greenland-n20000/";
  return {polyblend::resample_by_arc_length(polyblend::read_poly(set + "geo-canada.poly"), n),
          polyblend::resample_by_arc_length(polyblend::read_poly(set + "geo-greenland.poly"), n)};
}

void BM_turning_distance_coastlines(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const auto shapes = coastlines(n);
  for (auto _ : state) benchmark::DoNotOptimize(polyblend::turning_function_distance(shapes[0], shapes[1]));
  state.counters["shifts/s"] =
      benchmark::Counter(static_cast<double>(n * n), benchmark::Counter::kIsIterationInvariantRate);
}

// The baseline: the same pairs swept over all N^2 critical shifts.
void BM_turning_distance_coastlines_full_sweep(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const auto shapes = coastlines(n);
  for (auto _ : state)
    benchmark::DoNotOptimize(polyblend::testing::turning_function_distance_full_sweep(shapes[0], shapes[1]));
  state.counters["shifts/s"] =
      benchmark::Counter(static_cast<double>(n * n), benchmark::Counter::kIsIterationInvariantRate);
}

// Counters of a d_max search: the pairs measured of all pairs, and 1 if the
// bounds ruled out every other pair (the value is then the largest distance).
void count_search(benchmark::State& state, const std::vector<polyblend::Polygon_2d>& shapes) {
  const auto search = polyblend::largest_turning_distance_details(shapes, 4000, 1);
  const double count = static_cast<double>(shapes.size());
  state.counters["shapes"] = count;
  state.counters["measured"] = static_cast<double>(search.measured);
  state.counters["pairs"] = count * (count - 1) / 2;
  state.counters["exact"] = search.exact ? 1.0 : 0.0;
}

// d_max of `count` unrelated stars of 250 vertices on one thread: their
// distances are all alike, so the bounds rule out few pairs and the budget
// decides what is measured.
void BM_d_max(benchmark::State& state) {
  const std::size_t count = static_cast<std::size_t>(state.range(0));
  std::vector<polyblend::Polygon_2d> shapes;
  for (std::size_t s = 0; s < count; ++s) shapes.push_back(bench_star_polygon(250, static_cast<std::uint32_t>(s + 1)));
  for (auto _ : state) benchmark::DoNotOptimize(polyblend::largest_turning_distance(shapes, 4000, 1));
  count_search(state, shapes);
}

// d_max of `count` variations of four stars of 250 vertices (every radius
// moved by up to 2%), as a morph through a family of outlines has them.
void BM_d_max_family(benchmark::State& state) {
  const std::size_t count = static_cast<std::size_t>(state.range(0));
  std::mt19937 random(7);
  std::vector<polyblend::Polygon_2d> shapes;
  for (std::size_t s = 0; s < count; ++s) {
    polyblend::Polygon_2d shape = bench_star_polygon(250, static_cast<std::uint32_t>(s % 4 + 1));
    for (polyblend::Point_2d& p : shape) {
      const double scale = 1.0 + 0.02 * (static_cast<double>(random()) / 4294967296.0 - 0.5);
      p = {p.x * scale, p.y * scale};
    }
    shapes.push_back(shape);
  }
  for (auto _ : state) benchmark::DoNotOptimize(polyblend::largest_turning_distance(shapes, 4000, 1));
  count_search(state, shapes);
}

}  // namespace

BENCHMARK(BM_d_max)->Arg(4)->Arg(16)->Arg(17)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_d_max_family)->Arg(16)->Arg(64)->Arg(160)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_turning_distance)->Arg(250)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_turning_distance_coastlines)->Arg(1000)->Arg(4000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_turning_distance_coastlines_full_sweep)
    ->Arg(1000)
    ->Arg(4000)
    ->Arg(20000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
