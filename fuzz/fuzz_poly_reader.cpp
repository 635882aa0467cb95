// The .poly reader on arbitrary bytes; what it accepts must write and read
// back to the same polygon.
#include "fuzz_input.h"

#include <polyblend/io/poly.h>

void polyblend_fuzz::poly_reader(const std::uint8_t* data, std::size_t size) {
  refusals_are_fine([&] {
    auto in = as_stream(data, size);
    const polyblend::Polygon_2d polygon = polyblend::read_poly(in, "fuzz.poly");
    std::stringstream text;
    polyblend::write_poly(text, polygon);
    if (polyblend::read_poly(text, "written.poly") != polygon)
      violated("a polygon read does not write and read back the same");
  });
}

POLYBLEND_FUZZ_TARGET(poly_reader)
