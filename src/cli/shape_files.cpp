#include "shape_files.h"

#include <polyblend/correspondence/resample.h>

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
  std::vector<Polygon_2d> shapes = read_shape_files(paths);
  std::string counts;
  for (const Polygon_2d& p : shapes) counts += (counts.empty() ? "" : ", ") + std::to_string(p.size());
  bool corresponded = false;
  std::vector<Polygon_2d> ready = naming_files(paths, [&] { return outlines_to_blend(shapes, corresponded); });
  if (corresponded)
    std::cerr << "polyblend: note: the shapes have " << counts << " vertices; blending corresponding outlines of "
              << ready.front().size() << " vertices each, by arc length (polyblend resample makes them as files)\n";
  return ready;
}

}  // namespace polyblend::cli
