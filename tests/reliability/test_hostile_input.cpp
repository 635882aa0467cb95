// Hostile input: files and values made to break a reader or the construction.
// Each is refused with its own clear one-line message, and nothing crashes.
// (The plainer refusals are in test_input.cpp, test_verify.cpp, test_wkt_svg.cpp
// and test_cli.cpp.)
#include "test_support.h"

#include <polyblend/base/limits.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/blend_spec.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/shape_file.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <streambuf>
#include <string>

using namespace polyblend;
using namespace polyblend_test;
using Point = Epick::Point_2;
using Hierarchy = Compatible_hierarchy_2<Epick_hierarchy_traits>;

namespace {

template <class Read>
std::string refusal(const std::string& text, Read read) {
  std::istringstream in(text);
  try {
    read(in);
  } catch (const File_error& e) {
    return e.what();
  }
  return "accepted";
}

std::string poly_refusal(const std::string& text) {
  return refusal(text, [](std::istream& in) { read_poly(in, "s.poly"); });
}

std::string json_refusal(const std::string& text) {
  return refusal(text, [](std::istream& in) { read_hierarchy_json(in, "h.json"); });
}

bool one_line(const std::string& message) { return message.find('\n') == std::string::npos; }

std::string invalid_reason(const std::vector<std::vector<Point>>& shapes) {
  try {
    const Hierarchy h(shapes);
  } catch (const Invalid_input& e) {
    return e.reason();
  }
  return "accepted";
}

// A pentagon's hierarchy as a file: three triangles, so that parents can form a cycle.
std::string pentagon_json() {
  // The edits of the tests below are written for the greedy schedule's text.
  const Hierarchy h({{Point(0, 0), Point(4, 0), Point(5, 3), Point(2, 5), Point(-1, 3)}}, greedy_schedule());
  std::ostringstream out;
  write_hierarchy_json(out, to_document(h));
  return out.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

}  // namespace

// ---- .poly ---------------------------------------------------------------------

TEST(Hostile_poly, BinaryGarbageIsShownEscapedOnOneLine) {
  const std::string message = poly_refusal("\xff\xd8\xff\xe0\x10JFIF\r\n\x7f");
  EXPECT_EQ(message,
            "s.poly:1: expected the vertex count (a non-negative integer), found '\\xff\\xd8\\xff\\xe0\\x10JFIF'");
  EXPECT_TRUE(one_line(message));
}

TEST(Hostile_poly, RunawayTokensAreCut) {
  const std::string message = poly_refusal("3\n0 0\n1 " + std::string(100000, 'x') + "\n0 1\n");
  EXPECT_EQ(message, "s.poly:3: expected a number for vertex 1, found '" + std::string(40, 'x') + "...'");
}

// A stream that never ends (a device, as /dev/zero is) is read no further
// than the cap on text input, even as one endless line.
TEST(Hostile_poly, AnEndlessStreamStopsAtTheCap) {
  struct Endless : std::streambuf {
    char spaces[1 << 16];
    Endless() { std::fill(std::begin(spaces), std::end(spaces), ' '); }
    int_type underflow() override {
      setg(spaces, spaces, spaces + sizeof spaces);
      return traits_type::to_int_type(*gptr());
    }
  } endless;
  std::istream in(&endless);
  try {
    read_poly(in, "endless");
    FAIL() << "an endless stream was read";
  } catch (const File_error& e) {
    EXPECT_NE(std::string(e.what()).find("endless: larger than 256 MiB"), std::string::npos) << e.what();
  }
}

TEST(Hostile_poly, CountsThatAreNotPlainNonNegativeIntegers) {
  for (const char* count : {"+3", "3.0", "0x10", "3e0", "-0", "-1000000000"})
    EXPECT_EQ(poly_refusal(std::string(count) + "\n0 0\n1 0\n0 1\n"),
              "s.poly:1: expected the vertex count (a non-negative integer), found '" + std::string(count) + "'");
}

TEST(Hostile_poly, NumbersBeyondTheRangeOfDoubles) {
  EXPECT_EQ(poly_refusal("3\n0 0\n1e400 0\n0 1\n"),
            "s.poly:3: vertex 1: the number '1e400' is out of the range of doubles");
  EXPECT_EQ(poly_refusal("3\n0 0\n1 -1e-400\n0 1\n"),
            "s.poly:3: vertex 1: the number '-1e-400' is out of the range of doubles");
}

TEST(Hostile_poly, EverySpellingOfNanAndInfinity) {
  for (const char* token : {"nan", "NaN", "-nan", "inf", "-inf", "INF", "infinity", "-Infinity"})
    EXPECT_EQ(poly_refusal(std::string("3\n0 0\n1 ") + token + "\n0 1\n"),
              "s.poly:3: vertex 1 has a non-finite coordinate '" + std::string(token) + "'");
}

TEST(Hostile_poly, ZeroVerticesReadButRefusedAsAShape) {
  std::istringstream empty_polygon("0\n");
  EXPECT_TRUE(read_poly(empty_polygon, "s.poly").empty());
  EXPECT_EQ(invalid_reason({{}}), "has 0 vertices; a polygon needs at least 3");
}

// ---- shapes --------------------------------------------------------------------

TEST(Hostile_shapes, CollinearAtEveryScale) {
  for (const double scale : {1e-300, 1.0, 1e300})
    EXPECT_EQ(
        invalid_reason({{Point(0, 0), Point(scale, scale), Point(3 * scale, 3 * scale), Point(2 * scale, 2 * scale)}}),
        "has zero area: all its vertices are collinear");
}

TEST(Hostile_shapes, PinchedAtAVertex) {
  // Two triangles meeting at (2, 2): the outline passes that point twice.
  const std::vector<Point> pinched{Point(0, 0), Point(2, 2), Point(4, 0), Point(4, 4), Point(2, 2), Point(0, 4)};
  EXPECT_EQ(invalid_reason({pinched}), "repeats vertex 1");
}

TEST(Hostile_shapes, EdgesOverlappingAlongALine) {
  // The edge (3, 0)-(1, 0) runs back along the edge (0, 0)-(2, 0).
  const std::vector<Point> overlapping{Point(0, 0), Point(2, 0), Point(2, 1), Point(3, 1),
                                       Point(3, 0), Point(1, 0), Point(1, -1)};
  EXPECT_EQ(invalid_reason({overlapping}), "is not a simple polygon: two of its edges cross or touch");
}

// ---- hierarchy JSON --------------------------------------------------------------

TEST(Hostile_json, WrongTypesNameTheField) {
  const std::string good = pentagon_json();
  ASSERT_EQ(json_refusal(good), "accepted");
  EXPECT_EQ(json_refusal(replaced(good, "\"shape_count\": 1", "\"shape_count\": \"1\"")),
            "h.json: shape_count: expected a non-negative integer (shape count)");
  EXPECT_EQ(json_refusal(replaced(good, "\"shape_count\": 1", "\"shape_count\": 1.5")),
            "h.json: shape_count: expected a non-negative integer (shape count)");
  EXPECT_EQ(json_refusal(replaced(good, "\"events\":", "\"events\": {}, \"old_events\":")),
            "h.json: events: expected an array");
  EXPECT_EQ(json_refusal(replaced(good, "{\"op\":\"remove\",\"vertex\":2,\"level\":1}", "[0]")),
            "h.json: events[0]: expected an object");
  EXPECT_EQ(json_refusal(replaced(good, "\"points\": [", "\"points\": [{\"x\": [1, 2]}, ")),
            "h.json: points[0]: expected an array");
  EXPECT_EQ(json_refusal(replaced(good, "\"points\": [", "\"points\": [7, ")), "h.json: points[0]: expected an array");
  EXPECT_EQ(json_refusal(replaced(good, "\"points\": [", "\"points\": [[[1, 2], {\"x\": 1}], ")),
            "h.json: points[0][1]: expected an array");
  EXPECT_EQ(json_refusal(replaced(good, "\"base\":[1,3]", "\"base\":[1,3,2]")),
            "h.json: triangles[0].base: expected 2 elements, found 3");
  EXPECT_EQ(json_refusal(replaced(good, "\"level\":1,\"parent\"", "\"level\":true,\"parent\"")),
            "h.json: triangles[0].level: expected a level (a positive integer)");
  EXPECT_EQ(json_refusal(replaced(good, "\"parent\":null", "\"parent\":\"none\"")),
            "h.json: triangles[2].parent: expected a non-negative integer (triangle index)");
}

TEST(Hostile_json, OutOfRangeIndices) {
  const std::string good = pentagon_json();
  EXPECT_EQ(json_refusal(replaced(good, "\"base\":[1,3]", "\"base\":[1,5]")),
            "h.json: triangles[0].base[1]: vertex 5 is out of range (at most 4)");
  EXPECT_EQ(json_refusal(replaced(good, "\"base\":[1,3]", "\"base\":[1,18446744073709551615]")),
            "h.json: triangles[0].base[1]: vertex 18446744073709551615 is out of range (at most 4)");
  EXPECT_EQ(json_refusal(replaced(good, "\"root\": 2", "\"root\": -1")),
            "h.json: root: expected a non-negative integer (triangle index)");
}

TEST(Hostile_json, AbsurdCounts) {
  const std::string good = pentagon_json();
  EXPECT_EQ(json_refusal(replaced(good, "\"shape_count\": 1", "\"shape_count\": 1000000000000")),
            "h.json: shape_count: shape count 1000000000000 is out of range (at most 1)");
  EXPECT_EQ(json_refusal(replaced(good, "\"input_vertex_count\": 5", "\"input_vertex_count\": 1000000000")),
            "h.json: input_vertex_count: input vertex count 1000000000 is out of range (at most 5)");
  EXPECT_EQ(json_refusal(replaced(good, "\"vertex_count\": 5", "\"vertex_count\": 1e300")),
            "h.json: vertex_count: expected a non-negative integer (vertex count)");
  EXPECT_EQ(json_refusal(replaced(good, "\"level\":1}", "\"level\":99999999999}")),
            "h.json: events[0].level: expected a level (a positive integer)");
}

TEST(Hostile_json, CoordinatesBeyondTheRangeOfDoubles) {
  const std::string good = pentagon_json();
  EXPECT_EQ(json_refusal(replaced(good, "[4.0,0.0]", "[4e999,0.0]")),
            "h.json: a number is beyond the range of doubles ([json.exception.out_of_range.406] number overflow "
            "parsing '4e999')");
  // Rationals are exact, whatever the size of their parts: one of 400 digits over
  // one of 400 digits reads as 1, one of 400 digits over 1 is too large.
  const std::string huge(400, '9');
  std::istringstream in(replaced(good, "[4.0,0.0]", "[\"" + huge + "/" + huge + "\",0.0]"));
  const Hierarchy_document doc = read_hierarchy_json(in, "h.json");
  EXPECT_EQ(doc.points[0][1][0].value, 1.0);
  EXPECT_EQ(json_refusal(replaced(good, "[4.0,0.0]", "[\"" + huge + "/1\",0.0]")),
            "h.json: points[0][1][0]: the rational '" + huge.substr(0, 40) + "...' is beyond the range of doubles");
}

TEST(Hostile_json, SpecNumbersBeyondTheRangeOfDoubles) {
  EXPECT_EQ(
      refusal("{\"format\": \"polyblend.blend\", \"sigma\": -1e999}",
              [](std::istream& in) { read_blend_spec(in, "s.json"); }),
      "s.json: a number is beyond the range of doubles ([json.exception.out_of_range.406] number overflow parsing "
      "'-1e999')");
}

// More shapes than max_shapes are refused before a file is read.
TEST(Hostile_json, MoreShapesThanTheCap) {
  std::string shapes;
  for (std::size_t s = 0; s <= max_shapes; ++s) shapes += std::string(s ? ", " : "") + "\"missing.poly\"";
  EXPECT_EQ(refusal("{\"format\": \"polyblend.blend\", \"version\": 1, \"shapes\": [" + shapes + "]}",
                    [](std::istream& in) { read_blend_spec(in, "s.json"); }),
            "s.json: shapes: 1025 shapes, more than the 1024 that polyblend blends");
  try {
    read_shape_files(std::vector<std::string>(max_shapes + 1, "missing.poly"));
    ADD_FAILURE() << "1025 shape files were read";
  } catch (const File_error& e) {
    EXPECT_STREQ(e.what(), "1025 shape files, more than the 1024 that polyblend blends");
  }
}

TEST(Hostile_json, CyclesInParentsAreInvalid) {
  // Triangles 0 and 1 made each other's parent.
  const std::string cyclic = replaced(pentagon_json(), "\"parent\":2", "\"parent\":0");
  std::istringstream in(cyclic);
  const Hierarchy_document doc = read_hierarchy_json(in, "h.json");
  const Verification_result r =
      verify_hierarchy<Epick_hierarchy_traits>(doc.topology, points_of<Epick_hierarchy_traits>(doc));
  EXPECT_FALSE(r);
  EXPECT_EQ(r.triangle, 1u) << r.message();
}

// Regression: nesting inside an object overflowed the stack, in the parser's
// recursive copy of the tree.
TEST(Hostile_json, DeepNestingIsRefusedBeforeParsing) {
  const std::size_t depth = 1000000;
  EXPECT_EQ(json_refusal(std::string(depth, '[') + std::string(depth, ']')),
            "h.json:1: nested more than 64 levels deep");
  const std::string nested_points = replaced(pentagon_json(), "\"points\": [",
                                             "\"points\": [" + std::string(depth, '[') + std::string(depth, ']') + ",");
  EXPECT_EQ(json_refusal(nested_points), "h.json:8: nested more than 64 levels deep");
  // Brackets in strings do not count.
  EXPECT_EQ(json_refusal(replaced(pentagon_json(), "\"version\": 1",
                                  "\"version\": 1, \"note\": \"" + std::string(100, '[') + "\\\"\"")),
            "accepted");
}

TEST(Hostile_json, ObjectsWithTooManyMembers) {
  std::string members;
  for (int i = 0; i <= 10000; ++i) members += ", \"x" + std::to_string(i) + "\": 0";
  EXPECT_EQ(json_refusal(replaced(pentagon_json(), "\"version\": 1", "\"version\": 1" + members)),
            "h.json:3: an object with more than 10000 members");
}
