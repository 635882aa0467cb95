// Correspondence (corresponding_outlines) on outlines that the fuzzer
// chooses. The bytes decode as: a header byte (2 or 3 outlines, starts
// aligned or not), the output count n = 3 to 66, then per outline its
// vertex count 3 to 34 and its points as grid_outline reads them. Outlines
// that are not simple are refused with Invalid_input, which is fine; an
// output that does not have n vertices, is not finite or is not simple is
// a bug, and so is any crash.
#include "fuzz_input.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/correspondence/resample.h>

#include <cmath>
#include <vector>

void polyblend_fuzz::resample(const std::uint8_t* data, std::size_t size) {
  Byte_source bytes(data, size);
  const std::uint8_t header = bytes.next();
  polyblend::Correspondence_options options;
  options.align_starts = (header & 2) != 0;
  const std::size_t n = 3 + bytes.next() % 64;
  std::vector<polyblend::Polygon_2d> outlines;
  for (std::size_t s = 0; s < 2 + (header & 1u); ++s) outlines.push_back(grid_outline(bytes, 3 + bytes.next() % 32));
  refusals_are_fine([&] {
    for (const polyblend::Polygon_2d& out : polyblend::corresponding_outlines(outlines, n, options)) {
      if (out.size() != n) violated("an outline does not have n vertices");
      for (const polyblend::Point_2d& p : out)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) violated("an outline has a point that is not finite");
      if (!polyblend::check_simple(out)) violated("an outline is not simple: " + polyblend::check_simple(out).reason);
    }
  });
}

POLYBLEND_FUZZ_TARGET(resample)
