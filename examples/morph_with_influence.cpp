// A morph of two shapes influenced locally by a third (paper Fig. 12f), over
// the same morph without the influence (Fig. 12g): the spec's keyframes, then
// keys at the same times that just move the weight from the first shape to
// the second.
//   morph_with_influence SPEC.json OUT.svg
#include <polyblend/polyblend.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: morph_with_influence SPEC.json OUT.svg\n";
    return 2;
  }
  polyblend::Blend_spec spec = polyblend::read_blend_spec(argv[1]);
  std::vector<polyblend::Polygon_2d> inputs;
  std::vector<std::vector<CGAL::Epick::Point_2>> shapes;
  for (const std::string& file : spec.shapes) {
    inputs.push_back(polyblend::read_poly(file));
    shapes.emplace_back();
    for (const polyblend::Point_2d& p : inputs.back()) shapes.back().emplace_back(p.x, p.y);
  }
  const polyblend::Numeric_hierarchy hierarchy =
      polyblend::make_numeric_hierarchy(polyblend::Compatible_hierarchy_2<>(shapes));
  const polyblend::Weight_field field(hierarchy.topology(), polyblend::vertex_groups(spec), spec.sigma, spec.epsilon);
  polyblend::Blender blender(hierarchy);
  const std::vector<polyblend::Weight_track> influenced = polyblend::weight_tracks(spec);
  for (polyblend::Blend_spec_group& group : spec.groups)
    for (polyblend::Weight_key& key : group.keyframes) {
      key.weights = {1 - key.time, key.time, 0};
    }
  const std::vector<polyblend::Weight_track> plain = polyblend::weight_tracks(spec);

  const int frames = 7;
  polyblend::Svg_canvas strip(frames, 2, 150);
  polyblend::Group_weights weights(spec.groups.size(), spec.shapes.size());
  for (int row = 0; row < 2; ++row)
    for (int k = 0; k < frames; ++k) {
      const double t = k / (frames - 1.0);
      weights.assign(row == 0 ? influenced : plain, t);
      strip.fit(k, row, inputs);
      strip.polygon(k, row, blender.blend(field.mix(weights)),
                    "fill=\"#3b7dd8\" fill-opacity=\"0.4\" stroke=\"#123\" stroke-width=\"1.5\"");
      char caption[48];
      std::snprintf(caption, sizeof caption, "%st = %.2f", k ? "" : (row == 0 ? "influenced, " : "plain, "), t);
      strip.caption(k, row, caption);
    }
  strip.save(argv[2]);
  std::cout << "wrote " << argv[2] << '\n';
  return 0;
}
