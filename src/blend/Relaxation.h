// polyblend internals: the relaxation of a reconstructed frame (doc/blending.md,
// "Relaxation"): every vertex moves so that each triangle of the hierarchy is
// as close as it can be, in least squares, to its blended triangle turned by
// its own best rotation.
#ifndef POLYBLEND_SRC_BLEND_RELAXATION_H
#define POLYBLEND_SRC_BLEND_RELAXATION_H

#include <polyblend/base/Point_2d.h>
#include "blend/Numeric_layout.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace polyblend::internal {

/// The blended triangle of one slot in its base's frame: the base from
/// (-base / 2, 0) to (base / 2, 0), the apex at (apex_x, apex_y), all scaled
/// by the slot's alpha.
struct Local_triangle {
  double base = 0.0, apex_x = 0.0, apex_y = 0.0;
};

/// The energy is sum over triangles (u, v, w) and their edges (u, w),
/// (u, v), (w, v) of |x_end - x_start - R_T l|^2, l the edge of the local
/// triangle and R_T its rotation. A step fits every R_T to the current
/// positions, then solves for the positions with the rotations fixed, the
/// root's base start held where it is. The normal equations (a graph
/// Laplacian of the triangles' edges) are the same in every frame, so they
/// are factored once, as L D L^T in a minimum-degree order, and a step costs
/// one pass over the triangles and two over the factor.
class Relaxation {
 public:
  explicit Relaxation(const Numeric_layout& layout);

  /// `steps` fit-and-solve steps on the positions of every vertex id in
  /// `state` (x at state[2 v], y at state[2 v + 1]), from the local
  /// triangles of each slot.
  void relax(double* state, const std::vector<Local_triangle>& local, int steps);

 private:
  void solve();

  std::uint32_t unknowns_ = 0;          // positions 0..unknowns_-1; the held vertex is unknowns_
  std::vector<std::uint32_t> vertex_;   // position -> vertex id (the held one last)
  std::vector<std::uint32_t> corners_;  // per slot: the positions of u, w, v
  // Per unknown touching the held vertex: its position and the number of edges between them.
  std::vector<std::pair<std::uint32_t, double>> held_edges_;
  // The factor L D L^T: per position i, D_i and the column of L below it.
  std::vector<double> inverse_diagonal_;
  std::vector<std::uint32_t> column_start_;
  std::vector<std::uint32_t> column_row_;
  std::vector<double> column_value_;
  std::vector<Point_2d> rhs_;  // the right-hand side, then the solution; one more for the held vertex
  std::vector<Point_2d> x_;    // the positions, by position; the held vertex last
};

}  // namespace polyblend::internal

#endif
