// polyblend internals: the engine behind a Blender (include/polyblend/blend/
// Blender.h): its frame buffers, the plan of its reconstruction and the
// record layout the blend streams through, private to the library.
#ifndef POLYBLEND_SRC_BLEND_BLENDER_ENGINE_H
#define POLYBLEND_SRC_BLEND_BLENDER_ENGINE_H

#include <polyblend/base/shape_measures.h>
#include <polyblend/blend/Blender.h>
#include "base/Simplicity_sweep.h"
#include "blend/Level_repair.h"
#include "blend/Numeric_layout.h"
#include "blend/Relaxation.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace polyblend::internal {

/// Whether the frame turns four slots at a time (src/blend/Lanes.h): with
/// SSE2 lanes, on a processor with AVX2, unless a test turned it off.
bool wide_lanes();
/// Testing hook: with `allowed` false, Blenders made from then on turn two
/// slots at a time, so that a test can compare both paths.
void allow_wide_lanes(bool allowed);

class Blender_engine {
 public:
  Blender_engine(const Numeric_hierarchy& hierarchy, const Blender_options& options);

  const Numeric_hierarchy& hierarchy() const noexcept { return hierarchy_; }
  const Blender_options& options() const noexcept { return options_; }
  const Repair_report& repair_report() const noexcept { return report_; }

  const Polygon_2d& blend(const std::vector<double>& weights, bool scaling);
  const Polygon_2d& blend(const Triangle_weights& weights);
  const Polygon_2d& blend(const Triangle_weights& weights, Blend_trace& trace);
  Level_polygon blend_level(const Triangle_weights& weights, int level);

 private:
  // A frame's normalised weights. Shape weights come as {slot 2p, slot 2p + 1}
  // for each pair of slots p and shape s at (p * pair_stride + s) * 2; a
  // stride of 0 repeats one row for all, as does a scaling stride of 0.
  // `heaviest` is the heaviest shape of every triangle, or npos if it varies;
  // no scaling weights mean 0 for all.
  struct Frame_weights {
    const double* shape;
    std::size_t pair_stride;
    std::size_t heaviest;
    const double* scaling;
    std::size_t scaling_stride;
  };
  // How a placed base vertex enters the mean of its level: the running sum
  // (the vertex's position at its first use in the level, its partial sum
  // after that) plus the placement goes to the partial sum, or at the last
  // use, scaled by 1 / (1 + uses), to the position.
  struct Base_update {
    std::uint32_t from;   // a point of state_
    std::uint32_t to;     // a point of state_
    std::uint32_t scale;  // the scale's entry in scales_
  };
  // One triangle, in reconstruction order: its vertices, points of state_.
  struct Step {
    std::uint32_t start, end, detail;
    std::uint32_t parent;  // the parent's slot; the root's: the x axis
    std::array<Base_update, 2> base;
  };
  void plan_steps();
  void plan_placement_order();
  Frame_weights load(const std::vector<double>& weights, bool scaling);
  Frame_weights load(const Triangle_weights& weights);
  template <bool traced>
  void reconstruct(const Frame_weights& f, int stop_level, Blend_trace* trace);
  template <bool traced, class Count>
  void reconstruct_slots(const Frame_weights& f, Count n, std::size_t end, Blend_trace* trace);
  template <bool traced>
  void reconstruct_repaired(const Frame_weights& f, int stop_level, Blend_trace* trace);
  template <bool traced, class Count>
  void reconstruct_repaired_slots(const Frame_weights& f, Count n, std::size_t end, Blend_trace* trace);
  template <bool traced>
  void frame(const Frame_weights& f, int stop_level, Blend_trace* trace);
  bool level_is_simple(int level);
  template <class Count>
  void blend_block(const Frame_weights& f, Count n, std::size_t first, std::size_t size);
  template <Triangle_blend kind, class Count>
  void blend_pairs(const Frame_weights& f, Count n, std::size_t first, std::size_t size);
  void place_polygon(const Frame_weights& f, int stop_level);
  template <class Use>
  void with_level_ids(int stop_level, const Use& use) const;
  template <class Ids>
  void blend_linearly(const Frame_weights& f, const Ids& ids);
  template <class Ids>
  void place_rigidly(const Frame_weights& f, const Ids& ids, int stop_level);
  template <class Count, class Ids>
  Rigid_motion fit_to_inputs(const Frame_weights& f, Count n, const Ids& ids, const Centred_shapes& shapes);
  void turn_block(std::size_t first, std::size_t size);
  std::size_t place_roots(const Frame_weights& f, std::size_t first, std::size_t size, Blend_trace* trace);
  template <bool traced, bool in_slot_order>
  void place_slots(const Frame_weights& f, std::size_t first, std::size_t lo, std::size_t hi, Blend_trace* trace);
  template <bool traced, bool scaled, bool in_slot_order>
  void place_block(const Frame_weights& f, std::size_t first, std::size_t lo, std::size_t hi, Blend_trace* trace);
  const Polygon_2d& output();
  void place_repaired(const Frame_weights& f, int stop_level);
  void keep_local_triangles(std::size_t first, std::size_t size);
  void relax();
  void relax_repaired();
  double output_area() const;
  void scale_to_area(double area);
  std::size_t sole_shape(const Frame_weights& f) const;
  double largest_move(int stop_level);

