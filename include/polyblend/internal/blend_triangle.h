// polyblend internal: one triangle of the blend (paper 6.2) in its
// local frame, and the measurements of a shape's triangle it starts from.
//
// A triangle (u, v, w) with base u -> w is kept as its three triangle
// inequality excesses rather than as its side lengths b, p, q:
//   at_apex  = p + q - b   (the corner at the detail vertex v)
//   at_start = b + p - q   (the corner at u)
//   at_end   = b + q - p   (the corner at w)
// They are linear in (b, p, q), so a weighted average of the excesses is the
// weighted average of the edge lengths, but unlike b, p, q they determine a
// nearly flat triangle well: its height is sqrt of a product of excesses, and
// an excess measured from the coordinates keeps full relative precision even
// when it is tiny. From b, p, q the height of a flat triangle would carry an
// error of sqrt(machine epsilon) of its size.
#ifndef POLYBLEND_INTERNAL_BLEND_TRIANGLE_H
#define POLYBLEND_INTERNAL_BLEND_TRIANGLE_H

#include <polyblend/Point_2d.h>

#include <cmath>
#include <cstddef>

namespace polyblend {
namespace internal {

/// pi as the nearest double.
constexpr double pi = 3.14159265358979323846;

/// `a` wrapped to (-pi, pi]. One step only: `a` must lie in (-3 pi, 3 pi],
/// as the sum or difference of two wrapped angles does.
inline double wrap_angle(double a) {
  if (a > pi) return a - 2 * pi;
  if (a <= -pi) return a + 2 * pi;
  return a;
}

/// |a| + |c| - |a - c| for the two edge vectors a, c leaving one corner of a
/// triangle (lengths `la`, `lc`, triangle perimeter `perimeter`).
/// (|a| + |c|)^2 - |a - c|^2 = 2 (|a| |c| + a.c), and when a.c < 0 the sum
/// |a| |c| + a.c cancels; Lagrange's identity rewrites it as
/// (a x c)^2 / (|a| |c| - a.c), which has no cancellation.
inline double corner_excess(const Point_2d& a, const Point_2d& c, double la, double lc, double perimeter) {
  if (perimeter == 0) return 0.0;
  const double dot = a.x * c.x + a.y * c.y;
  if (dot >= 0) return 2 * (la * lc + dot) / perimeter;
  const double cross = a.x * c.y - a.y * c.x;
  return 2 * cross * cross / ((la * lc - dot) * perimeter);
}

/// One shape's triangle (u, v, w) as the blend uses it.
struct Triangle_measure {
  double at_apex = 0.0;   ///< p + q - b
  double at_start = 0.0;  ///< b + p - q
  double at_end = 0.0;    ///< b + q - p
  bool apex_left = true;  ///< v left of u -> w, or on its line
  double base_angle = 0.0;  ///< direction of u -> w, in [-pi, pi]
};

/// Measures the triangle with base u -> w and apex (detail vertex) v.
inline Triangle_measure measure_triangle(const Point_2d& u, const Point_2d& v, const Point_2d& w) {
  const Point_2d vu{u.x - v.x, u.y - v.y}, vw{w.x - v.x, w.y - v.y};
  const Point_2d uw{w.x - u.x, w.y - u.y}, uv{v.x - u.x, v.y - u.y};
  const Point_2d wu{-uw.x, -uw.y}, wv{-vw.x, -vw.y};
  const double b = std::hypot(uw.x, uw.y), p = std::hypot(uv.x, uv.y), q = std::hypot(vw.x, vw.y);
  const double perimeter = b + p + q;
  Triangle_measure m;
  m.at_apex = corner_excess(vu, vw, p, q, perimeter);
  m.at_start = corner_excess(uw, uv, b, p, perimeter);
  m.at_end = corner_excess(wu, wv, b, q, perimeter);
  m.apex_left = uw.x * uv.y - uw.y * uv.x >= 0;
  m.base_angle = std::atan2(uw.y, uw.x);
  return m;
}

/// Weighted sums of the excesses of the triangles of one side group.
struct Excess_sums {
  double at_apex = 0.0;
  double at_start = 0.0;
  double at_end = 0.0;
};

/// A triangle in its local frame: the base runs from (-base/2, 0) to
/// (base/2, 0), the apex is at `apex`.
struct Local_triangle {
  double base = 0.0;
  Point_2d apex;
};

/// The triangle with the excesses `d`, apex above the base. Every formula is
/// homogeneous of degree 1, so unnormalised sums of total weight W give the
/// group's average triangle scaled by W, and an empty group gives zero.
inline Local_triangle upper_triangle(const Excess_sums& d) {
  const double base = 0.5 * (d.at_start + d.at_end);
  if (base == 0) return {0.0, {0.0, 0.5 * d.at_apex}};
  const double perimeter = d.at_apex + d.at_start + d.at_end;
  // Heron: 16 area^2 = perimeter * product of the excesses; height = 2 area / base.
  const double height = std::sqrt(perimeter * d.at_apex * d.at_start * d.at_end) / (2 * base);
  // (p^2 - q^2) / (2 b) with p - q = (at_start - at_end) / 2 and p + q = b + at_apex.
  const double x = (d.at_start - d.at_end) * (base + d.at_apex) / (4 * base);
  return {base, {x, height}};
}

/// Paper Fig. 8: the left group's triangle (apex up) and the right group's
/// (apex down), each already scaled by its group's total weight, added: base
/// lengths and apex positions are averaged, so the apex of a blend between
/// mirrored triangles passes through the base line.
inline Local_triangle mix_sides(const Excess_sums& left, const Excess_sums& right) {
  const Local_triangle l = upper_triangle(left), r = upper_triangle(right);
  return {l.base + r.base, {l.apex.x + r.apex.x, l.apex.y - r.apex.y}};
}

/// The per-shape data of one triangle, one entry per shape in each array.
struct Triangle_columns {
  const double* at_apex;
  const double* at_start;
  const double* at_end;
  const double* angle;  ///< relative angle of the base edge
  const unsigned char* apex_left;
};

/// The blended triangle and its blended relative angle.
struct Blended_triangle {
  Local_triangle shape;
  double angle = 0.0;
};

/// Blends the triangles of `n` shapes with the normalised weights `w`.
/// The angles are averaged around the heaviest shape's (the first on a tie),
/// phi_ref + sum_s w_s wrap(phi_s - phi_ref), so angles near +-pi do not cancel.
inline Blended_triangle blend_triangle(std::size_t n, const double* w, const Triangle_columns& c) {
  std::size_t ref = 0;
  for (std::size_t s = 1; s < n; ++s)
    if (w[s] > w[ref]) ref = s;
  const double ref_angle = c.angle[ref];
  Excess_sums left, right;
  double turn = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    const double wl = c.apex_left[s] ? w[s] : 0.0, wr = w[s] - wl;
    left.at_apex += wl * c.at_apex[s];
    left.at_start += wl * c.at_start[s];
    left.at_end += wl * c.at_end[s];
    right.at_apex += wr * c.at_apex[s];
    right.at_start += wr * c.at_start[s];
    right.at_end += wr * c.at_end[s];
    turn += w[s] * wrap_angle(c.angle[s] - ref_angle);
  }
  return {mix_sides(left, right), ref_angle + turn};
}

}  // namespace internal
}  // namespace polyblend

#endif
