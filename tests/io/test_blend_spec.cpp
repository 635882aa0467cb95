// Tests of blend specs: reading, every refusal with its message, writing back,
// and the example specs driving real blends.
#include "test_geometry.h"
#include "test_support.h"

#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/handover.h>
#include <polyblend/io/blend_spec.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/io/wkt.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace polyblend;
using Json = nlohmann::json;
namespace fs = std::filesystem;

const std::string set_dir = polyblend_test::data_dir() + "/sets/animals-ph-dog-cat-horse-n200/";
const std::string examples_dir = polyblend_test::data_dir() + "/../../examples/specs/";

// A directory of its own for each test.
fs::path test_directory() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(testing::TempDir()) / "polyblend_blend_spec" / info->name();
  fs::create_directories(dir);
  return dir;
}

// A valid spec of the dog, cat and horse (200 vertices): head and body.
Json valid_spec() {
  return Json::parse(R"({
    "shapes": [")" + set_dir +
                     R"(ph-dog.poly", ")" + set_dir + R"(ph-cat.poly", ")" + set_dir + R"(ph-horse.poly"],
    "groups": [
      {"name": "head", "ranges": [[0, 40], [180, 199]], "colour": "#d62728"},
      {"name": "body", "ranges": [[41, 179]], "scaling": true}
    ],
    "weights": {
      "head": [0, 1, 0],
      "body": [{"t": 0, "weights": [1, 0, 0]}, {"t": 0.5, "weights": [0, 0, 1]}, {"t": 1, "weights": [0, 1, 0]}]
    },
    "sigma": 2
  })");
}

fs::path write_file(const fs::path& dir, const std::string& text) {
  const fs::path path = dir / "spec.json";
  std::ofstream(path) << text;
  return path;
}

// The message refusing `text`, without the directory of the file.
std::string refusal(const std::string& text) {
  const fs::path dir = test_directory();
  try {
    read_blend_spec(write_file(dir, text).string());
  } catch (const File_error& e) {
    const std::string message = e.what(), prefix = dir.string() + "/";
    return message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size()) : message;
  }
  return "accepted";
}

std::string refusal(const Json& spec) { return refusal(spec.dump(2)); }

// A spec may name shapes in any format the library reads: the vertex count
// check reads .wkt and .svg files as such, and read_shape_file gives the
// same points as the .poly they were written from.
TEST(BlendSpec, ShapesMayBeWktOrSvg) {
  const fs::path dir = test_directory();
  const Polygon_2d cat = read_poly(set_dir + "ph-cat.poly"), horse = read_poly(set_dir + "ph-horse.poly");
  std::ofstream(dir / "cat.wkt") << to_wkt(cat) << "\n";
  std::ostringstream d;
  // SVG's y axis points down; the reader turns it up.
  for (std::size_t i = 0; i < horse.size(); ++i)
    d << (i == 0 ? "M " : " L ") << format_double(horse[i].x) << " " << format_double(-horse[i].y);
  std::ofstream(dir / "horse.svg") << "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"" << d.str()
                                   << " Z\"/></svg>\n";
  Json spec = valid_spec();
  spec["shapes"][1] = (dir / "cat.wkt").string();
  spec["shapes"][2] = (dir / "horse.svg").string();
  const Blend_spec read = read_blend_spec(write_file(dir, spec.dump()).string());
  ASSERT_EQ(read.shapes.size(), 3u);
  EXPECT_EQ(read_shape_file(read.shapes[1]), cat);
  EXPECT_EQ(read_shape_file(read.shapes[2]), horse);
  std::ofstream(dir / "horse.txt") << "not a shape\n";
  spec["shapes"][2] = (dir / "horse.txt").string();
  EXPECT_EQ(refusal(spec), "horse.txt: unknown shape format '.txt' (expected .poly, .wkt, .svg or .dat)");
}

