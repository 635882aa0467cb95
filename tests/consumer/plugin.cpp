// A shared plugin that links the static polyblend libraries: they must be
// position-independent code.
#include "plugin.h"

#include <polyblend/polyblend.h>

int plugin_triangle_count() {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  const std::vector<std::vector<Point>> shapes{{Point(0, 0), Point(3, 0), Point(3, 3), Point(0, 3)},
                                               {Point(0, 0), Point(5, 0), Point(5, 2), Point(0, 2)}};
  const polyblend::Compatible_hierarchy_2<> hierarchy(shapes);
  return polyblend::verify_hierarchy(hierarchy) ? static_cast<int>(hierarchy.topology().triangles().size()) : -1;
}
