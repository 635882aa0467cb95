// Outlines from other programs: a WKT POLYGON and an SVG path, with different
// vertex counts and no correspondence, made into corresponding shapes and
// blended, the blends drawn in a strip.
//   read_wkt_and_svg OUT.svg SHAPE.wkt SHAPE.svg
#include <polyblend/polyblend.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: read_wkt_and_svg OUT.svg SHAPE.wkt SHAPE.svg\n";
    return 2;
  }
  // The outer ring of the WKT polygon; the SVG's first path, its curves
  // flattened to a tolerance relative to the drawing's size.
  const std::vector<polyblend::Polygon_2d> outlines{polyblend::read_wkt_polygon(argv[2]),
                                                    polyblend::read_svg_file(argv[3])};
  std::cout << "read " << outlines[0].size() << " and " << outlines[1].size() << " vertices\n";

  // 120 vertices each by arc length, both counterclockwise, the second
  // started where it best matches the first's vertex 0 (turning function).
  const std::vector<polyblend::Polygon_2d> shapes = polyblend::corresponding_outlines(outlines, 120);

  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<std::vector<Kernel::Point_2>> exact(shapes.size());
  for (std::size_t s = 0; s < shapes.size(); ++s)
    for (const polyblend::Point_2d& p : shapes[s]) exact[s].emplace_back(p.x, p.y);
  // The blender reads the numeric hierarchy, which must outlive it.
  const polyblend::Numeric_hierarchy hierarchy =
      polyblend::make_numeric_hierarchy(polyblend::Compatible_hierarchy_2<>(exact));
  polyblend::Blender blender(hierarchy);

  const int frames = 5;
  polyblend::Svg_canvas strip(frames, 1, 160);
  for (int k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / (frames - 1);
    strip.fit(k, 0, shapes);
    strip.polygon(k, 0, blender.blend({1 - t, t}),
                  "fill=\"#3b7dd8\" fill-opacity=\"0.4\" stroke=\"#123\" stroke-width=\"1.5\"");
    strip.caption(k, 0, "t = " + std::to_string(t).substr(0, 4));
  }
  strip.save(argv[1]);
  std::cout << "wrote " << argv[1] << '\n';
  return 0;
}
