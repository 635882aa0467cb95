/// \file
/// Reading a shape file in any of the formats polyblend reads, chosen by
/// its extension.
#ifndef POLYBLEND_IO_SHAPE_FILE_H
#define POLYBLEND_IO_SHAPE_FILE_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/Shape_2d.h>

#include <string>
#include <vector>

namespace polyblend {

/// A shape file name split into the file and, for an SVG file, the outline
/// it picks: "icons.svg#heart" is the element of id "heart" of icons.svg,
/// "icons.svg#2" its outline number 2 (Svg_file_options::id and outline).
struct Shape_file_name {
  std::string file;      ///< the file to read
  std::string fragment;  ///< what follows the '#', or ""
};
/// `name` split at the first '#' after its last '/' when the part before it
/// ends in ".svg"; any other name is a file name as it stands.
Shape_file_name split_shape_file_name(const std::string& name);

/// Reads one outline from a .poly, .wkt, .svg or .dat file (read_poly,
/// read_wkt_polygon, read_svg_file with the outline that the name's
/// fragment picks, read_cgal_polygon of a polygon without holes). Throws
/// File_error naming the file, for an unknown extension too.
Polygon_2d read_shape_file(const std::string& path);

/// Reads a shape with any holes and parts (doc/input_formats.md): a .wkt
/// POLYGON or MULTIPOLYGON (read_wkt_shape), a .poly file of rings or of one
/// polygon (read_poly_shape), a .dat polygon with its holes
/// (read_cgal_polygon), or the filled outlines of an .svg file
/// (read_svg_shape_file; its fragment chooses as read_shape_file's). Whether
/// it is valid is left to check_valid. Throws File_error naming the file.
Shape_2d read_shape(const std::string& path);

/// One outline per path (read_shape_file).
std::vector<Polygon_2d> read_shape_files(const std::vector<std::string>& paths);
/// One shape per path (read_shape).
std::vector<Shape_2d> read_shapes(const std::vector<std::string>& paths);

/// Runs f, turning an Invalid_input about shape s into a File_error naming
/// `paths[s]` (and the vertex), so that the user learns which file to fix.
template <class F>
auto naming_files(const std::vector<std::string>& paths, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Invalid_input& e) {
    if (e.shape() >= paths.size()) throw;
    const std::string vertex = e.vertex() == Invalid_input::npos ? "" : "vertex " + std::to_string(e.vertex()) + ": ";
    throw File_error(paths[e.shape()] + ": " + vertex + e.reason());
  }
}

/// Runs f, turning an Invalid_input into a File_error that names `path`
/// before the shape and the vertex: for a file that holds every shape, as
/// hierarchy JSON does.
template <class F>
auto named_file(const std::string& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Invalid_input& e) {
    throw File_error(path + ": " + e.what());
  }
}

}  // namespace polyblend

#endif
