// Shape files on the command line: reading by extension, paths, and errors
// that name the file a shape came from.
#ifndef POLYBLEND_CLI_SHAPE_FILES_H
#define POLYBLEND_CLI_SHAPE_FILES_H

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>

#include <string>
#include <vector>

namespace polyblend::cli {

/// ".poly" of "dir/a.poly"; empty when the name has no dot.
std::string extension_of(const std::string& path);

/// "a" of "dir/a.poly".
std::string stem_of(const std::string& path);

/// One polygon per path, read by extension: .poly, .wkt or .svg (of its first
/// path element, the contour of the largest area). Throws File_error naming
/// the file.
std::vector<Polygon_2d> read_shapes(const std::vector<std::string>& paths);

/// Runs f, turning an Invalid_input about shape s into a File_error naming
/// `paths[s]`, so that the user learns which file to fix.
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

}  // namespace polyblend::cli

namespace polyblend::cli {

/// The shapes of `paths`, ready to blend: as read when they all have one
/// vertex count; else made into corresponding outlines of the largest count
/// (corresponding_outlines, starts aligned where the shapes lie), which a
/// note on standard error says. Throws File_error naming the file.
std::vector<Polygon_2d> shapes_to_blend(const std::vector<std::string>& paths);

}  // namespace polyblend::cli

#endif
