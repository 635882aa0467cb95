// polyblend: arc-length resampling of outlines (numeric, no CGAL).
#ifndef POLYBLEND_RESAMPLE_H
#define POLYBLEND_RESAMPLE_H

#include <polyblend/Point_2d.h>

#include <cstddef>

namespace polyblend {

/// `n` points equally spaced by arc length along the closed outline of
/// `polygon`, the first at vertex 0. The result need not be simple; it is
/// meant for measurements (such as d_max), not as a shape to blend.
Polygon_2d resample_by_arc_length(const Polygon_2d& polygon, std::size_t n);

}  // namespace polyblend

#endif
