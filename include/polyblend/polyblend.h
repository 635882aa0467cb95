/// \file
/// Blending many polygonal shapes through compatible hierarchies
/// of triangles. The umbrella header: every public package.
#ifndef POLYBLEND_POLYBLEND_H
#define POLYBLEND_POLYBLEND_H

#include <polyblend/blend/Blender.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/base/check_simple.h>
#include <polyblend/hierarchy/Compatible_hierarchy_traits_2.h>
#include <polyblend/base/Error.h>
#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Invalid_input.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/io/blend_spec.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/png.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/io/svg.h>
#include <polyblend/io/svg_path.h>
#include <polyblend/io/text_file.h>
#include <polyblend/io/wkt.h>
#include <polyblend/base/limits.h>
#include <polyblend/base/numbers.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/hierarchy/verify_hierarchy.h>

/// Everything of polyblend: the exact construction (kernel points, CGAL
/// predicates), the numeric blend (Point_2d, no CGAL), and file input and
/// output. Names in `polyblend::internal` are not part of the interface.
namespace polyblend {}

#endif
