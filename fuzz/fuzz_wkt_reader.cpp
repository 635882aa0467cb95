// The WKT polygon reader on arbitrary bytes.
#include "fuzz_input.h"

#include <polyblend/io/wkt.h>

void polyblend_fuzz::wkt_reader(const std::uint8_t* data, std::size_t size) {
  refusals_are_fine([&] {
    auto in = as_stream(data, size);
    polyblend::read_wkt_polygon(in, "fuzz.wkt");
  });
}

POLYBLEND_FUZZ_TARGET(wkt_reader)
