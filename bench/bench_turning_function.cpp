// The turning-function distance between two star-shaped polygons of N
// vertices each: N^2 critical shifts; and d_max of a set of them against
// the shape count, in units of that pair (its first benchmark).
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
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

// d_max of `count` stars of 250 vertices on one thread: every pair up to
// exact_d_max_shapes shapes, then two sweeps of count - 1 distances each.
void BM_d_max(benchmark::State& state) {
  const std::size_t count = static_cast<std::size_t>(state.range(0));
  std::vector<polyblend::Polygon_2d> shapes;
  for (std::size_t s = 0; s < count; ++s) shapes.push_back(bench_star_polygon(250, static_cast<std::uint32_t>(s + 1)));
  for (auto _ : state) benchmark::DoNotOptimize(polyblend::largest_turning_distance(shapes, 4000, 1));
  state.counters["shapes"] = static_cast<double>(count);
}

}  // namespace

BENCHMARK(BM_d_max)->Arg(4)->Arg(16)->Arg(17)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_turning_distance)->Arg(250)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
