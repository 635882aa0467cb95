// The blend spec reader on arbitrary bytes. The spec is read as if it were
// a file in examples/specs, so that the shape paths of the seeds resolve and
// the checks against the shapes run too.
#include "fuzz_input.h"

#include <polyblend/io/blend_spec.h>

void polyblend_fuzz::blend_spec(const std::uint8_t* data, std::size_t size) {
  refusals_are_fine([&] {
    auto in = as_stream(data, size);
    polyblend::read_blend_spec(in, POLYBLEND_FUZZ_SPEC_DIR "/fuzz.json");
  });
}

POLYBLEND_FUZZ_TARGET(blend_spec)
