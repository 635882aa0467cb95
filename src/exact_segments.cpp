#include <polyblend/internal/exact_segments.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace polyblend {
namespace internal {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

Point point(const Point_2d& p) { return Point(p.x, p.y); }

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
  if (b_is_c) return folds_back(point(a), point(b), point(d));
  if (d_is_a) return folds_back(point(c), point(d), point(b));
  return CGAL::do_intersect(Kernel::Segment_2(point(a), point(b)), Kernel::Segment_2(point(c), point(d)));
}

}  // namespace internal
}  // namespace polyblend
