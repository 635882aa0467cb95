/// \file
/// Blending many polygonal shapes through compatible hierarchies
/// of triangles. The umbrella header: every public package.
#ifndef POLYBLEND_POLYBLEND_H
#define POLYBLEND_POLYBLEND_H

#include <polyblend/Blender.h>
#include <polyblend/Compatible_hierarchy_2.h>
#include <polyblend/check_simple.h>
#include <polyblend/Compatible_hierarchy_traits_2.h>
#include <polyblend/Error.h>
#include <polyblend/Hierarchy_topology.h>
#include <polyblend/Invalid_input.h>
#include <polyblend/Numeric_hierarchy.h>
#include <polyblend/Point_2d.h>
#include <polyblend/Turning_function_2.h>
#include <polyblend/Weight_field.h>
#include <polyblend/io/blend_spec.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/png.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/io/svg.h>
#include <polyblend/io/svg_path.h>
#include <polyblend/io/text_file.h>
#include <polyblend/io/wkt.h>
#include <polyblend/limits.h>
#include <polyblend/numbers.h>
#include <polyblend/resample.h>
#include <polyblend/shape_measures.h>
#include <polyblend/verify_hierarchy.h>

/// Everything of polyblend: the exact construction (kernel points, CGAL
/// predicates), the numeric blend (Point_2d, no CGAL), and file input and
/// output. Names in `polyblend::internal` are not part of the interface.
namespace polyblend {}

#endif
