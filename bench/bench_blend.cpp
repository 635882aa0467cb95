// Benchmarks of one blend frame: the hierarchical blend and the linear
// baseline on a given Numeric_hierarchy. The driver declares and registers
// them per hierarchy:
//   namespace polyblend { namespace bench {
//   void blend_frame(benchmark::State&, const Numeric_hierarchy&);
//   void blend_frame_scaled(benchmark::State&, const Numeric_hierarchy&);
//   void blend_frame_paper(benchmark::State&, const Numeric_hierarchy&);
//   void blend_frame_relaxed(benchmark::State&, const Numeric_hierarchy&);
//   void linear_blend_frame(benchmark::State&, const Numeric_hierarchy&);
//   void simple_blend_frame(benchmark::State&, const Numeric_hierarchy&, bool repair);
//   void repaired_blend_frame(benchmark::State&, const Numeric_hierarchy&);
//   std::vector<double> frame_needing_repair(const Numeric_hierarchy&);
//   void repair_needed_frame(benchmark::State&, const Numeric_hierarchy&, const std::vector<double>&);
//   } }
//   benchmark::RegisterBenchmark("blend/<set>", polyblend::bench::blend_frame, std::cref(h));
#include <polyblend/base/check_simple.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Numeric_hierarchy.h>

#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <vector>

namespace polyblend {
namespace bench {

namespace {

// Frames of an animation: eight weight vectors that move the weight from
// shape to shape, so that consecutive frames differ as in a morph.
std::array<std::vector<double>, 8> animation_weights(std::size_t shape_count) {
  std::array<std::vector<double>, 8> frames;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    frames[f].assign(shape_count, 1.0);
    frames[f][f % shape_count] += 1.0 + static_cast<double>(f);
  }
  return frames;
}

void report(benchmark::State& state, const Numeric_hierarchy& h) {
  state.SetItemsProcessed(state.iterations());
  state.counters["vertices"] = static_cast<double>(h.input_vertex_count());
  state.counters["shapes"] = static_cast<double>(h.shape_count());
  state.counters["triangles"] = static_cast<double>(h.triangle_count());
}

template <std::size_t K>
void run_blend_frames(benchmark::State& state, const Numeric_hierarchy& h, bool scaling,
                      const std::array<std::vector<double>, K>& frames, Blender_options options = {}) {
  Blender blender(h, options);
  std::size_t f = 0;
  for (auto _ : state) {
    const Polygon_2d& out = blender.blend(frames[f++ % frames.size()], scaling);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, h);
}

}  // namespace

/// One hierarchical blend frame (uniform weights, no scaling) per iteration.
void blend_frame(benchmark::State& state, const Numeric_hierarchy& h) {
  run_blend_frames(state, h, false, animation_weights(h.shape_count()));
}

/// As blend_frame with the paper's triangle blend and placement: the
/// baseline of the default blend, measured in the same run.
void blend_frame_paper(benchmark::State& state, const Numeric_hierarchy& h) {
  Blender_options paper;
  paper.triangle_blend = Triangle_blend::paper;
  paper.placement = Placement::paper;
  run_blend_frames(state, h, false, animation_weights(h.shape_count()), paper);
}

/// As blend_frame with ten relaxation steps: what the relaxation costs,
/// against blend_frame in the same run.
void blend_frame_relaxed(benchmark::State& state, const Numeric_hierarchy& h) {
  Blender_options relaxed;
  relaxed.relaxation_steps = 10;
  run_blend_frames(state, h, false, animation_weights(h.shape_count()), relaxed);
}

/// One hierarchical blend frame with full scaling (w_s = 1) per iteration.
void blend_frame_scaled(benchmark::State& state, const Numeric_hierarchy& h) {
  run_blend_frames(state, h, true, animation_weights(h.shape_count()));
}

/// Frames that need no repair, with repair on or off: the animation's
/// frames whose blends are simple, each shape alone where none is.
void simple_blend_frame(benchmark::State& state, const Numeric_hierarchy& h, bool repair) {
  std::array<std::vector<double>, 8> frames = animation_weights(h.shape_count());
  Blender plain(h);
  std::size_t simple = 0;
  for (const std::vector<double>& w : frames)
    if (check_simple(plain.blend(w)).simple) frames[simple++] = w;
  for (std::size_t f = simple; f < frames.size(); ++f) {
    frames[f].assign(h.shape_count(), 0.0);
    frames[f][f % h.shape_count()] = 1.0;
  }
  run_blend_frames(state, h, false, frames, Blender_options{repair});
}

/// A frame that needs repair: equal weights.
void repaired_blend_frame(benchmark::State& state, const Numeric_hierarchy& h) {
  const std::array<std::vector<double>, 1> frames = {std::vector<double>(h.shape_count(), 1.0)};
  run_blend_frames(state, h, false, frames, Blender_options{true});
}

/// The weights of the first frame of a 101-frame morph through the shapes
/// whose plain blend is not simple; empty if every frame is.
std::vector<double> frame_needing_repair(const Numeric_hierarchy& h) {
  Blender plain(h);
  for (std::size_t k = 0; k < 101; ++k) {
    std::vector<double> w = morph_through_shapes(h.shape_count(), k, 101);
    if (!check_simple(plain.blend(w)).simple) return w;
  }
  return {};
}

/// That frame with repair on: what a frame of the morph costs when it needs repair.
void repair_needed_frame(benchmark::State& state, const Numeric_hierarchy& h, const std::vector<double>& weights) {
  const std::array<std::vector<double>, 1> frames = {weights};
  run_blend_frames(state, h, false, frames, Blender_options{true});
}

/// One linear blend frame into a reused buffer per iteration.
void linear_blend_frame(benchmark::State& state, const Numeric_hierarchy& h) {
  Polygon_2d out(h.input_vertex_count());
  const std::array<std::vector<double>, 8> frames = animation_weights(h.shape_count());
  std::size_t f = 0;
  for (auto _ : state) {
    linear_blend(h, frames[f++ % frames.size()], out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, h);
}

}  // namespace bench
}  // namespace polyblend
