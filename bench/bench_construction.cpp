// Construction benchmarks on outlines of one corpus set (Italy, Greece and
// Japan, resampled by arc length to N): simultaneous removal down to the root triangle against CGAL's
// own polyline simplifier, and the growth of a 3-shape construction with N.
#include <polyblend/correspondence/resample.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/poly.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Points = std::vector<Epick::Point_2>;

const std::string countries = POLYBLEND_BENCH_DATA_DIR "/sets/geo-italy-greece-japan-n2000/";

Points to_points(const polyblend::Polygon_2d& polygon) {
  Points out;
  for (const polyblend::Point_2d& p : polygon) out.emplace_back(p.x, p.y);
  return out;
}

// The three countries as corresponding outlines of N vertices, made once per N.
const std::vector<Points>& country_set(std::size_t n) {
  static std::map<std::size_t, std::vector<Points>> cache;
  std::vector<Points>& set = cache[n];
  if (set.empty()) {
    std::vector<polyblend::Polygon_2d> outlines;
    for (const char* name : {"geo-greece.poly", "geo-italy.poly", "geo-japan.poly"})
      outlines.push_back(polyblend::read_poly(countries + name));
    for (const polyblend::Polygon_2d& outline : polyblend::corresponding_outlines(outlines, n))
      set.push_back(to_points(outline));
  }
  return set;
}

void BM_reduce_polygon_polyblend(benchmark::State& state) {
  const std::vector<Points> one = {country_set(static_cast<std::size_t>(state.range(0)))[0]};
  polyblend::Compatible_hierarchy_options options;
  options.size_restriction = false;
  for (auto _ : state) {
    polyblend::Compatible_hierarchy_2<> h(one, options);
    benchmark::DoNotOptimize(h.topology().triangles().data());
  }
}

void BM_reduce_polygon_cgal(benchmark::State& state) {
  namespace PS = CGAL::Polyline_simplification_2;
  const Points& outline = country_set(static_cast<std::size_t>(state.range(0)))[0];
  const CGAL::Polygon_2<Epick> polygon(outline.begin(), outline.end());
  for (auto _ : state) {
    const CGAL::Polygon_2<Epick> simplified =
        PS::simplify(polygon, PS::Squared_distance_cost(), PS::Stop_below_count_threshold(3));
    benchmark::DoNotOptimize(simplified.size());
  }
}

// The three-country construction at the state's N with `options`.
void time_construction(benchmark::State& state, const std::vector<Points>& shapes,
                       const polyblend::Compatible_hierarchy_options& options) {
  for (auto _ : state) {
    polyblend::Compatible_hierarchy_2<> h(shapes, options);
    benchmark::DoNotOptimize(h.topology().triangles().data());
  }
  state.counters["vertices"] = static_cast<double>(shapes.front().size());
}

// The construction with the size restriction, its d_max computed once
// beforehand: d_max is measured on copies of at most 4000 points
// (d_max_resample_size), a cost that stops growing with N and would hide
// the construction's own growth.
void BM_construct_scaling(benchmark::State& state) {
  const std::vector<Points>& shapes = country_set(static_cast<std::size_t>(state.range(0)));
  std::vector<polyblend::Polygon_2d> outlines;
  for (const Points& shape : shapes) {
    outlines.emplace_back();
    for (const auto& p : shape) outlines.back().push_back({p.x(), p.y()});
  }
  polyblend::Compatible_hierarchy_options options;
  options.d_max = polyblend::largest_turning_distance(outlines, options.d_max_resample_size);
  time_construction(state, shapes, options);
}

// The same construction as a user runs it: d_max computed inside, on the
// resampled copies of d_max_resample_size points.
void BM_construct_scaling_with_dmax(benchmark::State& state) {
  time_construction(state, country_set(static_cast<std::size_t>(state.range(0))), {});
}

// N from 2,000 to 100,000, once per repetition: a 100,000-vertex
// construction takes seconds.
void scaling_sizes(benchmark::internal::Benchmark* b) {
  for (int n : {2000, 5000, 20000, 50000, 100000}) b->Arg(n);
  b->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
}

}  // namespace

BENCHMARK(BM_reduce_polygon_polyblend)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_reduce_polygon_cgal)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_construct_scaling)->Apply(scaling_sizes);
BENCHMARK(BM_construct_scaling_with_dmax)->Apply(scaling_sizes);
