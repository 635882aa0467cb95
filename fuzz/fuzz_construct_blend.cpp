// Construction, exact verification and blending (with and without the
// self-intersection repair) on small shapes that the fuzzer chooses.
//
// The bytes decode as: a header byte (shape count 2 or 3, size restriction
// on or off, repair on or off), the vertex count 3 to 12, then per shape a
// binary exponent and a signed byte pair per vertex, so that the shapes lie
// on small integer grids scaled anywhere from subnormal to near-overflow
// magnitudes; the bytes left over are the weights. Shapes that are not
// valid are refused with Invalid_input, which is fine; a hierarchy that the
// exact verifier rejects is a bug, and so are a blend that is not finite, a
// shape of weight 1 that does not come out exactly, a repaired blend that
// is not simple and any crash.
#include "fuzz_input.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/hierarchy/verify_hierarchy.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using polyblend_fuzz::Byte_source;
using Traits = polyblend::Epick_hierarchy_traits;
using Point = Traits::Point_2;

struct Case {
  std::vector<std::vector<Point>> shapes;
  std::vector<double> weights;
  bool size_restriction = true;
  bool repair = false;
};

Case decode(Byte_source& bytes) {
  Case c;
  const std::uint8_t header = bytes.next();
  const std::size_t shape_count = 2 + (header & 1);
  c.size_restriction = (header & 2) != 0;
  c.repair = (header & 4) != 0;
  const std::size_t vertex_count = 3 + bytes.next() % 10;
  for (std::size_t s = 0; s < shape_count; ++s) {
    c.shapes.emplace_back();
    for (const polyblend::Point_2d& p : polyblend_fuzz::grid_outline(bytes, vertex_count))
      c.shapes.back().emplace_back(p.x, p.y);
  }
  for (std::size_t s = 0; s < shape_count; ++s) c.weights.push_back(bytes.empty() ? 1.0 : bytes.next() / 255.0);
  return c;
}

bool finite(const polyblend::Polygon_2d& polygon) {
  for (const polyblend::Point_2d& p : polygon)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return true;
}

}  // namespace

void polyblend_fuzz::construct_blend(const std::uint8_t* data, std::size_t size) {
  Byte_source bytes(data, size);
  const Case c = decode(bytes);
  refusals_are_fine([&] {
    polyblend::Compatible_hierarchy_options options;
    options.size_restriction = c.size_restriction;
    const polyblend::Compatible_hierarchy_2<Traits> h(c.shapes, options);
    const polyblend::Verification_result verdict = polyblend::verify_hierarchy(h);
    if (!verdict) violated("the hierarchy built does not verify: " + verdict.message());
    // Refused with Invalid_input where doubles cannot hold the blend; finite otherwise.
    const polyblend::Numeric_hierarchy numeric = polyblend::make_numeric_hierarchy(h);
    polyblend::Blender blender(numeric, polyblend::Blender_options{c.repair});
    for (const bool scaling : {false, true}) {
      const polyblend::Polygon_2d& blend = blender.blend(c.weights, scaling);
      if (!finite(blend)) violated("a blend has a point that is not finite");
      if (c.repair && !polyblend::check_simple(blend)) violated("a repaired blend is not simple");
    }
    for (std::size_t s = 0; s < c.shapes.size(); ++s) {
      std::vector<double> unit(c.shapes.size(), 0.0);
      unit[s] = 1.0;
      const polyblend::Polygon_2d& blend = blender.blend(unit, false);
      for (std::size_t v = 0; v < blend.size(); ++v)
        if (blend[v].x != c.shapes[s][v].x() || blend[v].y != c.shapes[s][v].y())
          violated("shape " + std::to_string(s) + " of weight 1 does not come out exactly");
    }
  });
}

POLYBLEND_FUZZ_TARGET(construct_blend)
