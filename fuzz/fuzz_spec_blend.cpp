// Blend specs end to end on arbitrary bytes: read as if in examples/specs
// (so that the shape paths of the seeds resolve), their hierarchy built, and
// the frames at t = 0, 0.37 and 1 blended through the weight field and the
// keyframes. A refusal is fine; a frame with the wrong vertex count or a
// point that is not finite, and any crash, are bugs.
#include "fuzz_input.h"

#include <polyblend/io/blend_spec.h>
#include <polyblend/morph.h>

#include <cmath>

void polyblend_fuzz::spec_blend(const std::uint8_t* data, std::size_t size) {
  refusals_are_fine([&] {
    auto in = as_stream(data, size);
    polyblend::Spec_morph morph(polyblend::read_blend_spec(in, POLYBLEND_FUZZ_SPEC_DIR "/fuzz.json"), {});
    for (const double t : {0.0, 0.37, 1.0}) {
      const polyblend::Polygon_2d& frame = morph.frame(t);
      if (frame.size() != morph.shapes().front().size()) violated("a frame has the wrong vertex count");
      for (const polyblend::Point_2d& p : frame)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) violated("a frame has a point that is not finite");
    }
  });
}

POLYBLEND_FUZZ_TARGET(spec_blend)
