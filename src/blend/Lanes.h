// polyblend private: two doubles side by side, the number type of the blend
// formulas (src/blend/blend_triangle.h) in the Blender. The frame blends and
// turns two slots at a time, and moves points as (x, y) pairs; where the
// processor has AVX2 it turns four at a time, in Wide_lanes.
//
// On x86-64 the lanes are one SSE2 register (every x86-64 processor has
// SSE2); elsewhere, or with POLYBLEND_PORTABLE_LANES defined, they are two
// doubles that the compiler may vectorise as it can. All give the same
// results: each operation is the IEEE operation lane by lane.
//
// Loads and stores are aligned, so that loads fold into the arithmetic: the
// frame buffers come from the allocator, 16-byte aligned on x86-64, and are
// addressed at even indices or as Point_2d.
#ifndef POLYBLEND_SRC_LANES_H
#define POLYBLEND_SRC_LANES_H

#include <polyblend/base/Point_2d.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__) && !defined(POLYBLEND_PORTABLE_LANES)
#define POLYBLEND_SSE2_LANES 1
#include <emmintrin.h>
#endif

namespace polyblend {
namespace internal {

#if POLYBLEND_SSE2_LANES

class Lanes {
 public:
  static constexpr std::size_t width = 2;
  Lanes(double x) : v_(_mm_set1_pd(x)) {}  // implicit: constants mix with lanes
  Lanes(double low, double high) : v_(_mm_set_pd(high, low)) {}
  explicit Lanes(__m128d v) : v_(v) {}
  static Lanes load(const double* p) { return Lanes(_mm_load_pd(p)); }
  static Lanes load(const Point_2d& p) { return load(&p.x); }
  void store(double* p) const { _mm_store_pd(p, v_); }
  void store(Point_2d& p) const { store(&p.x); }
  Point_2d point() const {
    Point_2d p;
    store(p);
    return p;
  }
  double low() const { return _mm_cvtsd_f64(v_); }
  double high() const { return _mm_cvtsd_f64(_mm_unpackhi_pd(v_, v_)); }
  __m128d v() const { return v_; }
  Lanes& operator+=(Lanes b) {
    v_ = _mm_add_pd(v_, b.v_);
    return *this;
  }

 private:
  __m128d v_;
};

/// All bits set in a lane where a comparison holds, none where not.
struct Lane_mask {
  static Lane_mask load(const std::uint64_t* p) {
    return {_mm_castsi128_pd(_mm_load_si128(reinterpret_cast<const __m128i*>(p)))};
  }
  __m128d m;
};

inline Lanes operator+(Lanes a, Lanes b) { return Lanes(_mm_add_pd(a.v(), b.v())); }
inline Lanes operator-(Lanes a, Lanes b) { return Lanes(_mm_sub_pd(a.v(), b.v())); }
inline Lanes operator*(Lanes a, Lanes b) { return Lanes(_mm_mul_pd(a.v(), b.v())); }
inline Lanes operator/(Lanes a, Lanes b) { return Lanes(_mm_div_pd(a.v(), b.v())); }
inline Lane_mask operator>(Lanes a, Lanes b) { return {_mm_cmpgt_pd(a.v(), b.v())}; }
inline Lane_mask operator<=(Lanes a, Lanes b) { return {_mm_cmple_pd(a.v(), b.v())}; }
inline Lane_mask operator==(Lanes a, Lanes b) { return {_mm_cmpeq_pd(a.v(), b.v())}; }
inline Lane_mask operator!=(Lanes a, Lanes b) { return {_mm_cmpneq_pd(a.v(), b.v())}; }
inline Lanes select(Lane_mask c, Lanes a, Lanes b) {
  return Lanes(_mm_or_pd(_mm_and_pd(c.m, a.v()), _mm_andnot_pd(c.m, b.v())));
}
inline Lanes where(Lane_mask c, Lanes a) { return Lanes(_mm_and_pd(c.m, a.v())); }
inline Lanes where_not(Lane_mask c, Lanes a) { return Lanes(_mm_andnot_pd(c.m, a.v())); }
inline Lanes sqrt(Lanes a) { return Lanes(_mm_sqrt_pd(a.v())); }
/// -a where `c` holds, a elsewhere.
inline Lanes negate_where(Lane_mask c, Lanes a) { return Lanes(_mm_xor_pd(a.v(), _mm_and_pd(c.m, _mm_set1_pd(-0.0)))); }
/// 0.5 with the sign of a.
inline Lanes signed_half(Lanes a) { return Lanes(_mm_or_pd(_mm_and_pd(a.v(), _mm_set1_pd(-0.0)), _mm_set1_pd(0.5))); }
/// Rounded toward zero to an integer; |a| < 2^31.
inline Lanes truncated(Lanes a) { return Lanes(_mm_cvtepi32_pd(_mm_cvttpd_epi32(a.v()))); }
/// The lanes in the other order.
inline Lanes swapped(Lanes a) { return Lanes(_mm_shuffle_pd(a.v(), a.v(), 1)); }
/// The slot pairs (x[0], y[0]) and (x[1], y[1]) as points.
inline void store_points(Lanes x, Lanes y, Point_2d* out) {
  Lanes(_mm_unpacklo_pd(x.v(), y.v())).store(out[0]);
  Lanes(_mm_unpackhi_pd(x.v(), y.v())).store(out[1]);
}

#else

class Lanes {
 public:
  static constexpr std::size_t width = 2;
  Lanes(double x) : v_{x, x} {}  // implicit: constants mix with lanes
  Lanes(double low, double high) : v_{low, high} {}
  static Lanes load(const double* p) { return {p[0], p[1]}; }
  static Lanes load(const Point_2d& p) { return {p.x, p.y}; }
  void store(double* p) const { p[0] = v_[0], p[1] = v_[1]; }
  void store(Point_2d& p) const { p = {v_[0], v_[1]}; }
  Point_2d point() const { return {v_[0], v_[1]}; }
  double low() const { return v_[0]; }
  double high() const { return v_[1]; }
  double operator[](int i) const { return v_[i]; }
  Lanes& operator+=(Lanes b) {
    v_[0] += b.v_[0], v_[1] += b.v_[1];
    return *this;
  }

