// How the resampling size used for d_max changes d_max and the hierarchy:
//   dmax_resampling SET_DIR [SIZE ...]   (0 = no resampling)
// Prints, per size, d_max, its time, and the triangles and inserted vertices.
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/poly.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: dmax_resampling SET_DIR [SIZE ...]\n");
    return 2;
  }
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(argv[1]))
    if (entry.path().extension() == ".poly") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  std::vector<polyblend::Polygon_2d> shapes;
  std::vector<std::vector<CGAL::Epick::Point_2>> points;
  for (const std::string& file : files) {
    shapes.push_back(polyblend::read_poly(file));
    points.emplace_back();
    for (const auto& p : shapes.back()) points.back().emplace_back(p.x, p.y);
  }
  std::vector<std::size_t> sizes;
  for (int i = 2; i < argc; ++i) sizes.push_back(std::stoul(argv[i]));
  if (sizes.empty()) sizes = {250, 500, 1000, 2000, 0};
  std::printf("%10s %10s %10s %10s %10s\n", "resample", "d_max", "seconds", "triangles", "inserted");
  for (std::size_t size : sizes) {
    const auto start = std::chrono::steady_clock::now();
    const double d_max = polyblend::largest_turning_distance(shapes, size ? size : shapes.front().size());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    polyblend::Compatible_hierarchy_options options;
    options.d_max = d_max;
    const polyblend::Compatible_hierarchy_2<> h(points, options);
    std::printf("%10s %10.4f %10.3f %10zu %10zu\n", size ? std::to_string(size).c_str() : "none", d_max, seconds,
                h.topology().triangles().size(), h.topology().inserted_vertex_count());
  }
  return 0;
}