TEST(BlendSpec, ReadsAValidSpec) {
  const fs::path path = write_file(test_directory(), valid_spec().dump());
  const Blend_spec spec = read_blend_spec(path.string());
  EXPECT_EQ(spec.source, path.string());
  ASSERT_EQ(spec.shapes.size(), 3u);
  EXPECT_EQ(spec.shapes[1], fs::path(set_dir + "ph-cat.poly").lexically_normal().string());
  ASSERT_EQ(spec.groups.size(), 2u);
  EXPECT_EQ(spec.groups[0].ranges, (std::vector<Vertex_range>{{0, 40}, {180, 199}}));
  EXPECT_EQ(spec.groups[0].colour, "#d62728");
  EXPECT_FALSE(spec.groups[0].scaling);
  EXPECT_TRUE(spec.groups[1].scaling);
  EXPECT_EQ(spec.groups[0].weights, (std::vector<double>{0, 1, 0}));
  EXPECT_TRUE(spec.groups[0].keyframes.empty());
  ASSERT_EQ(spec.groups[1].keyframes.size(), 3u);
  EXPECT_EQ(spec.groups[1].keyframes[1], (Weight_key{0.5, {0, 0, 1}}));
  EXPECT_EQ(spec.sigma, 2.0);
  EXPECT_EQ(spec.epsilon, default_weight_epsilon);
  EXPECT_EQ(spec.interpolation, Interpolation::linear);
  EXPECT_EQ(spec.frames, 1u);
  EXPECT_TRUE(spec.output.empty());
  EXPECT_EQ(frame_time(spec, 0), 0.0);

  const std::vector<Vertex_group> groups = vertex_groups(spec);
  EXPECT_TRUE(groups[1].scaling);
  const std::vector<Weight_track> tracks = weight_tracks(spec);
  EXPECT_EQ(tracks[1].at(0.25), (std::vector<double>{0.5, 0, 0.5}));
}

TEST(BlendSpec, ResolvesPathsAgainstTheSpecsDirectory) {
  const fs::path dir = test_directory();
  Json spec = valid_spec();
  const std::string relative = fs::path(set_dir).lexically_relative(dir).generic_string();
  spec["shapes"] = {relative + "ph-dog.poly", relative + "ph-cat.poly", relative + "ph-horse.poly"};
  spec["output"] = "out/frame.svg";
  spec["frames"] = 5;
  const Blend_spec read = read_blend_spec(write_file(dir, spec.dump()).string());
  EXPECT_TRUE(fs::equivalent(read.shapes[2], set_dir + "ph-horse.poly"));
  EXPECT_EQ(read.output, (dir / "out/frame.svg").string());
  EXPECT_EQ(frame_time(read, 4), 1.0);
  EXPECT_EQ(frame_time(read, 1), 0.25);
}

TEST(BlendSpec, WritesASpecThatReadsBackEqual) {
  const Blend_spec spec = read_blend_spec(examples_dir + "dog-to-duck-via-turkey.json");
  const fs::path path = test_directory() / "copy.json";
  write_blend_spec(path.string(), spec);
  const Blend_spec again = read_blend_spec(path.string());
  EXPECT_EQ(again, spec);
  std::ifstream in(path);
  const Json written = Json::parse(in);
  EXPECT_EQ(written["format"], "polyblend.blend");
  EXPECT_TRUE(fs::path(written["shapes"][0].get<std::string>()).is_relative());
  EXPECT_TRUE(written["weights"]["tail"].is_array());
}

TEST(BlendSpec, WritesPathsAsGivenWithoutADirectory) {
  Blend_spec spec;
  spec.shapes = {"a.poly"};
  spec.groups.push_back({"all", {{0, 9}}, "", false, {1}, {}});
  std::ostringstream out;
  write_blend_spec(out, spec);
  const Json written = Json::parse(out.str());
  EXPECT_EQ(written["shapes"][0], "a.poly");
  EXPECT_EQ(written["weights"]["all"], Json::array({1.0}));
  EXPECT_EQ(written["groups"][0].count("colour"), 0u);
}

// ---- refusals, one per kind of bad field ----------------------------------------

TEST(BlendSpecRefuses, InvalidJson) {
  EXPECT_EQ(refusal(std::string("{\"shapes\": [")).rfind("spec.json: not valid JSON (", 0), 0u);
}

TEST(BlendSpecRefuses, UnknownField) {
  Json spec = valid_spec();
  spec["sigmaa"] = 3;
  EXPECT_EQ(refusal(spec).rfind("spec.json: sigmaa: unknown field (the fields here are format, version,", 0), 0u);
  spec = valid_spec();
  spec["groups"][1]["color"] = "#000000";
  EXPECT_EQ(refusal(spec),
            "spec.json: groups[1].color: unknown field (the fields here are name, ranges, colour, scaling)");
}

