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
  const polyblend::Blend_spec spec = polyblend::read_blend_spec(argv[1]);
  std::vector<polyblend::Polygon_2d> inputs;
  std::vector<std::vector<CGAL::Epick::Point_2>> shapes;
  for (const std::string& file : spec.shapes) {
    inputs.push_back(polyblend::read_poly(file));
    shapes.emplace_back();
    for (const polyblend::Point_2d& p : inputs.back()) shapes.back().emplace_back(p.x, p.y);
  }
  const polyblend::Numeric_hierarchy hierarchy =
      polyblend::make_numeric_hierarchy(polyblend::Compatible_hierarchy_2<>(shapes));
  polyblend::Blender blender(hierarchy);
  polyblend::Group_weights weights(spec.groups.size(), spec.shapes.size());
  weights.assign(polyblend::weight_tracks(spec), 0.0);

  const double sigmas[] = {0.1, 4.0, 40.0};
  polyblend::Svg_canvas strip(3, 1, 240);
  for (int k = 0; k < 3; ++k) {
    // The information weights depend on sigma only: one field per value.
    const polyblend::Weight_field field(hierarchy.topology(), polyblend::vertex_groups(spec), sigmas[k], spec.epsilon);
    const polyblend::Polygon_2d& blended = blender.blend(field.mix(weights));
    strip.fit(k, 0, inputs);
    strip.polygon(k, 0, blended, "fill=\"#3b7dd8\" fill-opacity=\"0.4\" stroke=\"#123\" stroke-width=\"1.5\"");
    strip.caption(k, 0, "sigma = " + polyblend::format_double(sigmas[k]));
  }
  strip.save(argv[2]);
  std::cout << "wrote " << argv[2] << '\n';
  return 0;
}
