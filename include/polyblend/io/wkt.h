/// \file
/// WKT output and input of polygons.
#ifndef POLYBLEND_IO_WKT_H
#define POLYBLEND_IO_WKT_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>

#include <iosfwd>
#include <string>

namespace polyblend {

/// "POLYGON ((x0 y0, x1 y1, ..., x0 y0))" with round-trip exact coordinates.
std::string to_wkt(const Polygon_2d& polygon);

/// Reads one `POLYGON ((x y, x y, ..., x y))` from WKT text and returns its
/// ring without the closing point. The keyword may be in any case, whitespace
/// (including line breaks) may appear between any two tokens, and coordinates
/// are decimal numbers in any fixed or exponent form. Throws File_error
/// "source:line:column: reason" for anything else: other geometry types
/// (named), `EMPTY`, `Z`/`M` coordinates, a second ring ("holes are not
/// supported yet"), a ring that is not closed or has fewer than 4 points, a
/// token that is not a finite number where one is expected, trailing data.
/// doc/input_formats.md has the details.
Polygon_2d read_wkt_polygon(std::istream& in, const std::string& source);

/// Reads a WKT polygon from a file; errors name the file as their source.
Polygon_2d read_wkt_polygon(const std::string& path);

}  // namespace polyblend

#endif
