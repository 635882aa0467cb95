#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/check_simple.h>

#include "base/Simplicity_sweep.h"

#include <cmath>
#include <string>

namespace polyblend {

Simplicity_report check_simple(const Polygon_2d& polygon) {
  Simplicity_report report;
  const std::size_t n = polygon.size();
  if (n < 3) {
    report.simple = false;
    report.reason = "a polygon needs at least 3 vertices, this one has " + std::to_string(n);
    return report;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(polygon[i].x) || !std::isfinite(polygon[i].y)) {
      report.simple = false;
      report.reason = "vertex " + std::to_string(i) + " has a non-finite coordinate";
      return report;
    }
  const auto first = internal::Simplicity_sweep().smallest_meeting_pair(polygon.data(), n);
  if (first.first == internal::Simplicity_sweep::npos) return report;
  report.simple = false;
  report.first_edge = first.first;
  report.second_edge = first.second;
  auto edge = [n](std::size_t e) {
    return "edge " + std::to_string(e) + " (" + std::to_string(e) + "-" + std::to_string((e + 1) % n) + ")";
  };
  report.reason = edge(first.first) + " and " + edge(first.second) + " meet";
  return report;
}

void require_simple(const Polygon_2d& polygon, std::size_t shape) {
  const Simplicity_report report = check_simple(polygon);
  if (!report) throw Invalid_input(shape, Invalid_input::npos, "the outline is not a simple polygon: " + report.reason);
}

}  // namespace polyblend
