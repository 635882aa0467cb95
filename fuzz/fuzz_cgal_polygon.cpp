// The reader of CGAL's polygon stream format on arbitrary bytes.
#include "fuzz_input.h"

#include <polyblend/io/cgal_polygon.h>

void polyblend_fuzz::cgal_polygon(const std::uint8_t* data, std::size_t size) {
  refusals_are_fine([&] {
    auto in = as_stream(data, size);
    polyblend::read_cgal_polygon(in, "fuzz.dat");
  });
}

POLYBLEND_FUZZ_TARGET(cgal_polygon)
