// The long property run (doc/reliability.md), outside ctest:
//   property_run [SETS [SEED]]     (default 5000 sets, seed 1)
// For every random set of 1 to 4 polygons of 3 to 40 vertices (random
// doubles, or integer grids that bring collinear and touching vertices,
// at scales from 1e-200 to 1e200), it checks the properties that must hold
// for any input:
// - the construction with the default kernel either refuses with
//   Construction_error (or Invalid_input, when scaling rounded a shape into
//   one that is not simple) or gives hierarchies that verify exactly; every
//   10th set is also built and verified with exact constructions;
// - a blend with random weights has finite points, with and without repair,
//   or, for a set scaled beyond the blend's range, is refused;
// - with repair, the output is simple, and the report's verdict agrees with
//   check_simple on it.
// Prints the counts and every violation; exit 1 when there is one.
#include "test_support.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

using namespace polyblend;
using namespace polyblend_test;

namespace {

struct Tally {
  std::size_t sets = 0, verified = 0, verified_exact = 0, refused = 0, rounded_invalid = 0, beyond_blend_range = 0,
              blends = 0, repaired = 0, repaired_simple = 0, violations = 0;
};

void violation(Tally& tally, unsigned seed, std::size_t set, const std::string& what) {
  ++tally.violations;
  std::printf("violation: seed %u, set %zu: %s\n", seed, set, what.c_str());
}

bool finite(const Polygon_2d& polygon) {
  for (const Point_2d& p : polygon)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return true;
}

template <class K>
std::vector<std::vector<typename K::Point_2>> scaled(const std::vector<std::vector<Epick::Point_2>>& set,
                                                     double factor) {
  std::vector<std::vector<typename K::Point_2>> out;
  for (const auto& shape : set) {
    out.emplace_back();
    for (const auto& p : shape) out.back().emplace_back(p.x() * factor, p.y() * factor);
  }
  return out;
}

// Sets scaled beyond the blend's range (limits.h) are refused by the numeric
// hierarchy, which is counted, not a violation.
void check_blends(const Compatible_hierarchy_2<>& h, CGAL::Random& random, Tally& tally, unsigned seed,
                  std::size_t set) {
  std::optional<Numeric_hierarchy> numeric;
  try {
    numeric.emplace(make_numeric_hierarchy(h));
  } catch (const Invalid_input&) {
    ++tally.beyond_blend_range;
    return;
  }
  std::vector<double> weights;
  for (std::size_t s = 0; s < h.shape_count(); ++s) weights.push_back(random.get_double(0.01, 1));
  for (const bool repair : {false, true}) {
    Blender blender(*numeric, Blender_options{repair});
    const Polygon_2d& out = blender.blend(weights);
    ++tally.blends;
    if (!finite(out)) violation(tally, seed, set, repair ? "repaired blend not finite" : "blend not finite");
    if (!repair) continue;
    const Repair_report& report = blender.repair_report();
    tally.repaired += report.repaired;
    tally.repaired_simple += report.repaired && report.simple;
    if (report.simple != check_simple(out).simple)
      violation(tally, seed, set, "repair report disagrees with check_simple");
    if (!report.simple) violation(tally, seed, set, "repaired blend not simple");
  }
}

void check_set(CGAL::Random& random, Tally& tally, unsigned seed, std::size_t set) {
  const std::size_t shapes = 1 + set % 4;
  const std::size_t n = 3 + random.get_int(0, 38);
  // A grid of at least n + 2 points a side holds n distinct points many times over.
  const int grid = set % 3 == 0 ? static_cast<int>(n) + random.get_int(0, 20) : 0;
  const double scale = set % 5 == 0 ? std::pow(10.0, random.get_int(-200, 201)) : 1.0;
  const auto base = random_set<Epick>(shapes, n, random, grid);
  ++tally.sets;
  try {
    const Compatible_hierarchy_2<> h(scaled<Epick>(base, scale));
    const Verification_result verdict = verify_hierarchy(h);
    if (!verdict) return violation(tally, seed, set, verdict.message());
    ++tally.verified;
    if (set % 10 == 0) {
      const Compatible_hierarchy_2<Epeck_hierarchy_traits> exact(scaled<Epeck>(base, scale));
      const Verification_result exact_verdict = verify_hierarchy(exact);
      if (!exact_verdict) return violation(tally, seed, set, "epeck: " + exact_verdict.message());
      ++tally.verified_exact;
    }
    check_blends(h, random, tally, seed, set);
  } catch (const Construction_error&) {
    ++tally.refused;
  } catch (const Invalid_input&) {
    ++tally.rounded_invalid;  // scaling rounded the coordinates into a shape that is not simple
  } catch (const std::exception& e) {
    violation(tally, seed, set, std::string("unexpected exception: ") + e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t sets = argc > 1 ? std::stoul(argv[1]) : 5000;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::stoul(argv[2])) : 1;
  CGAL::Random random(seed);
  Tally tally;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t set = 0; set < sets; ++set) check_set(random, tally, seed, set);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "sets %zu: verified %zu (exact kernel %zu), refused by the construction %zu, "
      "not simple after scaling %zu; beyond the blend range %zu, blends %zu, "
      "repaired %zu of which simple %zu; violations %zu; %.0f s\n",
      tally.sets, tally.verified, tally.verified_exact, tally.refused, tally.rounded_invalid, tally.beyond_blend_range,
      tally.blends, tally.repaired, tally.repaired_simple, tally.violations, seconds);
  return tally.violations == 0 ? 0 : 1;
}
