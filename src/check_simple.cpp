#include <polyblend/check_simple.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <cmath>
#include <utility>
#include <vector>

namespace polyblend {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;

// Whether edges i and j (i < j) meet anywhere but at a vertex they share.
bool edges_meet(const std::vector<Point>& p, std::size_t i, std::size_t j) {
  const std::size_t n = p.size();
  const Point &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
  const bool j_follows_i = (i + 1) % n == j, i_follows_j = (j + 1) % n == i;
  if (j_follows_i && i_follows_j) return true;  // two edges of a 2-gon
  if (j_follows_i) return CGAL::collinear(a, b, d) && !CGAL::collinear_are_strictly_ordered_along_line(a, b, d);
  if (i_follows_j) return CGAL::collinear(c, d, b) && !CGAL::collinear_are_strictly_ordered_along_line(c, d, b);
  return CGAL::do_intersect(Kernel::Segment_2(a, b), Kernel::Segment_2(c, d));
}

}  // namespace

Simplicity_report check_simple(const Polygon_2d& polygon) {
  Simplicity_report report;
  const std::size_t n = polygon.size();
  if (n < 3) {
    report.simple = false;
    report.reason = "a polygon needs at least 3 vertices, this one has " + std::to_string(n);
    return report;
  }
  std::vector<Point> p;
  for (const Point_2d& q : polygon) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
      report.simple = false;
      report.reason = "vertex " + std::to_string(p.size()) + " has a non-finite coordinate";
      return report;
    }
    p.emplace_back(q.x, q.y);
  }
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < n; ++i) boxes.emplace_back(p[i].bbox() + p[(i + 1) % n].bbox(), i);
  std::pair<std::size_t, std::size_t> first{n, n};
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    const std::size_t i = std::min(x.info(), y.info()), j = std::max(x.info(), y.info());
    if (std::make_pair(i, j) < first && edges_meet(p, i, j)) first = {i, j};
  });
  if (first.first == n) return report;
  report.simple = false;
  report.first_edge = first.first;
  report.second_edge = first.second;
  auto edge = [n](std::size_t e) {
    return "edge " + std::to_string(e) + " (" + std::to_string(e) + "-" + std::to_string((e + 1) % n) + ")";
  };
  report.reason = edge(first.first) + " and " + edge(first.second) + " meet";
  return report;
}

}  // namespace polyblend
