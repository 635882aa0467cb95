/// \file
/// CGAL's stream format of polygons (`.dat`) as polygon input (kernel-free).
#ifndef POLYBLEND_IO_CGAL_POLYGON_H
#define POLYBLEND_IO_CGAL_POLYGON_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace polyblend {

/// A polygon as CGAL's stream operators write it: the outer boundary and,
/// for a `Polygon_with_holes_2`, its holes.
struct Cgal_polygon_2d {
  Polygon_2d outer;               ///< the boundary, or the outer boundary
  std::vector<Polygon_2d> holes;  ///< the holes, in the order of the file
};

/// Reads what `operator<<` of `CGAL::Polygon_2` or `Polygon_with_holes_2`
/// writes in ASCII mode: the vertex count, then `x y` of each vertex; for a
/// polygon with holes, the hole count and each hole in the same form. Numbers
/// are separated by any whitespace, decimals in any fixed or exponent form,
/// or rationals `p/q` as CGAL's exact number types write them (each part
/// rounded to the nearest double, then divided). Two forms of CGAL's test
/// folders are read too: the polygon after a first number 0 or 1 (the
/// expected answer of a test), and a bare list of points without a count,
/// taken only when no count fits.
///
/// Throws File_error "source:line: reason" for a token that is not a
/// finite number, a count that is not a whole number, more vertices than
/// max_file_vertices, a zero denominator, and numbers that fit none of the
/// forms (the message says what the count form expected).
Cgal_polygon_2d read_cgal_polygon(std::istream& in, const std::string& source);

/// read_cgal_polygon on the file `path`.
Cgal_polygon_2d read_cgal_polygon(const std::string& path);

}  // namespace polyblend

#endif
