// Benchmark of one morph frame with weights that vary across the shape: the
// groups' keyframed weights evaluated, mixed into per-triangle weights by a
// Weight_field, and blended. The driver declares and registers it per
// hierarchy:
//   namespace polyblend { namespace bench {
//   void morph_frame(benchmark::State&, const Numeric_hierarchy&);
//   } }
//   benchmark::RegisterBenchmark("morph/<set>", polyblend::bench::morph_frame, std::cref(h));
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include <polyblend/blend/Weight_field.h>

#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

namespace polyblend {
namespace bench {

namespace {

// Three groups, the thirds of the input vertices, the first with scaling.
std::vector<Vertex_group> three_groups(const Numeric_hierarchy& h) {
  const auto n = static_cast<Vertex_id>(h.input_vertex_count());
  return {{{{0, n / 3 - 1}}, true}, {{{n / 3, 2 * n / 3 - 1}}, false}, {{{2 * n / 3, n - 1}}, false}};
}

// A morph from shape 0 to shape 1 (the last one when there is one shape),
// with the other shapes passing through the middle groups (paper Fig. 14).
std::vector<Weight_track> morph_tracks(std::size_t shape_count) {
  auto unit = [&](std::size_t s) {
    std::vector<double> w(shape_count, 0.0);
    w[s % shape_count] = 1.0;
    return w;
  };
  std::vector<double> middle(shape_count, 1.0);
  return {Weight_track({{0.0, unit(0)}, {1.0, unit(1)}}, Interpolation::linear),
          Weight_track({{0.0, unit(0)}, {0.5, middle}, {1.0, unit(1)}}, Interpolation::smooth),
          Weight_track({{0.0, unit(0)}, {0.3, unit(2)}, {0.7, unit(2)}, {1.0, unit(1)}}, Interpolation::smooth)};
}

}  // namespace

/// One morph frame per iteration: three keyframed groups (sigma 4) re-mixed
/// and blended, the time cycling through 100 frames.
void morph_frame(benchmark::State& state, const Numeric_hierarchy& h) {
  const Weight_field field(h.topology(), three_groups(h), 4.0);
  const std::vector<Weight_track> tracks = morph_tracks(h.shape_count());
  Group_weights weights(tracks.size(), h.shape_count());
  Triangle_weights triangle_weights;
  Blender blender(h);
  std::size_t frame = 0;
  for (auto _ : state) {
    weights.assign(tracks, static_cast<double>(frame++ % 100) / 99.0);
    field.mix(weights, triangle_weights);
    const Polygon_2d& out = blender.blend(triangle_weights);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["vertices"] = static_cast<double>(h.input_vertex_count());
  state.counters["shapes"] = static_cast<double>(h.shape_count());
  state.counters["triangles"] = static_cast<double>(h.triangle_count());
}

}  // namespace bench
}  // namespace polyblend
