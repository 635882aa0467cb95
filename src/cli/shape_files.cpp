#include "shape_files.h"

#include <polyblend/io/shape_file.h>
#include <polyblend/correspondence/resample.h>

#include <algorithm>
#include <iostream>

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
  for (const std::string& path : paths) shapes.push_back(read_shape_file(path));
  return shapes;
}

std::vector<Polygon_2d> shapes_to_blend(const std::vector<std::string>& paths) {
  std::vector<Polygon_2d> shapes = read_shapes(paths);
  const auto size_differs = [&](const Polygon_2d& p) { return p.size() != shapes.front().size(); };
  if (shapes.empty() || std::none_of(shapes.begin(), shapes.end(), size_differs)) return shapes;
  std::size_t n = 0;
  std::string counts;
  for (const Polygon_2d& p : shapes) {
    n = std::max(n, p.size());
    counts += (counts.empty() ? "" : ", ") + std::to_string(p.size());
  }
  std::cerr << "polyblend: note: the shapes have " << counts << " vertices; blending corresponding outlines of " << n
            << " vertices each, by arc length (polyblend resample makes them as files)\n";
  return naming_files(paths, [&] { return corresponding_outlines(shapes, n); });
}

}  // namespace polyblend::cli
