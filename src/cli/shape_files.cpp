#include "shape_files.h"

#include <polyblend/correspondence/resample.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace polyblend::cli {

std::string extension_of(const std::string& path) { return std::filesystem::path(path).extension().string(); }

std::string stem_of(const std::string& path) {
  const Shape_file_name name = split_shape_file_name(path);
  const std::string stem = std::filesystem::path(name.file).stem().string();
  return name.fragment.empty() ? stem : stem + "-" + name.fragment;
}

std::vector<Polygon_2d> shapes_to_blend(const std::vector<std::string>& paths) {
  return shapes_to_blend(paths, read_shape_files(paths));
}

std::vector<Polygon_2d> shapes_to_blend(const std::vector<std::string>& paths, std::vector<Polygon_2d> shapes) {
  std::string counts;
  for (const Polygon_2d& p : shapes) counts += (counts.empty() ? "" : ", ") + std::to_string(p.size());
  bool corresponded = false;
  std::vector<Polygon_2d> ready = naming_files(paths, [&] { return outlines_to_blend(shapes, corresponded); });
  if (corresponded)
    std::cerr << "polyblend: note: the shapes have " << counts << " vertices; blending corresponding outlines of "
              << ready.front().size() << " vertices each, by arc length (polyblend resample makes them as files)\n";
  return ready;
}

std::vector<Shape_2d> shapes_to_blend(const std::vector<std::string>& paths, std::vector<Shape_2d> shapes) {
  const bool alike = std::all_of(shapes.begin(), shapes.end(),
                                 [&](const Shape_2d& s) { return rings_of(s) == rings_of(shapes.front()); });
  if (alike) return shapes;
  std::size_t n = 0;
  std::string counts;
  for (const Shape_2d& shape : shapes) {
    const std::size_t vertices = rings_of(shape).vertex_count();
    n = std::max(n, vertices);
    counts += (counts.empty() ? "" : ", ") + std::to_string(vertices);
  }
  std::vector<Shape_2d> ready = naming_files(paths, [&] { return corresponding_shapes(shapes, n); });
  std::cerr << "polyblend: note: the shapes' rings differ in vertex counts (" << counts
            << " in all); blending corresponding rings of " << n
            << " vertices in all, matched by place and resampled by arc length (polyblend resample makes them as "
               "files)\n";
  return ready;
}

}  // namespace polyblend::cli
