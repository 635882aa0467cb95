// polyblend_bench: the benchmark suite (doc/performance.md). Benchmarks on
// corpus sets are registered here, at run time, one per set.
#include <polyblend/correspondence/resample.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/shape_file.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace polyblend {
namespace bench {

void blend_frame(benchmark::State&, const Numeric_hierarchy&);
void blend_frame_paper(benchmark::State&, const Numeric_hierarchy&);
void blend_frame_relaxed(benchmark::State&, const Numeric_hierarchy&);
void linear_blend_frame(benchmark::State&, const Numeric_hierarchy&);
void morph_frame(benchmark::State&, const Numeric_hierarchy&);
void simple_blend_frame(benchmark::State&, const Numeric_hierarchy&, bool repair);
void repaired_blend_frame(benchmark::State&, const Numeric_hierarchy&);
std::vector<double> frame_needing_repair(const Numeric_hierarchy&);
void repair_needed_frame(benchmark::State&, const Numeric_hierarchy&, const std::vector<double>&);
void d_max(benchmark::State&, const std::vector<std::string>& files);
void construct_given_d_max(benchmark::State&, const std::vector<std::string>& files);
void verify(benchmark::State&, const std::vector<std::string>& files);
void cli_hierarchy(benchmark::State&, const std::vector<std::string>& files);

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Shapes = std::vector<std::vector<Epick::Point_2>>;

std::vector<std::string> set_files(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".poly") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

Shapes load_set(const std::vector<std::string>& files) {
  Shapes shapes;
  for (const std::string& file : files) {
    shapes.emplace_back();
    for (const Point_2d& p : read_poly(file)) shapes.back().emplace_back(p.x, p.y);
  }
  return shapes;
}

void construct(benchmark::State& state, const Shapes& shapes, bool size_restriction) {
  Compatible_hierarchy_options options;
  options.size_restriction = size_restriction;
  for (auto _ : state) {
    Compatible_hierarchy_2<> h(shapes, options);
    benchmark::DoNotOptimize(h.topology().triangles().data());
  }
  state.counters["vertices"] = static_cast<double>(shapes.front().size());
  state.counters["shapes"] = static_cast<double>(shapes.size());
}

void register_corpus_benchmarks() {
  static std::vector<std::unique_ptr<Numeric_hierarchy>> hierarchies;
  static std::vector<std::unique_ptr<Shapes>> inputs;
  static std::vector<std::unique_ptr<std::vector<std::string>>> file_lists;
  std::vector<std::filesystem::path> sets;
  for (const auto& entry : std::filesystem::directory_iterator(POLYBLEND_BENCH_DATA_DIR "/sets"))
    sets.push_back(entry.path());
  std::sort(sets.begin(), sets.end());
  for (const auto& dir : sets) {
    const std::string name = dir.filename().string();
    file_lists.push_back(std::make_unique<std::vector<std::string>>(set_files(dir)));
    const std::vector<std::string>& files = *file_lists.back();
    inputs.push_back(std::make_unique<Shapes>(load_set(files)));
    const Shapes& shapes = *inputs.back();
    hierarchies.push_back(
        std::make_unique<Numeric_hierarchy>(make_numeric_hierarchy(Compatible_hierarchy_2<>(shapes))));
    const Numeric_hierarchy& h = *hierarchies.back();
    // The paper's greedy schedule: the baseline of the default rounds.
    Compatible_hierarchy_options greedy;
    greedy.schedule = Removal_schedule::greedy;
    hierarchies.push_back(
        std::make_unique<Numeric_hierarchy>(make_numeric_hierarchy(Compatible_hierarchy_2<>(shapes, greedy))));
    const Numeric_hierarchy& greedy_h = *hierarchies.back();
    benchmark::RegisterBenchmark(("BM_construct/" + name).c_str(), construct, std::cref(shapes), true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_construct_plain/" + name).c_str(), construct, std::cref(shapes), false)
        ->Unit(benchmark::kMillisecond);
    // Where users wait beyond the construction (bench_pipeline.cpp).
    benchmark::RegisterBenchmark(("BM_dmax/" + name).c_str(), d_max, std::cref(files))->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_construct_given_dmax/" + name).c_str(), construct_given_d_max, std::cref(files))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_verify/" + name).c_str(), verify, std::cref(files))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_cli_hierarchy/" + name).c_str(), cli_hierarchy, std::cref(files))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_blend/" + name).c_str(), blend_frame, std::cref(h))
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_blend_paper/" + name).c_str(), blend_frame_paper, std::cref(h))
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_blend_relaxed/" + name).c_str(), blend_frame_relaxed, std::cref(h))
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_blend_greedy_hierarchy/" + name).c_str(), blend_frame, std::cref(greedy_h))
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_linear_blend/" + name).c_str(), linear_blend_frame, std::cref(h))
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_blend_simple_frames/" + name).c_str(), simple_blend_frame, std::cref(h), false)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_blend_repair_idle/" + name).c_str(), simple_blend_frame, std::cref(h), true)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_blend_repair_equal_weights/" + name).c_str(), repaired_blend_frame, std::cref(h))
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_morph_frame/" + name).c_str(), morph_frame, std::cref(h))
        ->Unit(benchmark::kMicrosecond);
    if (const std::vector<double> w = frame_needing_repair(h); !w.empty())
      benchmark::RegisterBenchmark(("BM_repair_needed/" + name).c_str(), repair_needed_frame, std::cref(h), w)
          ->Unit(benchmark::kMicrosecond);
  }
}

