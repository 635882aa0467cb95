// Every input with which a fuzz target (fuzz/) found a crash, a hang or a
// broken property, replayed through that target: tests/data/fuzz/TARGET/
// holds them, each file named after what it broke. The committed seeds
// (fuzz/seeds/TARGET/) are replayed too, so that every build checks the
// targets' properties on them, not only the fuzzing one.
#include "fuzz_input.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using Target = void (*)(const std::uint8_t*, std::size_t);

std::vector<std::filesystem::path> inputs_of(const std::string& target) {
  std::vector<std::filesystem::path> out;
  for (const std::filesystem::path dir : {std::filesystem::path(POLYBLEND_TEST_DATA_DIR) / "fuzz" / target,
                                          std::filesystem::path(POLYBLEND_FUZZ_SEED_DIR) / target})
    if (std::filesystem::exists(dir))
      for (const auto& entry : std::filesystem::directory_iterator(dir)) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const std::string& target, Target run) {
  for (const std::filesystem::path& input : inputs_of(target)) {
    std::ifstream in(input, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NO_THROW(run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) << input;
  }
}

}  // namespace

TEST(Fuzz_regressions, PolyReader) { replay("poly_reader", polyblend_fuzz::poly_reader); }
TEST(Fuzz_regressions, WktReader) { replay("wkt_reader", polyblend_fuzz::wkt_reader); }
TEST(Fuzz_regressions, SvgPath) { replay("svg_path", polyblend_fuzz::svg_path); }
TEST(Fuzz_regressions, BlendSpec) { replay("blend_spec", polyblend_fuzz::blend_spec); }
TEST(Fuzz_regressions, HierarchyJson) { replay("hierarchy_json", polyblend_fuzz::hierarchy_json); }
TEST(Fuzz_regressions, ConstructBlend) { replay("construct_blend", polyblend_fuzz::construct_blend); }
TEST(Fuzz_regressions, Resample) { replay("resample", polyblend_fuzz::resample); }
TEST(Fuzz_regressions, TurningDistance) { replay("turning_distance", polyblend_fuzz::turning_distance); }
TEST(Fuzz_regressions, SvgDocument) { replay("svg_document", polyblend_fuzz::svg_document); }
TEST(Fuzz_regressions, SpecBlend) { replay("spec_blend", polyblend_fuzz::spec_blend); }
TEST(Fuzz_regressions, ViewRequest) { replay("view_request", polyblend_fuzz::view_request); }
TEST(Fuzz_regressions, CgalPolygon) { replay("cgal_polygon", polyblend_fuzz::cgal_polygon); }
