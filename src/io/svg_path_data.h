/// \file
/// SVG path data as outlines, for the path reader and the document reader.
#ifndef POLYBLEND_INTERNAL_SVG_PATH_DATA_H
#define POLYBLEND_INTERNAL_SVG_PATH_DATA_H

#include <polyblend/base/Point_2d.h>

#include <cstddef>
#include <string>
#include <vector>

namespace polyblend::internal {

/// Whitespace as SVG's path data and attribute grammars have it.
inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f'; }

/// Every subpath of the path data `d`, in order, as a closed outline in the
/// path's own coordinates (no flip), flattened within `tolerance`; 0 means
/// the default share of the path's size (Svg_path_options::tolerance).
/// Throws File_error as read_svg_path does, and when the outlines would have
/// more than `room` vertices in all.
std::vector<Polygon_2d> path_outlines(const std::string& d, double tolerance, std::size_t room,
                                      const std::string& source);

/// The area the outline encloses, whatever its orientation.
double absolute_area(const Polygon_2d& polygon);

}  // namespace polyblend::internal

#endif
