/// \file
/// The .poly file format (N, then N lines "x y"; no closing duplicate).
#ifndef POLYBLEND_IO_POLY_H
#define POLYBLEND_IO_POLY_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/Shape_2d.h>

#include <iosfwd>
#include <string>

namespace polyblend {

/// Reads a .poly file. Throws File_error naming the file, the line and what
/// was expected: a missing or negative count, a count larger than the data,
/// non-numeric or non-finite coordinates, trailing data.
Polygon_2d read_poly(const std::string& path);

/// Reads .poly text from a stream; `source` names it in error messages.
Polygon_2d read_poly(std::istream& in, const std::string& source);
/// Reads a .poly file of a shape with holes and parts (doc/formats.md,
/// .poly with rings: "rings R", then per ring its vertex count, `outer` or
/// `hole K`, and its vertices), or of one polygon as a shape of one ring.
/// At most max_file_vertices vertices in all, refused at the count; whether
/// the rings make a valid shape is left to check_valid. Throws File_error
/// naming the file, the line and what was expected.
Shape_2d read_poly_shape(const std::string& path);
/// Reads such text from a stream; `source` names it in error messages.
Shape_2d read_poly_shape(std::istream& in, const std::string& source);

/// Writes a polygon as .poly text; coordinates use the shortest decimal form
/// that reads back to the same double.
void write_poly(std::ostream& out, const Polygon_2d& polygon);

/// Writes a .poly file; throws File_error when it cannot be written.
void write_poly(const std::string& path, const Polygon_2d& polygon);
/// Writes a shape as .poly text: one outer ring as a plain polygon, more
/// rings as "rings R" and the rings in order, each with its kind.
void write_poly(std::ostream& out, const Shape_2d& shape);
/// Writes a shape's .poly file; throws File_error when it cannot be written.
void write_poly(const std::string& path, const Shape_2d& shape);

/// The shortest decimal text that reads back to exactly `value`.
std::string format_double(double value);

}  // namespace polyblend

#endif