TEST(BlendSpecRefuses, WrongFieldTypes) {
  Json spec = valid_spec();
  spec["sigma"] = "4";
  EXPECT_EQ(refusal(spec), "spec.json: sigma: expected a number");
  spec = valid_spec();
  spec["groups"][1]["scaling"] = "yes";
  EXPECT_EQ(refusal(spec), "spec.json: groups[1].scaling: expected true or false");
  spec = valid_spec();
  spec["groups"][0]["ranges"][1] = {180};
  EXPECT_EQ(refusal(spec), "spec.json: groups[0].ranges[1]: expected a range [first, last]");
  spec = valid_spec();
  spec["groups"][0]["ranges"][0][1] = 40.5;
  EXPECT_EQ(refusal(spec), "spec.json: groups[0].ranges[0][1]: expected a vertex id (a non-negative integer)");
  spec = valid_spec();
  spec["weights"]["head"][2] = "zero";
  EXPECT_EQ(refusal(spec), "spec.json: weights.head[2]: expected a number");
  spec = valid_spec();
  spec["frames"] = 2.5;
  EXPECT_EQ(refusal(spec), "spec.json: frames: expected a frame count (a non-negative integer)");
}

TEST(BlendSpecRefuses, MissingField) {
  Json spec = valid_spec();
  spec.erase("shapes");
  EXPECT_EQ(refusal(spec), "spec.json: shapes: missing field");
  spec = valid_spec();
  spec["weights"]["body"][1].erase("t");
  EXPECT_EQ(refusal(spec), "spec.json: weights.body[1].t: missing field");
}

TEST(BlendSpecRefuses, MissingShapeFile) {
  Json spec = valid_spec();
  spec["shapes"][1] = "no-such-shape.poly";
  const std::string message = refusal(spec);
  EXPECT_EQ(message.rfind("spec.json: shapes[1]: file \"", 0), 0u) << message;
  EXPECT_NE(message.find("no-such-shape.poly\" does not exist"), std::string::npos) << message;
}

TEST(BlendSpecRefuses, ShapeFileNameTheSystemCannotLookUp) {
  Json spec = valid_spec();
  spec["shapes"][1] = std::string(5000, 'x') + ".poly";
  const std::string message = refusal(spec);
  EXPECT_EQ(message.rfind("spec.json: shapes[1]: file \"", 0), 0u) << message;
  EXPECT_NE(message.find("cannot be looked up: File name too long"), std::string::npos) << message;
}

TEST(BlendSpecRefuses, UnknownGroup) {
  Json spec = valid_spec();
  spec["weights"]["tail"] = {1, 0, 0};
  EXPECT_EQ(refusal(spec), "spec.json: weights.tail: unknown group \"tail\"");
  spec["weights"].erase("tail");
  spec["weights"]["the tail"] = {1, 0, 0};
  EXPECT_EQ(refusal(spec), "spec.json: weights[\"the tail\"]: unknown group \"the tail\"");
}

TEST(BlendSpecRefuses, GroupWithoutWeights) {
  Json spec = valid_spec();
  spec["weights"].erase("body");
  EXPECT_EQ(refusal(spec), "spec.json: weights: no weights for group \"body\"");
}

TEST(BlendSpecRefuses, DuplicateGroupName) {
  Json spec = valid_spec();
  spec["groups"][1]["name"] = "head";
  EXPECT_EQ(refusal(spec), "spec.json: groups[1].name: group name \"head\" is also the name of groups[0]");
}

TEST(BlendSpecRefuses, BadColour) {
  Json spec = valid_spec();
  spec["groups"][0]["colour"] = "red";
  EXPECT_EQ(refusal(spec), "spec.json: groups[0].colour: expected a colour \"#rrggbb\", found \"red\"");
}

TEST(BlendSpecRefuses, VertexOutOfRange) {
  Json spec = valid_spec();
  spec["groups"][1]["ranges"][0] = {41, 250};
  EXPECT_EQ(refusal(spec), "spec.json: groups[1].ranges[0]: vertex 250 is out of range (the shapes have 200 vertices)");
}

