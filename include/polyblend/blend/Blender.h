/// \file
/// The hierarchical blend (paper 6.2, 6.3) and the linear baseline.
///
/// A Blender is set up once from a Numeric_hierarchy and then computes frames:
/// it blends every triangle of the hierarchy with the frame's weights and
/// reconstructs the blended polygon from the root down (doc/blending.md).
/// After set-up a frame allocates nothing.
#ifndef POLYBLEND_BLENDER_H
#define POLYBLEND_BLENDER_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/blend/Numeric_hierarchy.h>

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace polyblend {

namespace internal {
class Blender_engine;
}

/// The weights of one frame, per triangle of the hierarchy (topology
/// triangle index t, n shapes): `shape[t * n + s]` is the weight of shape s
/// (>= 0, positive row sum; each row is normalised), `scaling[t]` the scaling
/// weight w_s in [0, 1] (0: keep the blended size, 1: fit the current edge).
struct Triangle_weights {
  std::vector<double> shape;    ///< triangles x shapes, row-major
  std::vector<double> scaling;  ///< one per triangle

  /// The same shape weights and scaling weight for every triangle of `h`.
  static Triangle_weights uniform(const Numeric_hierarchy& h, const std::vector<double>& weights, double scaling = 0.0);
};

/// Throws Invalid_input unless `weights` are `shape_count` finite,
/// non-negative weights with a positive finite sum: the rule of every blend
/// (its `shape()` is the offending weight's).
void validate_weights(const std::vector<double>& weights, std::size_t shape_count);

/// One triangle as the reconstruction placed it (see Blend_trace).
struct Placed_triangle {
  std::size_t triangle = 0;      ///< topology triangle index
  int level = 0;                 ///< the triangle's level
  std::array<Point_2d, 2> edge;  ///< the current edge e between the base vertices; the root: its placed base
  std::array<Point_2d, 2> base;  ///< the placed base vertices, from u to w
  Point_2d apex;                 ///< the placed detail vertex
  double blended_base = 0.0;     ///< the base length of the blended triangle, before scaling
  double alpha = 1.0;            ///< the scale factor of paper Eq. 2 (the root: 1)
};

/// The placements of one frame, in reconstruction order (root first), before
/// a repair and the final Placement move them. For tests and diagnostics: a
/// traced frame may allocate, an untraced one runs code compiled without the
/// recording.
struct Blend_trace {
  std::vector<Placed_triangle> triangles;  ///< in reconstruction order
};

/// The blended polygon of one level: the alive vertex ids of that level in
/// boundary order (as Hierarchy_topology::polygon_at_level) and their points.
struct Level_polygon {
  int level = 0;               ///< 0 = the output, level_count() = the root
  std::vector<Vertex_id> ids;  ///< the alive vertex ids, in boundary order
  Polygon_2d points;           ///< the blended position of each id
};

/// How each triangle of the blend is made from its shapes' triangles
/// (doc/blending.md, The triangle blend).
enum class Triangle_blend {
  /// Weighted means of the base length and of the apex's coordinates along
  /// and across the base (the default): linear in the apex, so areas keep,
  /// and continuous where an apex crosses its base line.
  frame,
  /// Paper 6.2: weighted means of the edge lengths within the two groups of
  /// triangles whose apex is left or right of the base, the groups mixed in
  /// the base's frame.
  paper,
};

/// Where the blended polygon is put (doc/blending.md, Placement).
enum class Placement {
  /// A rotation and translation (no scaling, no reflection) of the
  /// reconstructed polygon (the default): turned by the weighted mean of the
  /// rotations that fit it best, in least squares over its vertices, to each
  /// input shape, its centroid at that of the linear blend of the same
  /// weights. The blend keeps the orientation and position of its inputs,
  /// and a rigid motion of the inputs is reproduced exactly.
  fit_to_inputs,
  /// The rotation and translation that bring the reconstructed polygon
  /// closest, in least squares over its vertices, to the linear blend of the
  /// same weights (the same as closest to the inputs, in the weighted sum of
  /// the squared distances). It never turns against the linear blend, but a
  /// shape blended with a turned copy of itself turns unevenly in t.
  fit_to_linear,
  /// Paper 6.3: the root's base midpoint at the weighted mean of the shapes',
  /// the root turned by its blended angle.
  paper,
};

/// Optional settings of a Blender.
struct Blender_options {
  /// Self-intersection repair (paper 7.2, doc/blending.md): when a frame's
  /// output is not simple, the frame is reconstructed again with every level
  /// kept simple, and its vertices then go back to the plain output except
  /// around the edges that met there. A frame whose output is simple is
  /// returned unchanged.
  bool repair = false;
  /// How the triangles are blended.
  Triangle_blend triangle_blend = Triangle_blend::frame;
  /// Where the blended polygon is put.
  Placement placement = Placement::fit_to_inputs;
  /// Steps of the relaxation of the output (doc/blending.md, Relaxation):
  /// after the reconstruction, every vertex moves so that the triangles of
  /// the hierarchy come closest, in least squares, to their blended
  /// triangles, each turned by its own best rotation, and the output is
  /// then scaled back toward the reconstruction's area. 0 (the default)
  /// keeps the reconstruction of paper 6.3 as it is; 10 makes more frames
  /// simple and smoother on unlike shapes, for about ten times the time of
  /// a frame.
  int relaxation_steps = 0;
};

/// What the self-intersection repair did in the last frame. The counts sum
/// over the levels.
struct Repair_report {
  bool repaired = false;                   ///< the plain output was not simple, so the levels were repaired
  bool simple = true;                      ///< the output is simple (exact check; checked only with repair on)
  bool root_degenerate = false;            ///< the blended root was flat and took the heaviest shape's root shape
  std::size_t base_vertices_pulled = 0;    ///< moved base vertices pulled back toward their previous positions
  std::size_t detail_vertices_pulled = 0;  ///< detail vertices pulled toward their base edge
  std::size_t details_slid = 0;            ///< drops freed by sliding a detail vertex along its base edge
  std::size_t drops_deferred = 0;  ///< inserted vertices kept below their level: dropping them would cross an edge
  std::size_t deferred_drops_taken_over = 0;  ///< of those, replaced by a detail vertex of a finer level
  std::size_t drops_forced = 0;  ///< inserted vertices no level could drop, dropped at the end all the same
  /// How far part of the output was pulled toward the heaviest shape (at the
  /// root triangle's weights), fitted by a similarity, to make it simple:
  /// 0 not at all, 1 all the way.
  double pull_toward_heaviest_shape = 0;
  /// How many vertices, around the edges that met, were pulled so.
  std::size_t vertices_pulled_toward_heaviest_shape = 0;
  /// How many vertices of the repaired polygon could not go all the way
  /// back to their unrepaired positions: those around the edges that would
  /// meet there (all of them when the unrepaired blend left the doubles'
  /// range). Every other vertex is where the plain blend put it, up to the
  /// placement, which is fitted again.
  std::size_t vertices_left_repaired = 0;
  /// The output was put in place by the Placement. false when the repaired
  /// polygon, moved so in doubles, was not simple (its rounding made close
  /// edges meet): it is then where the paper's placement puts it.
  bool placed = true;
  /// How far the repair moved the output: the largest distance of a vertex
  /// from its place in the plain blend, as a share of the plain blend's
  /// bounding-box diagonal (0 when the plain blend was simple; also 0 when
  /// it left the doubles' range, which has no size to compare with).
  double largest_move = 0;
};

/// Blends the shapes of a Numeric_hierarchy, of which it keeps a copy (which
/// shares the hierarchy's data).
///
/// Every triangle is blended from its shapes in the frame of its base
/// (Triangle_blend), its relative angle averaged around the heaviest
/// shape's; the root is placed at the weighted mean of the shapes' root base
/// midpoints; then, level by level from the root down, each triangle is
/// scaled by paper Eq. 2, turned to its parent's placed base direction plus
/// its blended relative angle, centred on the current edge between its base
/// vertices, its apex gives the detail vertex and each base vertex becomes
/// the mean of its current position and its placed positions at this level.
/// Last, the polygon is put in place (Placement). Rigid motions are
/// reproduced exactly.
class Blender {
 public:
  /// Sets up the buffers and the per-level bookkeeping for `hierarchy`.
  explicit Blender(const Numeric_hierarchy& hierarchy, const Blender_options& options = {});
  /// Takes the other's buffers and hierarchy; the other may then only be
  /// assigned to or destroyed.
  Blender(Blender&&) noexcept;
  /// Takes the other's buffers and hierarchy, as the move constructor.
  Blender& operator=(Blender&&) noexcept;
  ~Blender();

  /// The hierarchy this Blender blends (its own copy).
  const Numeric_hierarchy& hierarchy() const noexcept;
  /// The settings this Blender was made with.
  const Blender_options& options() const noexcept;
  /// What the repair did in the last frame (all zero without repair).
  const Repair_report& repair_report() const noexcept;

  /// One frame with the same weights for every triangle: one weight per
  /// shape (>= 0, finite, positive sum; normalised) and full scaling
  /// (w_s = 1) or none. Returns the N blended input vertices in input order,
  /// in a buffer the next frame overwrites. Throws Invalid_input for refused
  /// weights.
  const Polygon_2d& blend(const std::vector<double>& weights, bool scaling = false);
  /// One frame with per-triangle weights. Throws Invalid_input for refused weights.
  const Polygon_2d& blend(const Triangle_weights& weights);
  /// As `blend(weights)`, recording every placement in `trace` (as placed,
  /// before a repair moves them).
  const Polygon_2d& blend(const Triangle_weights& weights, Blend_trace& trace);
  /// The blended polygon of `level` (0 = the output, level_count() = the
  /// root): the reconstruction stops there. Allocates the result.
  Level_polygon blend_level(const Triangle_weights& weights, int level);

 private:
  std::unique_ptr<internal::Blender_engine> engine_;
};

/// Blends the shapes of `h` with one weight per shape (>= 0, finite,
/// positive sum; normalised) for every triangle, with full scaling or none.
/// Sets up a Blender for one frame; use a Blender for repeated frames.
Polygon_2d blend(const Numeric_hierarchy& h, const std::vector<double>& weights, bool scaling = false,
                 const Blender_options& options = {});

/// The baseline: the weighted average of the input vertex coordinates, with
/// the weights validated and normalised as for `blend`.
Polygon_2d linear_blend(const Numeric_hierarchy& h, const std::vector<double>& weights);

/// The baseline into `out` (resized to N): no allocation once `out` has the
/// capacity.
void linear_blend(const Numeric_hierarchy& h, const std::vector<double>& weights, Polygon_2d& out);

/// The shape weights of frame `frame` of `frames` (>= 2) of a morph through
/// `shapes` (>= 1) shapes in order: frame 0 is the first shape, the last
/// frame the last one, and in between the weights move linearly from each
/// shape to the next, two shapes at a time.
std::vector<double> morph_through_shapes(std::size_t shapes, std::size_t frame, std::size_t frames);

/// The shape weights at time t in [0, 1] of a morph through `shapes` (>= 1)
/// shapes in order, as morph_through_shapes at a continuous time.
std::vector<double> morph_weights_at(std::size_t shapes, double t);

}  // namespace polyblend

#endif
