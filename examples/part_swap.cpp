// A part swap (paper Fig. 1h, Fig. 10) at three blending coefficients: the
// spec's groups keep their own weights, sigma says how far each group's
// influence spreads over the hierarchy.
//   part_swap SPEC.json OUT.svg
#include <polyblend/polyblend.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: part_swap SPEC.json OUT.svg\n";
    return 2;
  }
  polyblend::Spec_morph swap(argv[1]);
  std::vector<polyblend::Polygon_2d> blends;
  std::vector<std::string> captions;
  for (const double sigma : {0.1, 4.0, 40.0}) {
    // The same groups and weights, their influence spread by sigma.
    polyblend::Blend_spec frame = swap.spec();
    frame.sigma = sigma;
    blends.push_back(swap.frame(frame));
    captions.push_back("sigma = " + polyblend::format_double(sigma));
  }
  polyblend::write_strip_svg(argv[2], blends, swap.shapes(), captions, 1, 240);
  std::cout << "wrote " << argv[2] << '\n';
  return 0;
}
