// Time and peak memory of a large construction (doc/reliability.md):
//   construction_memory SET_DIR N
// Resamples the outlines of the set to N corresponding vertices, builds their
// compatible hierarchies with the default settings and verifies them, then
// prints the counts, the times and the peak resident set size.
#include <polyblend/correspondence/resample.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/poly.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux gives KiB
}

std::vector<polyblend::Polygon_2d> read_set(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".poly") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  std::vector<polyblend::Polygon_2d> outlines;
  for (const std::string& file : files) outlines.push_back(polyblend::read_poly(file));
  return outlines;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: construction_memory SET_DIR N\n");
    return 2;
  }
  const std::size_t n = std::stoul(argv[2]);
  auto start = std::chrono::steady_clock::now();
  const std::vector<polyblend::Polygon_2d> shapes = polyblend::corresponding_outlines(read_set(argv[1]), n);
  std::vector<std::vector<CGAL::Epick::Point_2>> points;
  for (const auto& shape : shapes) {
    points.emplace_back();
    for (const auto& p : shape) points.back().emplace_back(p.x, p.y);
  }
  std::printf("resampled %zu shapes to %zu vertices in %.1f s\n", shapes.size(), n, seconds_since(start));
  start = std::chrono::steady_clock::now();
  const polyblend::Compatible_hierarchy_2<> h(points);
  std::printf("built: %zu triangles, %d levels, %zu inserted vertices in %.1f s (peak RSS %.0f MiB so far)\n",
              h.topology().triangles().size(), h.level_count(), h.topology().inserted_vertex_count(),
              seconds_since(start), peak_rss_mib());
  start = std::chrono::steady_clock::now();
  const polyblend::Verification_result verdict = polyblend::verify_hierarchy(h);
  std::printf("verified: %s in %.1f s\n", verdict.message().c_str(), seconds_since(start));
  std::printf("peak RSS %.0f MiB\n", peak_rss_mib());
  return verdict ? 0 : 1;
}
