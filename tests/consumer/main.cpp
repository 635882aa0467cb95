// Builds, verifies and blends the hierarchies of two squares through the
// installed package, with the inexact and the exact kernel (whose numbers
// the consumer makes and the library computes with); exits 0 when all of it
// works.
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
  using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
  std::vector<std::vector<Exact::Point_2>> exact_shapes;
  for (const auto& shape : shapes) {
    exact_shapes.emplace_back();
    for (const Point& p : shape) exact_shapes.back().emplace_back(Exact::FT(p.x()) / 3, Exact::FT(p.y()) / 3);
  }
  const polyblend::Compatible_hierarchy_2<polyblend::Epeck_hierarchy_traits> exact(exact_shapes);
  if (!polyblend::verify_hierarchy(exact)) return 1;
  std::cout << "consumer: " << hierarchy.topology().triangles().size() << " triangles, blend ok; exact kernel "
            << exact.topology().triangles().size() << " triangles\n";
  return 0;
}