TEST(BlendSpecRefuses, ReversedRange) {
  Json spec = valid_spec();
  spec["groups"][0]["ranges"][1] = {199, 180};
  EXPECT_EQ(refusal(spec), "spec.json: groups[0].ranges[1]: range [199, 180] is reversed");
}

TEST(BlendSpecRefuses, VertexInTwoGroups) {
  Json spec = valid_spec();
  spec["groups"][1]["ranges"][0] = {40, 179};
  EXPECT_EQ(refusal(spec), "spec.json: groups[1].ranges[0]: vertex 40 is also in group \"head\"");
}

TEST(BlendSpecRefuses, VertexInNoGroup) {
  Json spec = valid_spec();
  spec["groups"][1]["ranges"][0] = {51, 179};
  EXPECT_EQ(refusal(spec), "spec.json: groups: vertices 41 to 50 are in no group");
}

TEST(BlendSpecRefuses, NegativeWeight) {
  Json spec = valid_spec();
  spec["weights"]["head"][1] = -0.5;
  EXPECT_EQ(refusal(spec), "spec.json: weights.head[1]: weight -0.5 is negative");
  spec = valid_spec();
  spec["weights"]["body"][1]["weights"][0] = -1;
  EXPECT_EQ(refusal(spec), "spec.json: weights.body[1].weights[0]: weight -1 is negative");
}

TEST(BlendSpecRefuses, AllZeroWeights) {
  Json spec = valid_spec();
  spec["weights"]["head"] = {0, 0, 0};
  EXPECT_EQ(refusal(spec), "spec.json: weights.head: the weights are all zero");
}

TEST(BlendSpecRefuses, WrongWeightCount) {
  Json spec = valid_spec();
  spec["weights"]["head"] = {0, 1};
  EXPECT_EQ(refusal(spec), "spec.json: weights.head: expected 3 weights (one per shape), found 2");
  spec = valid_spec();
  spec["weights"]["body"][2]["weights"] = {0, 1, 0, 0};
  EXPECT_EQ(refusal(spec), "spec.json: weights.body[2].weights: expected 3 weights (one per shape), found 4");
}

TEST(BlendSpecRefuses, KeyframeTimeOutsideTheUnitInterval) {
  Json spec = valid_spec();
  spec["weights"]["body"][2]["t"] = 1.5;
  EXPECT_EQ(refusal(spec), "spec.json: weights.body[2].t: time 1.5 is not in [0, 1]");
}

TEST(BlendSpecRefuses, KeyframeTimesNotIncreasing) {
  Json spec = valid_spec();
  spec["weights"]["body"][2]["t"] = 0.5;
  EXPECT_EQ(refusal(spec), "spec.json: weights.body[2].t: time 0.5 does not follow 0.5 (times must increase)");
}

TEST(BlendSpecRefuses, SigmaNotPositive) {
  Json spec = valid_spec();
  spec["sigma"] = 0;
  EXPECT_EQ(refusal(spec), "spec.json: sigma: sigma 0 is not a positive finite number");
}

TEST(BlendSpecRefuses, EpsilonOutsideTheOpenUnitInterval) {
  Json spec = valid_spec();
  spec["epsilon"] = 1;
  EXPECT_EQ(refusal(spec), "spec.json: epsilon: epsilon 1 is not in (0, 1)");
  spec["epsilon"] = 0;
  EXPECT_EQ(refusal(spec), "spec.json: epsilon: epsilon 0 is not in (0, 1)");
}

TEST(BlendSpecRefuses, UnknownInterpolation) {
  Json spec = valid_spec();
  spec["interpolation"] = "cubic";
  EXPECT_EQ(refusal(spec), "spec.json: interpolation: expected \"linear\" or \"smooth\", found \"cubic\"");
}

TEST(BlendSpecRefuses, NoFrame) {
  Json spec = valid_spec();
  spec["frames"] = 0;
  EXPECT_EQ(refusal(spec), "spec.json: frames: expected at least one frame");
}

TEST(BlendSpecRefuses, WrongFormat) {
  Json spec = valid_spec();
  spec["format"] = "polyblend.hierarchy";
  EXPECT_EQ(refusal(spec), "spec.json: format: expected \"polyblend.blend\"");
}

