// The turning-function distance of two shapes (Arkin et al. 1991), drawn as
// the two shapes and their turning functions, the first shifted and rotated
// as the distance aligns it.
//   turning_distance OUT.svg A.poly B.poly
#include <polyblend/polyblend.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: turning_distance OUT.svg A.poly B.poly\n";
    return 2;
  }
  const polyblend::Polygon_2d a = polyblend::read_poly(argv[2]), b = polyblend::read_poly(argv[3]);

  // The distance minimises over where A starts (shift) and how it is turned
  // (rotation); both are returned with it.
  const polyblend::Turning_distance_result r = polyblend::turning_function_distance_details(a, b);
  std::cout << "distance " << r.distance << ", shift " << r.shift << ", rotation " << r.rotation << '\n';
  polyblend::write_turning_distance_svg(argv[1], a, b, r);
  return 0;
}
