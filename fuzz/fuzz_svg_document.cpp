// The SVG document reader on arbitrary bytes as a whole file: finding the
// path element and its data, then reading it. A refusal with the file's
// name is fine; a polygon with a point that is not finite, and any crash,
// are bugs.
#include "fuzz_input.h"

#include <polyblend/io/svg_document.h>

#include <cmath>

void polyblend_fuzz::svg_document(const std::uint8_t* data, std::size_t size) {
  refusals_are_fine([&] {
    auto in = as_stream(data, size);
    for (const polyblend::Point_2d& p : polyblend::read_svg_document(in, "fuzz.svg"))
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) violated("a point is not finite");
  });
}

POLYBLEND_FUZZ_TARGET(svg_document)
