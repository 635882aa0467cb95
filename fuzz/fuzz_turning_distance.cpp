// The turning-function distance of two outlines that the fuzzer chooses:
// per outline its vertex count 3 to 34 and its points as grid_outline reads
// them. Outlines that are not simple are refused with Invalid_input; a
// distance that is negative or not finite, one that differs from the
// distance the other way round by more than rounding, a shape's distance
// from itself above rounding, and any crash are bugs.
#include "fuzz_input.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/correspondence/Turning_function_2.h>

#include <cmath>

void polyblend_fuzz::turning_distance(const std::uint8_t* data, std::size_t size) {
  Byte_source bytes(data, size);
  const polyblend::Polygon_2d a = grid_outline(bytes, 3 + bytes.next() % 32);
  const polyblend::Polygon_2d b = grid_outline(bytes, 3 + bytes.next() % 32);
  refusals_are_fine([&] {
    polyblend::require_simple(a, 0);
    polyblend::require_simple(b, 1);
    const double ab = polyblend::turning_function_distance(a, b), ba = polyblend::turning_function_distance(b, a);
    if (!(ab >= 0) || !std::isfinite(ab)) violated("a distance is negative or not finite");
    if (std::abs(ab - ba) > 1e-6 * (1 + ab)) violated("the distance depends on the order of the shapes");
    if (polyblend::turning_function_distance(a, a) > 1e-6) violated("a shape is away from itself");
  });
}

POLYBLEND_FUZZ_TARGET(turning_distance)
