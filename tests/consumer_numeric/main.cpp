// Blends a hierarchy file through the installed numeric library alone:
//   numeric_consumer HIERARCHY.json A.poly B.poly ...
// exits 0 when the blend that weighs only shape s reproduces shape s and
// an even blend is simple.
#include <polyblend/numeric.h>

#ifdef CGAL_VERSION_NR
#error "a header of the numeric world included CGAL"
#endif

#include <cmath>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  const polyblend::Numeric_hierarchy hierarchy =
      polyblend::numeric_hierarchy_of(polyblend::read_hierarchy_json(argv[1]));
  const std::size_t n = hierarchy.shape_count();
  for (std::size_t s = 0; s < n; ++s) {
    std::vector<double> weights(n, 0.0);
    weights[s] = 1.0;
    const polyblend::Polygon_2d blended = polyblend::blend(hierarchy, weights);
    const polyblend::Polygon_2d input = polyblend::read_poly(argv[2 + s]);
    for (std::size_t i = 0; i < input.size(); ++i)
      if (std::abs(blended[i].x - input[i].x) > 1e-9 || std::abs(blended[i].y - input[i].y) > 1e-9) return 1;
  }
  const polyblend::Polygon_2d even = polyblend::blend(hierarchy, std::vector<double>(n, 1.0 / n));
  if (!polyblend::check_simple(even)) return 1;
  std::cout << "numeric consumer: " << hierarchy.triangle_count() << " triangles, blends ok\n";
  return 0;
}
