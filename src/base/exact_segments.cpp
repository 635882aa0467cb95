#include "base/exact_segments.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

namespace polyblend {
namespace internal {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

Point point(const Point_2d& p) { return Point(p.x, p.y); }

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

// Whether c and d lie strictly on one side of the line a b, for certain.
bool certainly_on_one_side(const Point_2d& a, const Point_2d& b, const Point_2d& c, const Point_2d& d) {
  const int oc = certain_orientation(a, b, c);
  return oc != 2 && oc == certain_orientation(a, b, d);
}

// Consecutive edges a -> b -> c meet beyond b when c lies on the line of a b
// and not strictly beyond b.
bool folds_back(const Point& a, const Point& b, const Point& c) {
  return CGAL::collinear(a, b, c) && !CGAL::collinear_are_strictly_ordered_along_line(a, b, c);
}

}  // namespace

int orientation(const Point_2d& a, const Point_2d& b, const Point_2d& c) {
  return static_cast<int>(CGAL::orientation(point(a), point(b), point(c)));
}

bool polygon_edges_meet(const Point_2d& a, const Point_2d& b, const Point_2d& c, const Point_2d& d, bool b_is_c,
                        bool d_is_a) {
  if (b_is_c && d_is_a) return true;
  if (b_is_c) return certain_orientation(a, b, d) == 2 && folds_back(point(a), point(b), point(d));
  if (d_is_a) return certain_orientation(c, d, b) == 2 && folds_back(point(c), point(d), point(b));
  if (certainly_on_one_side(a, b, c, d) || certainly_on_one_side(c, d, a, b)) return false;
  return CGAL::do_intersect(Kernel::Segment_2(point(a), point(b)), Kernel::Segment_2(point(c), point(d)));
}

}  // namespace internal
}  // namespace polyblend