  const Numeric_hierarchy hierarchy_;  // a copy: it shares the data, which never changes
  const Numeric_layout& layout_;
  Blender_options options_;
  std::unique_ptr<Level_repair> repair_;    // with repair on
  std::unique_ptr<Relaxation> relaxation_;  // with relaxation steps
  std::vector<Local_triangle> local_;       // with relaxation steps: per slot, its blended triangle as placed
  Repair_report report_;
  Simplicity_sweep sweep_;
  bool wide_lanes_ = false;  // turn four slots at a time (src/blend/Lanes.h)
  Polygon_2d level_points_;  // a level polygon for the sweep and the measures
  std::vector<Step> steps_;  // per slot, a padding slot included
  // Per vertex id: the slot of the triangle whose weights its linear blend
  // takes, the one that places it (the root's for the root's base).
  std::vector<std::uint32_t> vertex_slot_;
  std::vector<double> shape_share_;  // per shape, its weight summed over the placed vertices
  std::vector<double> fit_angle_;    // per shape, the angle of the placed vertices' fit onto it
  Centred_shapes level_shapes_;      // the shapes' points of a level's polygon, for its placement
  std::vector<Point_2d> linear_;     // per vertex id, its linear blend in the frame
  std::vector<double> unplaced_;     // a repaired frame's state_ before its placement
  std::vector<double> unrepaired_;   // with repair on, the plain reconstruction before its placement
  std::vector<double> plain_;        // a repaired frame's plain blend, in place
  std::vector<double> relaxed_;      // a repaired frame relaxed
  // Per block, its slots (from the block's first) in placement order.
  std::vector<std::uint8_t> place_order_;
  // The scales of the averaging: at 4 e the scale s_e, twice, and s_e / 2,
  // twice; s_0 = 1 and s_m = 1 / (1 + m).
  std::vector<double> scales_;
  // Frame buffers.
  std::vector<double> shape_weights_;
  std::vector<double> scaling_weights_;  // per slot
  // The placed base direction per slot, then 0 for the x axis.
  std::vector<double> direction_;
  // A block of slots at a time: the blended base and apex, then the base's
  // half and the apex as placed vectors (scale 1, turned to the direction).
  static constexpr std::size_t block = 128;
  std::vector<double> base_;
  std::vector<double> apex_x_;
  std::vector<double> apex_y_;
  std::vector<Point_2d> half_base_;
  std::vector<Point_2d> apex_;
  // Points as x, y: the position of every vertex id, then a partial sum per
  // vertex id for the base vertices that two triangles of one level share.
  // Point i starts at 2 i, the offset that steps_ store.
  std::vector<double> state_;
  Polygon_2d output_;
};

}  // namespace polyblend::internal

#endif
