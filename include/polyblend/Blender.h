// polyblend: the hierarchical blend (paper 6.2, 6.3) and the linear baseline.
//
// A Blender is set up once from a Numeric_hierarchy and then computes frames:
// it blends every triangle of the hierarchy with the frame's weights and
// reconstructs the blended polygon from the root down (doc/blending.md).
// After set-up a frame allocates nothing.
#ifndef POLYBLEND_BLENDER_H
#define POLYBLEND_BLENDER_H

#include <polyblend/Hierarchy_topology.h>
#include <polyblend/Numeric_hierarchy.h>
#include <polyblend/Point_2d.h>

#include <array>
#include <cstddef>
#include <vector>

namespace polyblend {

namespace internal {
struct Blended_triangle;
}  // namespace internal

/// The weights of one frame, per triangle of the hierarchy (topology
/// triangle index t, n shapes): `shape[t * n + s]` is the weight of shape s
/// (>= 0, positive row sum; each row is normalised), `scaling[t]` the scaling
/// weight w_s in [0, 1] (0: keep the blended size, 1: fit the current edge).
struct Triangle_weights {
  std::vector<double> shape;    ///< triangles x shapes, row-major
  std::vector<double> scaling;  ///< one per triangle

  /// The same shape weights and scaling weight for every triangle of `h`.
  static Triangle_weights uniform(const Numeric_hierarchy& h, const std::vector<double>& weights,
                                  double scaling = 0.0);
};

/// One triangle as the reconstruction placed it (see Blend_trace).
struct Placed_triangle {
  std::size_t triangle = 0;  ///< topology triangle index
  int level = 0;             ///< the triangle's level
  std::array<Point_2d, 2> edge;  ///< the current edge e between the base vertices; the root: its placed base
  std::array<Point_2d, 2> base;  ///< the placed base vertices, from u to w
  Point_2d apex;                 ///< the placed detail vertex
  double blended_base = 0.0;  ///< the base length of the blended triangle, before scaling
  double alpha = 1.0;         ///< the scale factor of paper Eq. 2 (the root: 1)
};

/// The placements of one frame, in reconstruction order (root first). For
/// tests and diagnostics: a traced frame may allocate, an untraced one runs
/// code compiled without the recording.
struct Blend_trace {
  std::vector<Placed_triangle> triangles;  ///< in reconstruction order
};

/// The blended polygon of one level: the alive vertex ids of that level in
/// boundary order (as Hierarchy_topology::polygon_at_level) and their points.
struct Level_polygon {
  int level = 0;                ///< 0 = the output, level_count() = the root
  std::vector<Vertex_id> ids;   ///< the alive vertex ids, in boundary order
  Polygon_2d points;            ///< the blended position of each id
};

/// Blends the shapes of a Numeric_hierarchy, which must outlive the Blender.
///
/// Every triangle is blended from its shapes (edge lengths within each side
/// group, the two side groups mixed in a local frame, relative angles
/// averaged around the heaviest shape); the root is placed at the weighted
/// mean of the shapes' root base midpoints; then, level by level from the
/// root down, each triangle is scaled by paper Eq. 2, turned to its parent's
/// placed base direction plus its blended relative angle, centred on the
/// current edge between its base vertices, its apex gives the detail vertex
/// and each base vertex becomes the mean of its current position and its
/// placed positions at this level. Rigid motions are reproduced up to
/// translation.
class Blender {
 public:
  /// Sets up the buffers and the per-level bookkeeping for `hierarchy`.
  explicit Blender(const Numeric_hierarchy& hierarchy);
  /// A Blender keeps a reference: a temporary hierarchy would dangle.
  explicit Blender(const Numeric_hierarchy&& hierarchy) = delete;

  /// The hierarchy this Blender blends.
  const Numeric_hierarchy& hierarchy() const noexcept { return *hierarchy_; }

  /// One frame with the same weights for every triangle: one weight per
  /// shape (>= 0, finite, positive sum; normalised) and full scaling
  /// (w_s = 1) or none. Returns the N blended input vertices in input order,
  /// in a buffer the next frame overwrites. Throws Invalid_input for refused
  /// weights.
  const Polygon_2d& blend(const std::vector<double>& weights, bool scaling = false);
  /// One frame with per-triangle weights. Throws Invalid_input for refused weights.
  const Polygon_2d& blend(const Triangle_weights& weights);
  /// As `blend(weights)`, recording every placement in `trace`.
  const Polygon_2d& blend(const Triangle_weights& weights, Blend_trace& trace);
  /// The blended polygon of `level` (0 = the output, level_count() = the
  /// root): the reconstruction stops there. Allocates the result.
  Level_polygon blend_level(const Triangle_weights& weights, int level);

 private:
  // A frame's normalised weights; a stride of 0 repeats one row for all.
  struct Frame_weights {
    const double* shape;
    std::size_t shape_stride;
    const double* scaling;
    std::size_t scaling_stride;
  };
  void plan_averaging();
  Frame_weights load(const std::vector<double>& weights, bool scaling);
  Frame_weights load(const Triangle_weights& weights);
  template <bool traced>
  void reconstruct(const Frame_weights& f, int stop_level, Blend_trace* trace);
  template <bool traced>
  void place_level(const Frame_weights& f, int level, Blend_trace* trace);
  template <bool traced>
  void place_triangle(const Frame_weights& f, std::size_t k, Blend_trace* trace);
  internal::Blended_triangle blend_slot(const Frame_weights& f, std::size_t k) const;
  void place_root(const Frame_weights& f, Blend_trace* trace);
  const Polygon_2d& output();

  const Numeric_hierarchy* hierarchy_;
  // Base vertices averaged at level L: [average_first_[L], average_first_[L - 1])
  // of average_vertex_, each with 1 / (1 + the number of its triangles there).
  std::vector<Vertex_id> average_vertex_;
  std::vector<double> average_scale_;
  std::vector<std::size_t> average_first_;
  // Frame buffers.
  std::vector<double> shape_weights_;    // slot-major
  std::vector<double> scaling_weights_;  // per slot
  std::vector<double> direction_;        // placed base direction per slot
  std::vector<Point_2d> position_;       // per vertex id
  std::vector<Point_2d> sum_;            // per vertex id, for the averaging
  Polygon_2d output_;
};

/// Blends the shapes of `h` with one weight per shape (>= 0, finite,
/// positive sum; normalised) for every triangle, with full scaling or none.
/// Sets up a Blender for one frame; use a Blender for repeated frames.
Polygon_2d blend(const Numeric_hierarchy& h, const std::vector<double>& weights, bool scaling = false);

/// The baseline: the weighted average of the input vertex coordinates, with
/// the weights validated and normalised as for `blend`.
Polygon_2d linear_blend(const Numeric_hierarchy& h, const std::vector<double>& weights);

/// The baseline into `out` (resized to N): no allocation once `out` has the
/// capacity.
void linear_blend(const Numeric_hierarchy& h, const std::vector<double>& weights, Polygon_2d& out);

}  // namespace polyblend

#endif
