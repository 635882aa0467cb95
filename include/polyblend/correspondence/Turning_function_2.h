/// \file
/// The turning-function distance of Arkin et al. between polygons.
///
/// E. M. Arkin, L. P. Chew, D. P. Huttenlocher, K. Kedem, J. S. B. Mitchell,
/// "An efficiently computable metric for comparing polygonal shapes",
/// IEEE Trans. PAMI 13(3), 1991. The distance is invariant under translation,
/// rotation, uniform scaling and the choice of the starting vertex, and it is
/// a metric on shapes. No CGAL here: it works on doubles. doc/turning_function.md
/// gives the definitions, the algorithm and the limits.
#ifndef POLYBLEND_TURNING_FUNCTION_2_H
#define POLYBLEND_TURNING_FUNCTION_2_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/Progress.h>

#include <vector>

namespace polyblend {

/// The turning function of a polygon: the tangent angle as a step function of
/// the arc length, normalised so that the perimeter is 1.
///
/// On `[breakpoints[i], breakpoints[i+1])` (the last piece ends at 1) the
/// tangent angle is `angles[i]`. `breakpoints[0] == 0` and the breakpoints
/// increase strictly and stay below 1; `angles[0]` is the direction of edge 0
/// in `(-pi, pi]` and each next angle adds the signed turn, in `(-pi, pi]`, at
/// the vertex between the two edges. There is one piece per edge, except that
/// an edge too short to move the normalised arc length in double precision
/// contributes no piece (its turn is added to the next one).
///
/// The function is extended beyond `[0, 1)` by `Theta(s + 1) = Theta(s) + 2 pi`,
/// the total turn of a simple counterclockwise polygon.
struct Turning_function {
  /// Normalised arc lengths where the pieces start: `0 = s_0 < s_1 < ... < 1`.
  std::vector<double> breakpoints;
  /// Cumulative tangent angle (radians) on each piece; same size as `breakpoints`.
  std::vector<double> angles;
};

/// The turning function of `polygon`, walked counterclockwise from vertex 0.
///
/// A clockwise polygon (negative signed area) is read in reversed order
/// starting at the same vertex 0: `p0, p(n-1), ..., p1`, so a polygon and its
/// reversal have the same turning function.
///
/// Throws Invalid_input (a polyblend::Error) naming the vertex for
/// fewer than 3 vertices, a non-finite coordinate, a zero-length edge (vertex
/// `v` equal to vertex `v+1`, or the last equal to the first), or an area
/// that is zero or too small for its sign to be known in double precision.
/// The polygon is measured scaled by a power of two to a size near 1, so
/// any scale within the double range gives the same function.
Turning_function turning_function(const Polygon_2d& polygon);

/// The minimiser of the turning-function distance between `P` and `Q`.
///
/// With `Theta_P`, `Theta_Q` the turning functions of P and Q,
/// `distance = sqrt( integral_0^1 (Theta_P(s + shift) - Theta_Q(s) + rotation)^2 ds )`
/// and no other shift and rotation give a smaller value. Only P moves:
/// - `shift` in `[0, 1)`: P's starting point moves forward along P's
///   counterclockwise boundary by `shift` times P's perimeter;
/// - `rotation` (radians): P is then rotated counterclockwise by `rotation`,
///   which adds `rotation` to all of P's tangent angles.
///
/// `rotation` is the value of the formula above, not reduced modulo `2 pi`:
/// it refers to the angles of `turning_function(P)`, so that
/// `turning_function_distance_at(P, Q, shift, rotation) == distance`. As a
/// geometric rotation it matters only modulo `2 pi`.
struct Turning_distance_result {
  /// The turning-function distance, `>= 0`; 0 for similar polygons.
  double distance = 0.0;
  /// Fraction of P's perimeter by which P's starting point moves, in `[0, 1)`.
  double shift = 0.0;
  /// Counterclockwise rotation of P, in radians, as it enters the formula.
  double rotation = 0.0;
};

/// The turning-function distance with its optimal shift and rotation.
///
/// Evaluates the objective at the critical shifts in increasing order with
/// incrementally updated integrals, then evaluates the best shift again from
/// scratch. `O(m n log(m n))` time for polygons with m and n vertices, memory
/// `O(m + n)` plus one block of events (see the limits in the documentation).
/// Throws Invalid_input for a polygon that `turning_function` refuses, with
/// shape 0 for `P` and shape 1 for `Q`. `progress`, if set, is told the
/// thousandths of the shifts swept of 1000, after each block of them;
/// returning false cancels the computation (Cancelled).
Turning_distance_result turning_function_distance_details(const Polygon_2d& P, const Polygon_2d& Q,
                                                          const Progress& progress = {});

/// The turning-function distance between `P` and `Q`:
/// `turning_function_distance_details(P, Q).distance`. Symmetric in P and Q.
double turning_function_distance(const Polygon_2d& P, const Polygon_2d& Q);

/// Testing hooks: slow reference implementations that the tests check the
/// library against. Not meant for production use.
namespace testing {

/// The same minimisation as `turning_function_distance_details`, done slowly
/// and plainly: the objective is evaluated from scratch, in `O(m + n)`, at each
/// of the `m n` critical shifts. `O(m n (m + n))` time.
Turning_distance_result turning_function_distance_brute_force(const Polygon_2d& P, const Polygon_2d& Q);

/// The sweep over all `m n` critical shifts, without the grid that rules
/// most of them out (doc/turning_function.md): the exact reference the fast
/// path is checked against on shapes too large for the brute force.
Turning_distance_result turning_function_distance_full_sweep(const Polygon_2d& P, const Polygon_2d& Q);

/// The share of the critical shifts that `turning_function_distance_details`
/// sweeps: of the grid's intervals, those it could not rule out; 1 where it
/// sweeps them all (fewer than 2^16 of them, or a grid that rules out too
/// few).
double turning_function_share_swept(const Polygon_2d& P, const Polygon_2d& Q);

}  // namespace testing

/// The objective for a given shift and rotation, without minimising:
/// `sqrt( integral_0^1 (Theta_P(s + shift) - Theta_Q(s) + rotation)^2 ds )`.
/// Any finite `shift` is accepted (`Theta_P(s + 1) = Theta_P(s) + 2 pi`).
/// Throws Invalid_input for a non-finite shift or rotation, and for a
/// polygon that `turning_function` refuses.
double turning_function_distance_at(const Polygon_2d& P, const Polygon_2d& Q, double shift, double rotation);

/// The objective at a given shift, minimised over the rotation only:
/// at least the turning-function distance of the polygons whose turning
/// functions `P` and `Q` are, in `O(m + n)`. `shift` in `[0, 1)`.
double turning_function_distance_at(const Turning_function& P, const Turning_function& Q, double shift);

/// The turning-function distance between two ranges of points of any type;
/// `to_point_2d(p)` converts a point of the ranges to a Point_2d.
template <class Range, class ToPoint>
double turning_function_distance(const Range& P, const Range& Q, ToPoint to_point_2d) {
  auto convert = [&to_point_2d](const Range& range) {
    Polygon_2d polygon;
    for (const auto& p : range) polygon.push_back(to_point_2d(p));
    return polygon;
  };
  return turning_function_distance(convert(P), convert(Q));
}

}  // namespace polyblend

#endif
