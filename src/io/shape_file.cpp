#include <polyblend/io/shape_file.h>

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/limits.h>
#include <polyblend/io/cgal_polygon.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/svg_document.h>
#include <polyblend/io/wkt.h>

#include <algorithm>
#include <filesystem>

namespace polyblend {

Shape_file_name split_shape_file_name(const std::string& name) {
  const std::size_t slash = name.rfind('/');
  const std::size_t hash = name.find('#', slash == std::string::npos ? 0 : slash + 1);
  if (hash == std::string::npos || hash < 4 || name.compare(hash - 4, 4, ".svg") != 0) return {name, ""};
  return {name.substr(0, hash), name.substr(hash + 1)};
}

namespace {

// The options that the name's fragment gives: an outline's number or an id.
Svg_file_options svg_options(const Shape_file_name& name) {
  Svg_file_options options;
  const std::string& f = name.fragment;
  if (!f.empty() && std::all_of(f.begin(), f.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    if (f.size() > 9) throw File_error(name.file + ": there is no outline #" + f);
    options.outline = std::stoul(f);
  } else {
    options.id = f;
  }
  return options;
}

Polygon_2d read_svg_shape(const Shape_file_name& name) { return read_svg_file(name.file, svg_options(name)); }

}  // namespace

Polygon_2d read_shape_file(const std::string& path) {
  const Shape_file_name name = split_shape_file_name(path);
  const std::string extension = std::filesystem::path(name.file).extension().string();
  if (extension == ".svg") return read_svg_shape(name);
  if (extension == ".poly") return read_poly(path);
  if (extension == ".wkt") return read_wkt_polygon(path);
  if (extension == ".dat") {
    Cgal_polygon_2d polygon = read_cgal_polygon(path);
    if (!polygon.holes.empty())
      throw File_error(path + ": the polygon has " + std::to_string(polygon.holes.size()) +
                       (polygon.holes.size() == 1 ? " hole" : " holes") +
                       ", so it is not one outline (shapes with holes and parts are read by read_shape, as polyblend "
                       "check does)");
    return std::move(polygon.outer);
  }
  throw File_error(path + ": unknown shape format '" + extension + "' (expected .poly, .wkt, .svg or .dat)");
}

Shape_2d read_shape(const std::string& path) {
  const Shape_file_name name = split_shape_file_name(path);
  const std::string extension = std::filesystem::path(name.file).extension().string();
  if (extension == ".svg") return read_svg_shape_file(name.file, svg_options(name));
  if (extension == ".wkt") return read_wkt_shape(path);
  if (extension == ".poly") return read_poly_shape(path);
  if (extension == ".dat") {
    Cgal_polygon_2d polygon = read_cgal_polygon(path);
    Shape_2d shape = Shape_2d::of_polygon(std::move(polygon.outer));
    for (Polygon_2d& hole : polygon.holes) {
      shape.rings.push_back(std::move(hole));
      shape.part_of.push_back(0);
    }
    return shape;
  }
  return Shape_2d::of_polygon(read_shape_file(path));
}

namespace {

// Refused before a file is read.
void require_shape_count(const std::vector<std::string>& paths) {
  if (paths.size() > max_shapes)
    throw File_error(std::to_string(paths.size()) + " shape files, more than the " + std::to_string(max_shapes) +
                     " that polyblend blends");
}

}  // namespace

std::vector<Polygon_2d> read_shape_files(const std::vector<std::string>& paths) {
  require_shape_count(paths);
  std::vector<Polygon_2d> shapes;
  for (const std::string& path : paths) shapes.push_back(read_shape_file(path));
  return shapes;
}

std::vector<Shape_2d> read_shapes(const std::vector<std::string>& paths) {
  require_shape_count(paths);
  std::vector<Shape_2d> shapes;
  for (const std::string& path : paths) shapes.push_back(read_shape(path));
  return shapes;
}

}  // namespace polyblend