using Rings = std::vector<std::vector<std::vector<Epick::Point_2>>>;

void construct_rings(benchmark::State& state, const std::vector<Shape_2d>& shapes) {
  const Rings rings = kernel_rings<Epick_hierarchy_traits>(shapes);
  for (auto _ : state) {
    Compatible_hierarchy_2<> h(rings, shapes.front().part_of);
    benchmark::DoNotOptimize(h.topology().triangles().data());
  }
  state.counters["vertices"] = static_cast<double>(rings_of(shapes.front()).vertex_count());
  state.counters["rings"] = static_cast<double>(shapes.front().rings.size());
}

// Glyphs with holes and parts in four fonts (tests/data/glyph-rings),
// corresponded to 200 vertices: the construction (d_max included) and a
// frame, against the linear blend in the same run. B, whose construction
// stays blocked (doc/hierarchy.md, Rings), is left out.
void register_ring_benchmarks() {
  static std::vector<std::unique_ptr<std::vector<Shape_2d>>> inputs;
  static std::vector<std::unique_ptr<Numeric_hierarchy>> hierarchies;
  const std::string dir = POLYBLEND_BENCH_DATA_DIR "/glyph-rings/glyph-";
  for (const std::string letter : {"O", "A", "D", "P", "8", "4", "small-e", "small-i"}) {
    std::vector<Shape_2d> read;
    for (const std::string font : {"dejavusans", "dejavuserif", "liberationsans", "liberationserif"})
      read.push_back(read_shape(dir + font + "-" + letter + ".poly"));
    inputs.push_back(std::make_unique<std::vector<Shape_2d>>(corresponding_shapes(read, 200)));
    const std::vector<Shape_2d>& shapes = *inputs.back();
    hierarchies.push_back(std::make_unique<Numeric_hierarchy>(make_numeric_hierarchy(
        Compatible_hierarchy_2<>(kernel_rings<Epick_hierarchy_traits>(shapes), shapes.front().part_of))));
    const Numeric_hierarchy& h = *hierarchies.back();
    const std::string name = "glyph-" + letter + "-4fonts-n200";
    benchmark::RegisterBenchmark(("BM_ring_construct/" + name).c_str(), construct_rings, std::cref(shapes))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_ring_blend/" + name).c_str(), blend_frame, std::cref(h))
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_ring_linear_blend/" + name).c_str(), linear_blend_frame, std::cref(h))
        ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace
}  // namespace bench
}  // namespace polyblend

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  polyblend::bench::register_corpus_benchmarks();
  polyblend::bench::register_ring_benchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
