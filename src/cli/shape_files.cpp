#include "shape_files.h"

#include <polyblend/io/poly.h>
#include <polyblend/io/svg_path.h>
#include <polyblend/io/wkt.h>

namespace polyblend::cli {

std::string extension_of(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(dot);
}

std::string stem_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return name.substr(0, name.rfind('.'));
}

std::vector<Polygon_2d> read_shapes(const std::vector<std::string>& paths) {
  std::vector<Polygon_2d> shapes;
  for (const std::string& path : paths) {
    const std::string extension = extension_of(path);
    if (extension == ".poly")
      shapes.push_back(read_poly(path));
    else if (extension == ".wkt")
      shapes.push_back(read_wkt_polygon(path));
    else if (extension == ".svg")
      shapes.push_back(read_svg_file(path));
    else
      throw File_error(path + ": unknown shape format '" + extension + "' (expected .poly, .wkt or .svg)");
  }
  return shapes;
}

}  // namespace polyblend::cli
