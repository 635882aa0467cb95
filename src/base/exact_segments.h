// polyblend internals: exact predicates on double points, for the checks of
// the numeric stage. A double filter decides most; the rest are decided
// exactly in expansion arithmetic or, for extreme magnitudes, in integers,
// so that the numeric stage needs no CGAL.
#ifndef POLYBLEND_INTERNAL_EXACT_SEGMENTS_H
#define POLYBLEND_INTERNAL_EXACT_SEGMENTS_H

#include <polyblend/base/Point_2d.h>

namespace polyblend {
namespace internal {

/// The sign of the turn a -> b -> c: 1 left, -1 right, 0 collinear.
int orientation(const Point_2d& a, const Point_2d& b, const Point_2d& c);

/// Whether q lies inside `ring`, exactly; q must not lie on the ring.
bool inside_ring(const Point_2d& q, const Polygon_2d& ring);

/// Whether the edges a -> b and c -> d of one polygon meet anywhere but at
/// the vertex that consecutive edges share: `b_is_c` when c -> d follows
/// a -> b in the polygon, `d_is_a` when a -> b follows c -> d (both: the two
/// edges of a 2-gon, which always meet). Consecutive edges meet when they
/// fold back onto each other.
bool polygon_edges_meet(const Point_2d& a, const Point_2d& b, const Point_2d& c, const Point_2d& d, bool b_is_c,
                        bool d_is_a);

}  // namespace internal
}  // namespace polyblend

#endif
