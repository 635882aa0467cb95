/// \file
/// The numeric world in one header: points in doubles, simplicity, shape
/// measures, correspondence, the numeric copy of a hierarchy, weights, the
/// blend and its repair, and files in and out. Link polyblend::numeric;
/// nothing here includes CGAL.
#ifndef POLYBLEND_NUMERIC_H
#define POLYBLEND_NUMERIC_H

// base: points, errors, limits, topology, simplicity, measures
#include <polyblend/base/Error.h>
#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/check_simple.h>
#include <polyblend/base/limits.h>
#include <polyblend/base/numbers.h>
#include <polyblend/base/shape_measures.h>
// correspondence: turning functions, resampling
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/correspondence/resample.h>
// blend: the numeric copy, weights, the blend and its repair
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include <polyblend/blend/Weight_field.h>
// io: files in and out
#include <polyblend/io/blend_spec.h>
#include <polyblend/io/cgal_polygon.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/io/svg_document.h>
#include <polyblend/io/svg_path.h>
// the version
#include <polyblend/io/text_file.h>
#include <polyblend/io/wkt.h>
#include <polyblend/version.h>

#endif
