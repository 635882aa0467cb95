// Blends three corresponding shapes at several weights and draws the
// results in a strip, like the paper's Fig. 1 (f, g).
//   blend_three_shapes OUT.svg A.poly B.poly C.poly
#include <polyblend/polyblend.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: blend_three_shapes OUT.svg A.poly B.poly C.poly\n";
    return 2;
  }
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<polyblend::Polygon_2d> inputs;
  std::vector<std::vector<Kernel::Point_2>> shapes;
  for (int i = 2; i < argc; ++i) {
    inputs.push_back(polyblend::read_poly(argv[i]));
    shapes.emplace_back();
    for (const polyblend::Point_2d& p : inputs.back()) shapes.back().emplace_back(p.x, p.y);
  }

  // Build once (exact), then blend on the floating-point copy as often as needed.
  const polyblend::Numeric_hierarchy hierarchy =
      polyblend::make_numeric_hierarchy(polyblend::Compatible_hierarchy_2<>(shapes));
  polyblend::Blender blender(hierarchy);

  const std::vector<std::vector<double>> mixes{
      {1, 0, 0}, {0.5, 0.5, 0}, {0, 1, 0}, {0, 0.5, 0.5}, {0, 0, 1}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, {1, 0.5, 0.25}};
  polyblend::Svg_canvas strip(static_cast<int>(mixes.size()), 1, 160);
  for (std::size_t k = 0; k < mixes.size(); ++k) {
    const polyblend::Polygon_2d& blended = blender.blend(mixes[k]);
    const int column = static_cast<int>(k);
    strip.fit(column, 0, inputs);
    strip.polygon(column, 0, blended, "fill=\"#3b7dd8\" fill-opacity=\"0.4\" stroke=\"#123\" stroke-width=\"1.5\"");
    char caption[64];
    std::snprintf(caption, sizeof caption, "%.2g / %.2g / %.2g", mixes[k][0], mixes[k][1], mixes[k][2]);
    strip.caption(column, 0, caption);
  }
  strip.save(argv[1]);
  std::cout << "wrote " << argv[1] << '\n';
  return 0;
}
