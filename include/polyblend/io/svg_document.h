/// \file
/// SVG documents as polygon input (kernel-free): the drawn shapes of a
/// document, with their transforms and styles, or one chosen by id or number.
#ifndef POLYBLEND_IO_SVG_DOCUMENT_H
#define POLYBLEND_IO_SVG_DOCUMENT_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/Shape_2d.h>

#include <cstddef>
#include <istream>
#include <optional>
#include <string>

namespace polyblend {

/// Which outline read_svg_file takes from a document, and how it flattens
/// curves.
struct Svg_file_options {
  /// The largest distance, in the document's units (after transforms),
  /// between a curve and its chords. 0, the default, means 1/1000 of the
  /// diagonal of each shape's own points, as Svg_path_options::tolerance.
  double tolerance = 0.0;
  /// Negate y after the transforms (Svg_path_options::flip_y).
  bool flip_y = true;
  /// The element to read by its `id`: its outline, or the one outline of the
  /// shapes inside it, drawn or not. Empty, the default: the one outline
  /// that the document fills.
  std::string id;
  /// The outline to read by its number: the outlines of every shape
  /// element, drawn or not, counted from 0 in document order, one per
  /// subpath (the numbers that a refusal lists). Not together with `id`.
  std::optional<std::size_t> outline;
};

/// One outline from an SVG document, parsed as XML.
///
/// Shapes: `<path>`, `<polygon>`, `<polyline>`, `<rect>` (with rounded
/// corners), `<circle>` and `<ellipse>`, inside `<svg>`, `<g>`, `<a>` and
/// `<switch>`, each mapped by its own `transform` and its ancestors'
/// (matrix, translate, scale, rotate, skewX, skewY), and drawn again where a
/// `<use>` refers to it or to a `<symbol>` holding it. A shape is drawn unless
/// its fill is `none` or `transparent`, its fill-opacity is 0, it is
/// `visibility: hidden`, or it or an ancestor is `display: none` or has
/// opacity 0, or it lies inside an element that is never drawn (`<defs>`,
/// `<clipPath>`, `<mask>`, `<symbol>`, ...). Those properties come from
/// presentation attributes, `style` attributes and `<style>` sheets with type,
/// class, id and universal selectors.
///
/// Without a choice in `options`, the document must fill exactly one outline
/// that encloses an area: the invisible frames of icon sets, unfilled strokes
/// and empty subpaths do not count. Several filled outlines (a compound path,
/// a shape with holes, several shapes; read_svg_shape_document reads them)
/// are refused with a list of them and their numbers, and so is a document that draws `<text>`, `<image>` or
/// `<foreignObject>`, whose outlines polyblend does not read.
///
/// Throws File_error naming `source` (and the line of the element, as
/// "drawing.svg:12: ...") for what is not XML, not SVG, malformed data,
/// units other than px, a nested `<svg>` or a used `<symbol>` with a viewBox,
/// a `<use>` of nothing or of an element holding it, CSS selectors it
/// does not follow where they set those properties, and the refusals above.
/// Throws Invalid_input for a negative or non-finite tolerance, or both `id`
/// and `outline` set.
Polygon_2d read_svg_document(std::istream& in, const std::string& source, const Svg_file_options& options = {});

/// read_svg_document on the file `path`.
Polygon_2d read_svg_file(const std::string& path, const Svg_file_options& options = {});

/// The shape with holes and parts that a document fills: the outlines that
/// read_svg_document would choose from (the filled ones, or those of the
/// element `options.id` names, or the one `options.outline` numbers), each
/// enclosing an area, as rings. Which rings are holes is decided by the
/// fill rule of their element (`fill-rule`, inherited, nonzero by default):
/// under evenodd a ring inside an odd number of its element's rings is a
/// hole; under nonzero a ring is a hole where the winding number inside it
/// is 0, and a ring inside another of its element's that turns the same
/// way, so that the fill covers both its sides, is refused. Containment is
/// decided exactly, from a ring's first vertex; a hole belongs to the
/// innermost part around it. Outlines of different elements must not lie
/// inside one another (their fills would overlap). Whether the rings are
/// disjoint is left to check_valid. Throws File_error as read_svg_document
/// does, and for the refusals above, listing the outlines concerned.
Shape_2d read_svg_shape_document(std::istream& in, const std::string& source, const Svg_file_options& options = {});

/// read_svg_shape_document on the file `path`.
Shape_2d read_svg_shape_file(const std::string& path, const Svg_file_options& options = {});

}  // namespace polyblend

#endif
