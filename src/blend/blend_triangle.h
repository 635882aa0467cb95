// polyblend internal: one triangle of the blend in its local frame, and the
// measurements of a shape's triangle it starts from. Two blends share the
// frame: the base runs from (-base/2, 0) to (base/2, 0).
//
// The frame blend (the default, doc/blending.md) averages the base length
// and the apex's coordinates along and across the base. It is linear in the
// apex, so it keeps areas where the paper's blend swells them, and the
// signed coordinate across the base needs no side groups: an apex that
// crosses the base line moves the blend continuously.
//
// The paper's blend (6.2) averages edge lengths. A triangle (u, v, w) with
// base u -> w is kept as its three triangle inequality excesses rather than
// as its side lengths b, p, q:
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

#include <polyblend/base/Point_2d.h>
#include <polyblend/base/numbers.h>

#include <cmath>
#include <cstddef>

namespace polyblend {
namespace internal {

/// The blend formulas below are templates over the number type V: double
/// for one triangle (the tests), or lanes that hold the same quantity of two
/// triangles side by side (the frame, src/blend/Blender.cpp and src/blend/Lanes.h). Lanes
/// provide the same operations, a comparison gives a lane mask, `select`
/// picks by it; both compute the same results.
inline double select(bool c, double a, double b) { return c ? a : b; }
/// `a` where `c` holds, else 0.
inline double where(bool c, double a) { return c ? a : 0.0; }
/// 0 where `c` holds, else `a`.
inline double where_not(bool c, double a) { return c ? 0.0 : a; }

/// `a` wrapped to (-pi, pi]. One step only: `a` must lie in (-3 pi, 3 pi],
/// as the sum or difference of two wrapped angles does. A selection among
/// candidates computed beforehand: lanes evaluate it without branches, and
/// the placed directions, a chain of wraps, wait on few operations.
template <class V>
inline V wrap_angle(V a) {
  return select(a > pi, a - 2 * pi, select(a <= -pi, a + 2 * pi, a));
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

/// One shape's triangle (u, v, w) as the blends use it.
struct Triangle_measure {
  double at_apex = 0.0;     ///< p + q - b
  double at_start = 0.0;    ///< b + p - q
  double at_end = 0.0;      ///< b + q - p
  bool apex_left = true;    ///< v left of u -> w, or on its line
  double base_angle = 0.0;  ///< direction of u -> w, in [-pi, pi]
  double base = 0.0;        ///< b = |w - u|
  double apex_x = 0.0;      ///< v - (u + w) / 2 along u -> w
  double apex_y = 0.0;      ///< v - (u + w) / 2 across u -> w, positive to the left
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
  m.base = b;
  // From the midpoint, not from u: the frame's origin, and half the
  // cancellation when the apex is near it.
  const Point_2d mv{v.x - 0.5 * (u.x + w.x), v.y - 0.5 * (u.y + w.y)};
  m.apex_x = b > 0 ? (mv.x * uw.x + mv.y * uw.y) / b : 0.0;
  m.apex_y = b > 0 ? (uw.x * mv.y - uw.y * mv.x) / b : 0.0;
  return m;
}

/// Weighted sums of the excesses of the triangles of one side group.
template <class V>
struct Excess_sums {
  V at_apex = 0.0;
  V at_start = 0.0;
  V at_end = 0.0;
};

/// A vector (x, y).
template <class V>
struct Offset {
  V x = 0.0;
  V y = 0.0;
};

/// A triangle in its local frame: the base runs from (-base/2, 0) to
/// (base/2, 0), the apex is at `apex`.
template <class V>
struct Local_shape {
  V base = 0.0;
  Offset<V> apex;
};

/// The triangle with the excesses `d`, apex above the base, given its base
/// length, whether that is 0, and a quarter of its reciprocal (of 1 when
/// flat). Every formula is homogeneous of degree 1, so unnormalised sums of
/// total weight W give the group's average triangle scaled by W, and an
/// empty group gives zero. A base of 0 (both base excesses 0) puts the apex
/// at half the apex excess: the Heron height and the apex x are 0 then.
template <class V, class Mask>
inline Local_shape<V> upper_triangle(const Excess_sums<V>& d, V base, Mask flat, V quarter_reciprocal) {
  using std::sqrt;
  const V perimeter = d.at_apex + d.at_start + d.at_end;
  // Heron: 16 area^2 = perimeter * product of the excesses; height = 2 area / base.
  const V height = sqrt(perimeter * d.at_apex * d.at_start * d.at_end) * (2.0 * quarter_reciprocal);
  // (p^2 - q^2) / (2 b) with p - q = (at_start - at_end) / 2 and p + q = b + at_apex.
  const V x = (d.at_start - d.at_end) * (base + d.at_apex) * quarter_reciprocal;
  return {base, {x, height + where(flat, 0.5 * d.at_apex)}};
}

/// Paper Fig. 8: the left group's triangle (apex up) and the right group's
/// (apex down), each already scaled by its group's total weight, added: base
/// lengths and apex positions are averaged, so the apex of a blend between
/// mirrored triangles passes through the base line. A flat base divides by 1
/// instead, without a branch.
template <class V>
inline Local_shape<V> mix_sides(const Excess_sums<V>& left, const Excess_sums<V>& right) {
  const V base_l = 0.5 * (left.at_start + left.at_end), base_r = 0.5 * (right.at_start + right.at_end);
  const auto flat_l = base_l == V(0.0), flat_r = base_r == V(0.0);
  const V divisor_l = base_l + where(flat_l, V(1.0)), divisor_r = base_r + where(flat_r, V(1.0));
  // One division serves both groups: 1 / b_l = b_r / (b_l b_r) and vice versa.
  const V quarter = 0.25 / (divisor_l * divisor_r);
  const Local_shape<V> l = upper_triangle(left, base_l, flat_l, quarter * divisor_r);
  const Local_shape<V> r = upper_triangle(right, base_r, flat_r, quarter * divisor_l);
  return {l.base + r.base, {l.apex.x + r.apex.x, l.apex.y - r.apex.y}};
}

/// The data of one shape's triangle: its normalised weight, whether its apex
/// is left of the base (or on its line), its excesses and its relative angle.
template <class V, class Mask>
struct Shape_sample {
  V weight;
  Mask left;
  V at_apex, at_start, at_end, angle;
};

/// The data of one shape's triangle for the frame blend: its normalised
/// weight, base length, apex coordinates and relative angle.
template <class V>
struct Frame_sample {
  V weight;
  V base, apex_x, apex_y, angle;
};

/// A blended triangle and its blended relative angle.
template <class V>
struct Blended {
  Local_shape<V> shape;
  V angle = 0.0;
};

/// The heaviest of `n` shapes with the weights w[0], w[stride], ... (the
/// first on a tie): the blend averages the angles around its angle.
inline std::size_t heaviest_shape(std::size_t n, const double* w, std::size_t stride = 1) {
  std::size_t heaviest = 0;
  for (std::size_t s = 1; s < n; ++s)
    if (w[s * stride] > w[heaviest * stride]) heaviest = s;
  return heaviest;
}

/// w wrap(phi - phi_ref), the term of one shape in a blended angle; with
/// `wrap` false the caller knows that phi - phi_ref lies in (-pi, pi].
template <bool wrap, class V>
inline V weighted_turn(V weight, V angle, V ref_angle) {
  if constexpr (wrap) return weight * wrap_angle(angle - ref_angle);
  return weight * (angle - ref_angle);
}

/// Blends the triangles of `n` shapes, `sample(s)` giving shape s. The
/// angles are averaged around the angle phi_ref of the heaviest shape,
/// phi_ref + sum_s w_s wrap(phi_s - phi_ref), so that angles near +-pi do not
/// cancel. `n` may be a compile-time constant, which unrolls the loop. With
/// `wrap` false the caller knows that no difference phi_s - phi_ref leaves
/// (-pi, pi], so wrapping it would not change it.
template <bool wrap = true, class V, class Count, class Sample>
inline Blended<V> blend_samples(Count n, const Sample& sample, V ref_angle) {
  // The terms of one shape; the sums start with those of shape 0.
  struct Terms {
    Excess_sums<V> left, right;
    V turn;
  };
  const auto terms = [&](std::size_t s) {
    const auto x = sample(s);
    const V apex = x.weight * x.at_apex, start = x.weight * x.at_start, end = x.weight * x.at_end;
    return Terms{{where(x.left, apex), where(x.left, start), where(x.left, end)},
                 {where_not(x.left, apex), where_not(x.left, start), where_not(x.left, end)},
                 weighted_turn<wrap>(x.weight, x.angle, ref_angle)};
  };
  Terms sum = terms(0);
  for (std::size_t s = 1; s < n; ++s) {
    const Terms t = terms(s);
    sum.left.at_apex += t.left.at_apex;
    sum.left.at_start += t.left.at_start;
    sum.left.at_end += t.left.at_end;
    sum.right.at_apex += t.right.at_apex;
    sum.right.at_start += t.right.at_start;
    sum.right.at_end += t.right.at_end;
    sum.turn += t.turn;
  }
  return {mix_sides(sum.left, sum.right), ref_angle + sum.turn};
}

/// The angle phi_ref + sum_s w_s wrap(phi_s - phi_ref) of `blend_samples`,
/// for the frame blend: base length and apex coordinates are weighted means.
template <bool wrap = true, class V, class Count, class Sample>
inline Blended<V> blend_frame_samples(Count n, const Sample& sample, V ref_angle) {
  const auto turn = [&](const Frame_sample<V>& x) { return weighted_turn<wrap>(x.weight, x.angle, ref_angle); };
  const Frame_sample<V> first = sample(0);
  Blended<V> sum{{first.weight * first.base, {first.weight * first.apex_x, first.weight * first.apex_y}}, turn(first)};
  for (std::size_t s = 1; s < n; ++s) {
    const Frame_sample<V> x = sample(s);
    sum.shape.base += x.weight * x.base;
    sum.shape.apex.x += x.weight * x.apex_x;
    sum.shape.apex.y += x.weight * x.apex_y;
    sum.angle += turn(x);
  }
  sum.angle += ref_angle;
  return sum;
}

}  // namespace internal
}  // namespace polyblend

#endif
