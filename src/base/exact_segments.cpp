#include "base/exact_segments.h"

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>

namespace polyblend {
namespace internal {

namespace {

// The sign of the turn a -> b -> c when double arithmetic decides it for
// certain (Shewchuk's first error bound), 2 when it cannot: most tests of a
// sweep are far from degenerate, and this saves them the exact predicate.
int certain_orientation(const Point_2d& a, const Point_2d& b, const Point_2d& c) {
  const double left = (b.x - a.x) * (c.y - a.y), right = (b.y - a.y) * (c.x - a.x);
  const double det = left - right, bound = 3.3306690738754716e-16 * (std::fabs(left) + std::fabs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return 2;
}

// A sum of doubles kept exactly as a nonoverlapping expansion, smallest
// component first (Shewchuk, "Adaptive precision floating-point arithmetic
// and fast robust geometric predicates", 1997): its sign is its largest
// component's.
class Expansion {
 public:
  void add(double b) {
    int kept = 0;
    double q = b;
    for (int i = 0; i < size_; ++i) {
      const double sum = q + component_[i], b_virtual = sum - q, a_virtual = sum - b_virtual;
      const double error = (q - a_virtual) + (component_[i] - b_virtual);
      q = sum;
      if (error != 0.0) component_[kept++] = error;
    }
    if (q != 0.0) component_[kept++] = q;
    size_ = kept;
  }
  // Adds x * y, exactly: the fused multiply-add gives the product's rounding
  // error exactly, whatever the compiler contracts elsewhere.
  void add_product(double x, double y) {
    const double p = x * y;
    add(std::fma(x, y, -p));
    add(p);
  }
  int sign() const { return size_ == 0 ? 0 : (component_[size_ - 1] > 0.0 ? 1 : -1); }

 private:
  double component_[12] = {};
  int size_ = 0;
};

// Whether every coordinate is zero or of a magnitude whose products, and
// their rounding errors, are normal doubles: then the expansion is exact.
bool within_expansion_range(std::initializer_list<double> coordinates) {
  return std::all_of(coordinates.begin(), coordinates.end(), [](double v) {
    const double m = std::fabs(v);
    return m == 0.0 || (m >= 0x1p-400 && m <= 0x1p400);
  });
}

// x * 2^1074 as an integer: every finite double is one after that scaling.
boost::multiprecision::cpp_int scaled_integer(double x) {
  int exponent = 0;
  const auto mantissa = static_cast<std::int64_t>(std::ldexp(std::frexp(x, &exponent), 53));
  const int shift = exponent - 53 + 1074;
  boost::multiprecision::cpp_int value = mantissa;
  if (shift >= 0) return value << shift;
  return value / (std::int64_t{1} << -shift);  // a subnormal's mantissa ends in that many zero bits
}

int exact_orientation(const Point_2d& a, const Point_2d& b, const Point_2d& c) {
  // det = (b - a) x (c - a), expanded into products of the coordinates themselves.
  if (within_expansion_range({a.x, a.y, b.x, b.y, c.x, c.y})) {
    Expansion det;
    det.add_product(b.x, c.y);
    det.add_product(-b.x, a.y);
    det.add_product(-a.x, c.y);
    det.add_product(-b.y, c.x);
    det.add_product(b.y, a.x);
    det.add_product(a.y, c.x);
    return det.sign();
  }
  using boost::multiprecision::cpp_int;
  const cpp_int ax = scaled_integer(a.x), ay = scaled_integer(a.y);
  const cpp_int det =
      (scaled_integer(b.x) - ax) * (scaled_integer(c.y) - ay) - (scaled_integer(b.y) - ay) * (scaled_integer(c.x) - ax);
  return det.sign();
}

bool lexicographically_less(const Point_2d& p, const Point_2d& q) { return p.x < q.x || (p.x == q.x && p.y < q.y); }

// Whether q lies strictly between p and r, for collinear p, q, r.
bool strictly_ordered_along_line(const Point_2d& p, const Point_2d& q, const Point_2d& r) {
  if (p.x < q.x) return q.x < r.x;
  if (q.x < p.x) return r.x < q.x;
  if (p.y < q.y) return q.y < r.y;
  if (q.y < p.y) return r.y < q.y;
  return false;
}

// Consecutive edges a -> b -> c meet beyond b when c lies on the line of a b
// and not strictly beyond b.
bool folds_back(const Point_2d& a, const Point_2d& b, const Point_2d& c) {
  return orientation(a, b, c) == 0 && !strictly_ordered_along_line(a, b, c);
}

// Whether the closed segments a b and c d share a point.
bool segments_meet(const Point_2d& a, const Point_2d& b, const Point_2d& c, const Point_2d& d) {
  const int abc = orientation(a, b, c), abd = orientation(a, b, d);
  if (abc * abd > 0) return false;
  const int cda = orientation(c, d, a), cdb = orientation(c, d, b);
  if (cda * cdb > 0) return false;
  if (abc != 0 || abd != 0 || cda != 0 || cdb != 0) return true;
  // Collinear: the order along the line is the lexicographic one.
  const auto [ab_low, ab_high] = std::minmax(a, b, lexicographically_less);
  const auto [cd_low, cd_high] = std::minmax(c, d, lexicographically_less);
  return !lexicographically_less(ab_high, cd_low) && !lexicographically_less(cd_high, ab_low);
}

// Whether c and d lie strictly on one side of the line a b, for certain.
bool certainly_on_one_side(const Point_2d& a, const Point_2d& b, const Point_2d& c, const Point_2d& d) {
  const int oc = certain_orientation(a, b, c);
  return oc != 2 && oc == certain_orientation(a, b, d);
}

}  // namespace

int orientation(const Point_2d& a, const Point_2d& b, const Point_2d& c) {
  const int certain = certain_orientation(a, b, c);
  return certain != 2 ? certain : exact_orientation(a, b, c);
}

// Whether q lies inside the ring, q not on it: the parity of the ring's
// crossings of the ray from q toward +x. An edge crosses it when its ends
// lie on either side of the line y = q.y, one end counted as above when on
// it, and q lies to the left of the edge taken upward; both are exact.
bool inside_ring(const Point_2d& q, const Polygon_2d& ring) {
  bool inside = false;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Point_2d &a = ring[i], &b = ring[(i + 1) % n];
    if ((a.y > q.y) == (b.y > q.y)) continue;
    const int side = orientation(a, b, q);
    if (b.y > a.y ? side > 0 : side < 0) inside = !inside;
  }
  return inside;
}

bool polygon_edges_meet(const Point_2d& a, const Point_2d& b, const Point_2d& c, const Point_2d& d, bool b_is_c,
                        bool d_is_a) {
  if (b_is_c && d_is_a) return true;
  if (b_is_c) return certain_orientation(a, b, d) == 2 && folds_back(a, b, d);
  if (d_is_a) return certain_orientation(c, d, b) == 2 && folds_back(c, d, b);
  if (certainly_on_one_side(a, b, c, d) || certainly_on_one_side(c, d, a, b)) return false;
  return segments_meet(a, b, c, d);
}

}  // namespace internal
}  // namespace polyblend
