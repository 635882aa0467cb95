// polyblend internals: the end of a repaired frame. The last resort, when
// the level changes could not keep the polygon simple, and then the return
// of every vertex to where the plain blend put it, as far as the polygon
// stays simple (doc/blending.md, "Self-intersection repair").
#ifndef POLYBLEND_SRC_BLEND_REPAIR_FINISH_H
#define POLYBLEND_SRC_BLEND_REPAIR_FINISH_H

#include "blend/repair/Indexed_ring.h"
#include "blend/repair/Pull_back.h"

#include <polyblend/base/Point_2d.h>

#include <cstddef>
#include <vector>

namespace polyblend {
struct Repair_report;
}

namespace polyblend::internal::repair {

/// When the ring is not simple (forced drops broke it, or a pull-back whose
/// fallback was not simple either), a part of it around the edges that meet
/// is pulled toward the same vertices of `shape` (the heaviest shape's
/// points by vertex id), fitted to them by the least-squares similarity:
/// the vertices within `reach` steps along the ring of those edges (seeded
/// by `crossing`), the reach doubling until the polygon with that part at
/// the fitted shape is simple. With the whole polygon it is: the
/// construction made every level polygon of every shape simple. Then the
/// part moves from the fitted shape toward its blended place as far as the
/// polygon stays simple. The ring's indexes are not updated (the return
/// rebuilds them). Returns whether the polygon is simple (exact sweep).
bool pull_toward_shape(Indexed_ring& ring, const Polygon_2d& shape, const std::vector<Vertex_id>& crossing,
                       Repair_report& report);

/// From the repaired ring, and from the linear blend `linear` (by vertex
/// id) rigidly fitted to the unrepaired polygon if that is simple, every
/// vertex goes to its position in `unrepaired` (a Blender state) but for
/// those around the edges that would meet there, pulled back by `pull`: the
/// start whose return ends closer to the unrepaired polygon (sum of squared
/// distances) wins. The fitted linear blend is the better start where the
/// pull-backs bent whole strokes; the repaired ring where the linear blend
/// is far from the hierarchical one. An unrepaired polygon that left the
/// doubles' range keeps the repaired one. Returns the vertices left short
/// of the unrepaired polygon.
std::size_t return_to_unrepaired(Indexed_ring& ring, Pull_back& pull, const double* unrepaired, const Point_2d* linear);

}  // namespace polyblend::internal::repair

#endif