TEST(BlendSpecRefuses, InMemorySpecAgainstOtherShapes) {
  Blend_spec spec;
  spec.source = "ui";
  spec.shapes = {"a.poly", "b.poly"};
  spec.groups.push_back({"all", {{0, 9}}, "", false, {1, 1}, {}});
  EXPECT_NO_THROW(validate_against(spec, 10, 2));
  try {
    validate_against(spec, 12, 2);
    FAIL();
  } catch (const File_error& e) {
    EXPECT_STREQ(e.what(), "ui: groups: vertices 10 to 11 are in no group");
  }
  EXPECT_THROW(validate_against(spec, 10, 3), File_error);
}

// ---- the example specs ------------------------------------------------------------

using polyblend_test::Epick;

Numeric_hierarchy hierarchy_of(const Blend_spec& spec, std::vector<Polygon_2d>& inputs) {
  std::vector<std::vector<Epick::Point_2>> shapes;
  for (const std::string& file : spec.shapes) {
    inputs.push_back(read_poly(file));
    shapes.push_back(polyblend_test::to_kernel<Epick>(inputs.back()));
  }
  return make_numeric_hierarchy(Compatible_hierarchy_2<>(shapes));
}

// The mean difference of the turning angles at vertices [first, last] of two polygons.
double turning_difference(const Polygon_2d& a, const Polygon_2d& b, std::size_t first, std::size_t last) {
  auto turn = [](const Polygon_2d& p, std::size_t i) {
    const Point_2d &u = p[(i + p.size() - 1) % p.size()], &v = p[i], &w = p[(i + 1) % p.size()];
    return std::atan2((v.x - u.x) * (w.y - v.y) - (v.y - u.y) * (w.x - v.x),
                      (v.x - u.x) * (w.x - v.x) + (v.y - u.y) * (w.y - v.y));
  };
  double sum = 0;
  for (std::size_t i = first; i <= last; ++i) sum += std::abs(turn(a, i) - turn(b, i));
  return sum / static_cast<double>(last - first + 1);
}

TEST(BlendSpecExamples, PartSwapPutsTheDucksHeadOnTheTurkeysBody) {
  const Blend_spec spec = read_blend_spec(examples_dir + "turkey-with-duck-head.json");
  std::vector<Polygon_2d> inputs;
  const Numeric_hierarchy h = hierarchy_of(spec, inputs);
  const Weight_field field(h.topology(), vertex_groups(spec), spec.sigma, spec.epsilon);
  Group_weights weights(spec.groups.size(), spec.shapes.size());
  weights.assign(weight_tracks(spec), frame_time(spec, 0));
  Blender blender(h);
  const Polygon_2d& swapped = blender.blend(field.mix(weights));
  // Well inside the head group the outline turns like the duck's, well inside the body like the turkey's.
  const Polygon_2d &duck = inputs[1], &turkey = inputs[2];
  EXPECT_LT(turning_difference(swapped, duck, 5, 50), 0.5 * turning_difference(swapped, turkey, 5, 50));
  EXPECT_LT(turning_difference(swapped, turkey, 80, 190), 0.5 * turning_difference(swapped, duck, 80, 190));
}

TEST(BlendSpecExamples, HundredFrameMorphIsFinite) {
  Blend_spec spec = read_blend_spec(examples_dir + "dog-to-duck-via-turkey.json");
  EXPECT_EQ(spec.interpolation, Interpolation::smooth);
  spec.frames = 100;
  std::vector<Polygon_2d> inputs;
  const Numeric_hierarchy h = hierarchy_of(spec, inputs);
  const Weight_field field(h.topology(), vertex_groups(spec), spec.sigma, spec.epsilon);
  const std::vector<Weight_track> tracks = weight_tracks(spec);
  Group_weights weights(spec.groups.size(), spec.shapes.size());
  Triangle_weights w;
  Blender blender(h);
  for (std::size_t f = 0; f < spec.frames; ++f) {
    weights.assign(tracks, frame_time(spec, f));
    field.mix(weights, w);
    const Polygon_2d& frame = blender.blend(w);
    ASSERT_EQ(frame.size(), inputs[0].size());
    for (const Point_2d& p : frame) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << "frame " << f;
  }
  // The last frame is the duck (the keys end at (0, 1, 0) everywhere).
  EXPECT_LT(polyblend_test::max_distance(blender.blend(w), inputs[1]), 1e-9 * 1000);  // the set fits in [0, 1000]^2
}

}  // namespace
