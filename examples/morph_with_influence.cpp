// A morph of two shapes influenced locally by a third (paper Fig. 12f), over
// the same morph without the influence (Fig. 12g): the spec's keyframes, then
// keys at the same times that just move the weight from the first shape to
// the second.
//   morph_with_influence SPEC.json OUT.svg
#include <polyblend/polyblend.h>

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: morph_with_influence SPEC.json OUT.svg\n";
    return 2;
  }
  polyblend::Spec_morph influenced(argv[1]);
  polyblend::Blend_spec plain_spec = influenced.spec();
  for (polyblend::Blend_spec_group& group : plain_spec.groups)
    for (polyblend::Weight_key& key : group.keyframes) key.weights = {1 - key.time, key.time, 0};
  polyblend::Spec_morph plain(plain_spec, influenced.shapes());

  const int frames = 7;
  std::vector<polyblend::Polygon_2d> strip;
  std::vector<std::string> captions;
  for (polyblend::Spec_morph* morph : {&influenced, &plain})
    for (int k = 0; k < frames; ++k) {
      const double t = k / (frames - 1.0);
      strip.push_back(morph->frame(t));
      char caption[48];
      std::snprintf(caption, sizeof caption, "%st = %.2f", k ? "" : (morph == &plain ? "plain, " : "influenced, "), t);
      captions.push_back(caption);
    }
  polyblend::write_strip_svg(argv[2], strip, influenced.shapes(), captions, 2, 150);
  std::cout << "wrote " << argv[2] << '\n';
  return 0;
}
