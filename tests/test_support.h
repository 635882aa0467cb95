// Shared helpers of the test suite: corpus sets and random polygon sets.
#ifndef POLYBLEND_TEST_SUPPORT_H
#define POLYBLEND_TEST_SUPPORT_H

#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/poly.h>

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Random.h>
#include <CGAL/point_generators_2.h>
#include <CGAL/random_polygon_2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace polyblend_test {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

inline std::string data_dir() { return POLYBLEND_TEST_DATA_DIR; }

/// What `read()` refuses with a File_error, or "accepted".
template <class Read>
std::string file_refusal(Read&& read) {
  try {
    read();
  } catch (const polyblend::File_error& e) {
    return e.what();
  }
  return "accepted";
}

/// The corresponded sets of the corpus, by directory name.
inline std::vector<std::string> corpus_sets() {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() + "/sets"))
    out.push_back(entry.path().filename());
  std::sort(out.begin(), out.end());
  return out;
}

/// The corpus sets of at most 2,000 vertices, whose hierarchies build and
/// verify in well under a second.
inline std::vector<std::string> small_corpus_sets() {
  std::vector<std::string> out;
  for (const std::string& set : corpus_sets())
    if (set.find("n20000") == std::string::npos) out.push_back(set);
  return out;
}

/// The paper's greedy schedule (Removal_schedule::greedy), on which the
/// fixtures of several tests were found.
inline polyblend::Compatible_hierarchy_options greedy_schedule() {
  polyblend::Compatible_hierarchy_options options;
  options.schedule = polyblend::Removal_schedule::greedy;
  return options;
}

/// The member files of a set, sorted by name.
inline std::vector<std::string> set_files(const std::string& set) {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() + "/sets/" + set))
    if (entry.path().extension() == ".poly") out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

template <class K>
std::vector<typename K::Point_2> to_kernel(const polyblend::Polygon_2d& p) {
  std::vector<typename K::Point_2> out;
  for (const auto& q : p) out.emplace_back(q.x, q.y);
  return out;
}

template <class K>
std::vector<std::vector<typename K::Point_2>> load_set(const std::string& set) {
  std::vector<std::vector<typename K::Point_2>> out;
  for (const std::string& file : set_files(set)) out.push_back(to_kernel<K>(polyblend::read_poly(file)));
  return out;
}

/// A random simple polygon with n vertices: by CGAL::random_polygon_2 on
/// random double points, or, with `grid`, a star-shaped polygon on integer
/// points in [0, grid], which brings collinear and touching configurations
/// (random_polygon_2 wants points in general position).
template <class K>
std::vector<typename K::Point_2> random_polygon(std::size_t n, CGAL::Random& random, int grid = 0) {
  using Point_2 = typename K::Point_2;
  for (;;) {
    std::vector<Point_2> points;
    while (points.size() < n) {
      Point_2 p = grid ? Point_2(random.get_int(0, grid + 1), random.get_int(0, grid + 1))
                       : Point_2(random.get_double(-100, 100), random.get_double(-100, 100));
      if (std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
    }
    std::vector<Point_2> polygon;
    if (grid) {
      const double cx = grid / 2.0 + 0.25, cy = grid / 2.0 + 0.125;
      auto angle = [&](const Point_2& p) {
        return std::atan2(CGAL::to_double(p.y()) - cy, CGAL::to_double(p.x()) - cx);
      };
      std::sort(points.begin(), points.end(), [&](const Point_2& a, const Point_2& b) { return angle(a) < angle(b); });
      polygon = points;
    } else {
      CGAL::random_polygon_2(n, std::back_inserter(polygon), points.begin());
    }
    if (polygon.size() == n && CGAL::is_simple_2(polygon.begin(), polygon.end(), K()) &&
        CGAL::orientation_2(polygon.begin(), polygon.end(), K()) != CGAL::COLLINEAR)
      return polygon;
  }
}

/// A random polygon of n vertices (random_polygon) scaled by `scale` about
/// the origin and moved to `at`.
inline polyblend::Polygon_2d random_ring(std::size_t n, CGAL::Random& random, double scale, polyblend::Point_2d at) {
  polyblend::Polygon_2d ring;
  for (const auto& p : random_polygon<CGAL::Epick>(n, random))
    ring.push_back({at.x + scale * p.x(), at.y + scale * p.y()});
  return ring;
}

template <class K>
std::vector<std::vector<typename K::Point_2>> random_set(std::size_t shapes, std::size_t n, CGAL::Random& random,
                                                         int grid = 0) {
  std::vector<std::vector<typename K::Point_2>> out;
  for (std::size_t s = 0; s < shapes; ++s) out.push_back(random_polygon<K>(n, random, grid));
  return out;
}

}  // namespace polyblend_test

#endif
