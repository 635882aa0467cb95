// Where users wait beyond the construction itself: d_max, the construction
// with d_max given, the exact verification, and the whole path of
// `polyblend hierarchy` (read the files, validate, construct, write JSON).
// Registered per corpus set in bench_main.cpp.
#include <polyblend/handover.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/shape_file.h>

#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <vector>

namespace polyblend {
namespace bench {

namespace {

using Points = std::vector<Epick_hierarchy_traits::Point_2>;

std::vector<Points> kernel_points(const std::vector<Polygon_2d>& shapes) {
  std::vector<Points> out;
  for (const Polygon_2d& shape : shapes) {
    out.emplace_back();
    for (const Point_2d& p : shape) out.back().emplace_back(p.x, p.y);
  }
  return out;
}

}  // namespace

void d_max(benchmark::State& state, const std::vector<std::string>& files) {
  const std::vector<Polygon_2d> shapes = read_shape_files(files);
  const Compatible_hierarchy_options defaults;
  for (auto _ : state) benchmark::DoNotOptimize(largest_turning_distance(shapes, defaults.d_max_resample_size));
}

void construct_given_d_max(benchmark::State& state, const std::vector<std::string>& files) {
  const std::vector<Polygon_2d> outlines = read_shape_files(files);
  const std::vector<Points> shapes = kernel_points(outlines);
  Compatible_hierarchy_options options;
  options.d_max = largest_turning_distance(outlines, options.d_max_resample_size);
  for (auto _ : state) {
    const Compatible_hierarchy_2<> h(shapes, options);
    benchmark::DoNotOptimize(h.topology().triangles().data());
  }
}

void verify(benchmark::State& state, const std::vector<std::string>& files) {
  const Compatible_hierarchy_2<> h(kernel_points(read_shape_files(files)));
  for (auto _ : state) benchmark::DoNotOptimize(verify_hierarchy(h).valid);
}

void cli_hierarchy(benchmark::State& state, const std::vector<std::string>& files) {
  for (auto _ : state) {
    const Compatible_hierarchy_2<> h(kernel_points(read_shape_files(files)));
    std::ostringstream json;
    write_hierarchy_json(json, to_document(h));
    benchmark::DoNotOptimize(json.str().size());
  }
}

}  // namespace bench
}  // namespace polyblend
