/// \file
/// Blending many polygonal shapes through compatible hierarchies
/// of triangles. The umbrella header: every public package.
#ifndef POLYBLEND_POLYBLEND_H
#define POLYBLEND_POLYBLEND_H

// The numeric world (polyblend::numeric).
#include <polyblend/numeric.h>
// The exact construction and its verification (polyblend::polyblend).
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/hierarchy/Compatible_hierarchy_traits_2.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
// Where the two worlds meet.
#include <polyblend/handover.h>
// The front door.
#include <polyblend/morph.h>
// Pictures (polyblend::pictures).
#include <polyblend/pictures/png.h>
#include <polyblend/pictures/svg.h>

/// Everything of polyblend: the exact construction (kernel points, CGAL
/// predicates), the numeric blend (Point_2d, no CGAL), file input and output
/// and pictures. Names in `polyblend::internal` are not part of the interface.
namespace polyblend {}

#endif
