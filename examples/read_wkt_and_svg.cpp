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
  // started where it best matches the first's vertex 0.
  polyblend::Morph morph(polyblend::corresponding_outlines(outlines, 120));
  std::vector<polyblend::Polygon_2d> blends;
  std::vector<std::string> captions;
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    blends.push_back(morph.at(t));
    captions.push_back("t = " + std::to_string(t).substr(0, 4));
  }
  polyblend::write_strip_svg(argv[1], blends, morph.shapes(), captions);
  std::cout << "wrote " << argv[1] << '\n';
  return 0;
}