 private:
  double v_[2];
};

/// Whether a comparison holds, per lane.
struct Lane_mask {
  static Lane_mask load(const std::uint64_t* p) { return {{p[0] != 0, p[1] != 0}}; }
  bool m[2];
};

template <class Op>
inline Lanes lanewise(Lanes a, Lanes b, Op op) {
  return {op(a[0], b[0]), op(a[1], b[1])};
}
template <class Op>
inline Lane_mask compare(Lanes a, Lanes b, Op op) {
  return {{op(a[0], b[0]), op(a[1], b[1])}};
}

inline Lanes operator+(Lanes a, Lanes b) {
  return lanewise(a, b, [](double x, double y) { return x + y; });
}
inline Lanes operator-(Lanes a, Lanes b) {
  return lanewise(a, b, [](double x, double y) { return x - y; });
}
inline Lanes operator*(Lanes a, Lanes b) {
  return lanewise(a, b, [](double x, double y) { return x * y; });
}
inline Lanes operator/(Lanes a, Lanes b) {
  return lanewise(a, b, [](double x, double y) { return x / y; });
}
inline Lane_mask operator>(Lanes a, Lanes b) {
  return compare(a, b, [](double x, double y) { return x > y; });
}
inline Lane_mask operator<=(Lanes a, Lanes b) {
  return compare(a, b, [](double x, double y) { return x <= y; });
}
inline Lane_mask operator==(Lanes a, Lanes b) {
  return compare(a, b, [](double x, double y) { return x == y; });
}
inline Lane_mask operator!=(Lanes a, Lanes b) {
  return compare(a, b, [](double x, double y) { return x != y; });
}
inline Lanes select(Lane_mask c, Lanes a, Lanes b) { return {c.m[0] ? a[0] : b[0], c.m[1] ? a[1] : b[1]}; }
/// a where `c` holds, +0 elsewhere (as the SSE2 lanes' bit masks give).
inline Lanes where(Lane_mask c, Lanes a) { return select(c, a, 0.0); }
inline Lanes where_not(Lane_mask c, Lanes a) { return select(c, 0.0, a); }
inline Lanes sqrt(Lanes a) { return {std::sqrt(a[0]), std::sqrt(a[1])}; }
/// -a where `c` holds, a elsewhere.
inline Lanes negate_where(Lane_mask c, Lanes a) { return {c.m[0] ? -a[0] : a[0], c.m[1] ? -a[1] : a[1]}; }
/// 0.5 with the sign of a.
inline Lanes signed_half(Lanes a) { return {std::copysign(0.5, a[0]), std::copysign(0.5, a[1])}; }
/// Rounded toward zero to an integer; |a| < 2^31.
inline Lanes truncated(Lanes a) {
  return {static_cast<double>(static_cast<std::int32_t>(a[0])), static_cast<double>(static_cast<std::int32_t>(a[1]))};
}
/// The lanes in the other order.
inline Lanes swapped(Lanes a) { return {a[1], a[0]}; }
/// The slot pairs (x[0], y[0]) and (x[1], y[1]) as points.
inline void store_points(Lanes x, Lanes y, Point_2d* out) {
  out[0] = {x[0], y[0]};
  out[1] = {x[1], y[1]};
}

#endif

#if POLYBLEND_SSE2_LANES && defined(__GNUC__)
#define POLYBLEND_WIDE_LANES 1

/// Four doubles as one vector of the compiler's, for the frame's turning of
/// four slots at a time (Blender.cpp) where the processor has AVX2: in a
/// function compiled for it (`target("avx2")`) they are one 256-bit
/// register, elsewhere two SSE2 registers. They are not intrinsics, so code
/// that uses them is correct on any x86-64 processor whether or not it is
/// inlined where AVX2 is on; each operation is the IEEE operation lane by
/// lane, as for Lanes.
class Wide_lanes {
 public:
  using Vector = double __attribute__((vector_size(32)));
  static constexpr std::size_t width = 4;
  Wide_lanes(double x) : v_{x, x, x, x} {}  // implicit: constants mix with lanes
  explicit Wide_lanes(Vector v) : v_(v) {}
  static Wide_lanes load(const double* p) {
    Vector v;
    std::memcpy(&v, p, sizeof v);
    return Wide_lanes(v);
  }
  Vector v() const { return v_; }
  double operator[](int i) const { return v_[i]; }

