// Builds, verifies and blends the hierarchies of two squares through the
// installed package; exits 0 when all of it works.
#include <polyblend/polyblend.h>

#include <cmath>
#include <cstring>
#include <iostream>

static_assert(POLYBLEND_VERSION ==
              POLYBLEND_VERSION_MAJOR * 10000 + POLYBLEND_VERSION_MINOR * 100 + POLYBLEND_VERSION_PATCH);

int main() {
  if (std::strcmp(polyblend::version(), POLYBLEND_VERSION_STRING) != 0) return 1;  // the headers' library
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_2;
  const std::vector<std::vector<Point>> shapes{{Point(0, 0), Point(2, 0), Point(2, 2), Point(0, 2), Point(1, 1.5)},
                                               {Point(0, 0), Point(4, 0), Point(4, 4), Point(0, 4), Point(2, 3)}};
  const polyblend::Compatible_hierarchy_2<> hierarchy(shapes);
  if (!polyblend::verify_hierarchy(hierarchy)) return 1;
  const polyblend::Polygon_2d blended = polyblend::blend(polyblend::make_numeric_hierarchy(hierarchy), {1, 0});
  for (std::size_t i = 0; i < blended.size(); ++i)
    if (std::abs(blended[i].x - shapes[0][i].x()) > 1e-9 || std::abs(blended[i].y - shapes[0][i].y()) > 1e-9) return 1;
  std::cout << "consumer: " << hierarchy.topology().triangles().size() << " triangles, blend ok\n";
  return 0;
}
