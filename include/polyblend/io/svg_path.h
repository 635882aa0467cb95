/// \file
/// SVG path data as polygon input (kernel-free).
#ifndef POLYBLEND_IO_SVG_PATH_H
#define POLYBLEND_IO_SVG_PATH_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>

#include <cstddef>
#include <istream>
#include <optional>
#include <string>

namespace polyblend {

/// How read_svg_path turns path data into one polygon.
struct Svg_path_options {
  /// The largest distance, in path units, between a curve or an arc and the
  /// chords that replace it. 0, the default, means 1/1000 of the diagonal of
  /// the bounding box of the path's end points, control points and arc
  /// midpoints, so that the result does not depend on the drawing's units.
  double tolerance = 0.0;
  /// The subpath to return, counted from 0 in the order of the path data
  /// (every moveto, and every drawing after a closepath, starts one). Unset,
  /// the default: the subpath whose outline has the largest |area|, which is
  /// the outer outline of a shape drawn with holes.
  std::optional<std::size_t> contour;
  /// Negate y, so that the shape comes out as in the picture in y-up
  /// coordinates (SVG's y axis points down); false keeps SVG's coordinates.
  bool flip_y = true;
};

/// One closed outline from SVG path data (the `d` attribute): every command
/// M L H V C S Q T A Z, absolute (upper case) and relative (lower case), with
/// repeated arguments as implicit repetitions and numbers packed as SVG allows
/// ("1.5.5" is 1.5 then .5, "-1-2" is -1 then -2, arc flags written together).
/// Beziers are cut into as many equal parameter steps as Wang's formula
/// requires for `options.tolerance`; arcs are converted to centre form
/// (SVG implementation notes F.6.5, with out-of-range radii scaled up as in
/// F.6.6) and sampled in equal angle steps within the same tolerance. A
/// subpath without closepath is closed as a fill would close it. Exact
/// consecutive duplicates and the closing duplicate are dropped; the
/// orientation is the path's (after the flip).
///
/// Throws File_error: "source: character N of the path data: reason" for
/// malformed data (N counts from 1), "source: reason" when the chosen
/// contour does not exist or has fewer than 3 vertices, or no contour
/// encloses an area. Throws Invalid_input for a negative or non-finite
/// tolerance.
Polygon_2d read_svg_path(const std::string& d, const Svg_path_options& options = {},
                         const std::string& source = "path");

}  // namespace polyblend

#endif
