// Blends three corresponding shapes at several weights and draws the
// results in a strip, like the paper's Fig. 1 (f, g).
//   blend_three_shapes OUT.svg A.poly B.poly C.poly
#include <polyblend/polyblend.h>

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: blend_three_shapes OUT.svg A.poly B.poly C.poly\n";
    return 2;
  }
  // Built once (exactly), then blended on its floating-point copy as often as needed.
  polyblend::Morph morph(polyblend::read_shape_files({argv[2], argv[3], argv[4]}));

  const std::vector<std::vector<double>> mixes{
      {1, 0, 0}, {0.5, 0.5, 0}, {0, 1, 0}, {0, 0.5, 0.5}, {0, 0, 1}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, {1, 0.5, 0.25}};
  std::vector<polyblend::Polygon_2d> blends;
  std::vector<std::string> captions;
  for (const std::vector<double>& weights : mixes) {
    blends.push_back(morph.blend(weights));
    char caption[64];
    std::snprintf(caption, sizeof caption, "%.2g / %.2g / %.2g", weights[0], weights[1], weights[2]);
    captions.push_back(caption);
  }
  polyblend::write_strip_svg(argv[1], blends, morph.shapes(), captions);
  std::cout << "wrote " << argv[1] << '\n';
  return 0;
}
