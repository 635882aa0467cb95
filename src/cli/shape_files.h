// Shape files on the command line: their names, and shapes to blend.
#ifndef POLYBLEND_CLI_SHAPE_FILES_H
#define POLYBLEND_CLI_SHAPE_FILES_H

#include <polyblend/base/Point_2d.h>
#include <polyblend/io/shape_file.h>

#include <string>
#include <vector>

namespace polyblend::cli {

/// ".poly" of "dir/a.poly"; empty when the name has no dot.
std::string extension_of(const std::string& path);

/// "a" of "dir/a.poly", "a-head" of "dir/a.svg#head".
std::string stem_of(const std::string& path);

/// The shapes of `paths`, ready to blend (outlines_to_blend): as read when
/// they all have one vertex count; else their corresponding outlines of the
/// largest count, which a note on standard error says. Throws File_error
/// naming the file.
std::vector<Polygon_2d> shapes_to_blend(const std::vector<std::string>& paths);
/// The same of the outlines `shapes` already read from `paths`.
std::vector<Polygon_2d> shapes_to_blend(const std::vector<std::string>& paths, std::vector<Polygon_2d> shapes);
/// Shapes with holes or parts ready to blend: as read when their rings have
/// one vertex count each; else their corresponding shapes
/// (corresponding_shapes) of the largest vertex count in all, which a note
/// on standard error says.
std::vector<Shape_2d> shapes_to_blend(const std::vector<std::string>& paths, std::vector<Shape_2d> shapes);

}  // namespace polyblend::cli

#endif