 private:
  Vector v_;
};

/// All bits set in a lane where a comparison holds, none where not.
struct Wide_mask {
  using Vector = std::int64_t __attribute__((vector_size(32)));
  Vector m;
};

inline Wide_mask::Vector bits(Wide_lanes a) {
  Wide_mask::Vector b;
  const Wide_lanes::Vector v = a.v();
  std::memcpy(&b, &v, sizeof b);
  return b;
}
inline Wide_lanes from_bits(Wide_mask::Vector b) {
  Wide_lanes::Vector v;
  std::memcpy(&v, &b, sizeof v);
  return Wide_lanes(v);
}
inline Wide_lanes operator+(Wide_lanes a, Wide_lanes b) { return Wide_lanes(a.v() + b.v()); }
inline Wide_lanes operator-(Wide_lanes a, Wide_lanes b) { return Wide_lanes(a.v() - b.v()); }
inline Wide_lanes operator*(Wide_lanes a, Wide_lanes b) { return Wide_lanes(a.v() * b.v()); }
inline Wide_mask operator!=(Wide_lanes a, Wide_lanes b) { return {a.v() != b.v()}; }
/// -a where `c` holds, a elsewhere.
inline Wide_lanes negate_where(Wide_mask c, Wide_lanes a) { return from_bits(bits(a) ^ (c.m & bits(-0.0))); }
/// 0.5 with the sign of a.
inline Wide_lanes signed_half(Wide_lanes a) { return from_bits((bits(a) & bits(-0.0)) | bits(0.5)); }
/// Rounded toward zero to an integer; |a| < 2^31.
inline Wide_lanes truncated(Wide_lanes a) {
  using Integers = std::int32_t __attribute__((vector_size(16)));
  return Wide_lanes(__builtin_convertvector(__builtin_convertvector(a.v(), Integers), Wide_lanes::Vector));
}
/// The slot quadruples (x[i], y[i]) as points.
inline void store_points(Wide_lanes x, Wide_lanes y, Point_2d* out) {
  for (int i = 0; i < 4; ++i) out[i] = {x[i], y[i]};
}

#endif

}  // namespace internal
}  // namespace polyblend

#endif
