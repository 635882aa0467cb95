/// \file
/// WKT output and input of polygons.
#ifndef POLYBLEND_IO_WKT_H
#define POLYBLEND_IO_WKT_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/Shape_2d.h>

#include <iosfwd>
#include <string>

namespace polyblend {

/// "POLYGON ((x0 y0, x1 y1, ..., x0 y0))" with round-trip exact coordinates.
std::string to_wkt(const Polygon_2d& polygon);

/// A shape as WKT: `POLYGON ((outer), (hole), ...)` for one part,
/// `MULTIPOLYGON (((outer), (hole), ...), ...)` for several, with round-trip
/// exact coordinates. The rings go part by part, each part's outer ring
/// followed by its holes, which is the order read_wkt_shape gives them: a
/// shape read from WKT is written back ring for ring. Throws Invalid_input
/// for a shape without rings or whose part_of does not name outer rings.
std::string to_wkt(const Shape_2d& shape);

/// Reads one `POLYGON ((x y, x y, ..., x y))` from WKT text and returns its
/// ring without the closing point. The keyword may be in any case, whitespace
/// (including line breaks) may appear between any two tokens, and coordinates
/// are decimal numbers in any fixed or exponent form. Throws File_error
/// "source:line:column: reason" for anything else: other geometry types
/// (named, MULTIPOLYGON too), `EMPTY`, `Z`/`M` coordinates, a second ring
/// (a hole: read_wkt_shape reads those), a ring that is not closed or has fewer than 4 points, a
/// token that is not a finite number where one is expected, trailing data.
/// doc/input_formats.md has the details.
Polygon_2d read_wkt_polygon(std::istream& in, const std::string& source);

/// Reads a WKT polygon from a file; errors name the file as their source.
Polygon_2d read_wkt_polygon(const std::string& path);

/// Reads one `POLYGON` with any holes, or one `MULTIPOLYGON`, as a shape:
/// each polygon's first ring an outer ring, its others its holes, in the
/// order of the text (closing points dropped). The rules of
/// read_wkt_polygon apply to every ring; the shape has at most
/// max_file_vertices vertices in all. Whether the rings make a valid shape
/// is left to check_valid.
Shape_2d read_wkt_shape(std::istream& in, const std::string& source);

/// Reads a WKT shape from a file; errors name the file as their source.
Shape_2d read_wkt_shape(const std::string& path);

}  // namespace polyblend

#endif
