// The turning-function distance of two shapes (Arkin et al. 1991), drawn as
// the two shapes and their turning functions, the first shifted and rotated
// as the distance aligns it.
//   turning_distance OUT.svg A.poly B.poly
#include <polyblend/polyblend.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace {

const double two_pi = 2 * polyblend::pi;

// Theta(x) for any x: the pieces on [0, 1), and Theta(x + 1) = Theta(x) + 2 pi.
double theta(const polyblend::Turning_function& f, double x) {
  const double turns = std::floor(x);
  const auto piece = std::upper_bound(f.breakpoints.begin(), f.breakpoints.end(), x - turns) - f.breakpoints.begin() - 1;
  return f.angles[static_cast<std::size_t>(piece)] + two_pi * turns;
}

// The staircase of s -> Theta(s + shift) + rotation over s in [0, 1], with s
// drawn 2 pi long so that one unit of arc length looks like a full turn.
polyblend::Polygon_2d staircase(const polyblend::Turning_function& f, double shift, double rotation) {
  std::vector<double> starts{0.0};
  for (double b : f.breakpoints) starts.push_back(b - shift - std::floor(b - shift));
  std::sort(starts.begin(), starts.end());
  starts.push_back(1.0);
  polyblend::Polygon_2d graph;
  for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
    // The middle of the step, not its end, decides its piece despite rounding.
    const double level = theta(f, (starts[k] + starts[k + 1]) / 2 + shift) + rotation;
    graph.push_back({two_pi * starts[k], level});
    graph.push_back({two_pi * starts[k + 1], level});
  }
  return graph;
}

}  // namespace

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

  const polyblend::Polygon_2d theta_a = staircase(polyblend::turning_function(a), r.shift, r.rotation);
  const polyblend::Polygon_2d theta_b = staircase(polyblend::turning_function(b), 0.0, 0.0);
  polyblend::Svg_canvas canvas(3, 1, 260);
  canvas.fit(0, 0, {a});
  canvas.polygon(0, 0, a, "fill=\"#d8573b\" fill-opacity=\"0.3\" stroke=\"#7a2a17\" stroke-width=\"1.5\"");
  canvas.caption(0, 0, "A");
  canvas.fit(1, 0, {b});
  canvas.polygon(1, 0, b, "fill=\"#3b7dd8\" fill-opacity=\"0.3\" stroke=\"#123\" stroke-width=\"1.5\"");
  canvas.caption(1, 0, "B");
  canvas.fit(2, 0, {theta_a, theta_b});
  canvas.polyline(2, 0, theta_a, "fill=\"none\" stroke=\"#d8573b\" stroke-width=\"1.5\"");
  canvas.polyline(2, 0, theta_b, "fill=\"none\" stroke=\"#3b7dd8\" stroke-width=\"1.5\"");
  canvas.caption(2, 0, "turning functions, distance " + std::to_string(r.distance).substr(0, 5));
  canvas.save(argv[1]);
  return 0;
}
