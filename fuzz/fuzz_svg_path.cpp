// The SVG path data reader on arbitrary bytes as the `d` attribute.
#include "fuzz_input.h"

#include <polyblend/io/svg_path.h>

void polyblend_fuzz::svg_path(const std::uint8_t* data, std::size_t size) {
  refusals_are_fine(
      [&] { polyblend::read_svg_path(std::string(reinterpret_cast<const char*>(data), size), {}, "fuzz.svg"); });
}

POLYBLEND_FUZZ_TARGET(svg_path)
