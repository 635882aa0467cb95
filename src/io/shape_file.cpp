#include <polyblend/io/shape_file.h>

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/limits.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/svg_path.h>
#include <polyblend/io/wkt.h>

#include <filesystem>

namespace polyblend {

Polygon_2d read_shape_file(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".poly") return read_poly(path);
  if (extension == ".wkt") return read_wkt_polygon(path);
  if (extension == ".svg") return read_svg_file(path);
  throw File_error(path + ": unknown shape format '" + extension + "' (expected .poly, .wkt or .svg)");
}

std::vector<Polygon_2d> read_shape_files(const std::vector<std::string>& paths) {
  if (paths.size() > max_shapes)
    throw File_error(std::to_string(paths.size()) + " shape files, more than the " + std::to_string(max_shapes) +
                     " that polyblend blends");
  std::vector<Polygon_2d> shapes;
  for (const std::string& path : paths) shapes.push_back(read_shape_file(path));
  return shapes;
}

}  // namespace polyblend
