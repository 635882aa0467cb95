// The exact verifier catches every kind of damage, and the JSON round trip
// keeps a hierarchy exactly.
#include "test_support.h"

#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/hierarchy_json.h>

#include <CGAL/Gmpq.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

using namespace polyblend;
using namespace polyblend_test;
using Point = Epick::Point_2;
using Hierarchy = Compatible_hierarchy_2<Epick_hierarchy_traits>;

namespace {

const Hierarchy& bird_donkey() {
  static const Hierarchy h(load_set<Epick>("paper-bird-donkey-n200"));
  return h;
}

// The traits are deduced from the points' kernel.
Verification_result verify(const Hierarchy_topology& t, const std::vector<std::vector<Point>>& points) {
  return verify_hierarchy(t, points);
}

bool mentions(const Verification_result& r, const std::string& text) {
  return r.reason.find(text) != std::string::npos;
}

Hierarchy_topology with_triangles(const Hierarchy_topology& t, std::vector<Hierarchy_triangle> triangles) {
  return Hierarchy_topology(t.input_vertex_count(), t.vertex_count(), t.events(), std::move(triangles));
}

Hierarchy_topology with_events(const Hierarchy_topology& t, std::vector<Hierarchy_event> events) {
  return Hierarchy_topology(t.input_vertex_count(), t.vertex_count(), std::move(events), t.triangles());
}

}  // namespace

TEST(Verify, AcceptsWhatTheConstructionBuilds) {
  const Verification_result r = verify_hierarchy(bird_donkey());
  EXPECT_TRUE(r) << r.message();
  EXPECT_EQ(r.message(), "valid");
  EXPECT_EQ(r.levels_checked_independently, r.level_count + 1);
}

// A point moved into the triangle of a removal: that removal is now invalid.
TEST(Verify, MovedPointIsCaught) {
  const Hierarchy& h = bird_donkey();
  const Hierarchy_topology& t = h.topology();
  for (std::size_t k = 0; k < t.triangles().size() - 1; ++k) {
    const Hierarchy_triangle& tri = t.triangles()[k];
    auto points = h.all_points();
    const Point &u = points[1][tri.base[0]], &v = points[1][tri.detail], &w = points[1][tri.base[1]];
    const Point inside((u.x() + v.x() + w.x()) / 3, (u.y() + v.y() + w.y()) / 3);
    // Move the input vertex removed last (alive during every earlier removal)...
    Vertex_id moved = 0;
    for (const Hierarchy_triangle& later : t.triangles())
      if (later.detail < t.input_vertex_count() && later.level < t.level_count()) moved = later.detail;
    if (moved == tri.detail || moved == tri.base[0] || moved == tri.base[1]) continue;
    points[1][moved] = inside;
    // ...unless that breaks level 0 already.
    if (!CGAL::is_simple_2(points[1].begin(), points[1].begin() + t.input_vertex_count(), Epick())) continue;
    const Verification_result r = verify(t, points);
    ASSERT_FALSE(r);
    EXPECT_TRUE(mentions(r, "removing vertex")) << r.message();
    EXPECT_EQ(r.shape, 1u);
    std::size_t removal_of_k = 0;  // the event that created triangle k
    for (std::size_t removals = 0;; ++removal_of_k)
      if (t.events()[removal_of_k].kind == Hierarchy_event::Kind::remove && removals++ == k) break;
    EXPECT_LE(r.event, removal_of_k);
    return;
  }
  FAIL() << "no suitable triangle";
}

TEST(Verify, NonSimpleLevelZeroIsCaught) {
  auto points = bird_donkey().all_points();
  std::swap(points[0][10], points[0][100]);
  const Verification_result r = verify(bird_donkey().topology(), points);
  ASSERT_FALSE(r);
  EXPECT_TRUE(mentions(r, "level 0 is invalid")) << r.message();
  EXPECT_EQ(r.shape, 0u);
}

TEST(Verify, SwappedEventsAreCaught) {
  const Hierarchy_topology& t = bird_donkey().topology();
  auto events = t.events();
  // Event 5 swapped with the first event two or more levels above it.
  std::size_t later = 6;
  while (events[later].level < events[5].level + 2) ++later;
  std::swap(events[5], events[later]);
  const Verification_result r = verify(with_events(t, events), bird_donkey().all_points());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.event, 5u) << r.message();
  EXPECT_TRUE(mentions(r, "level")) << r.message();
}

TEST(Verify, WrongParentIsCaught) {
  const Hierarchy_topology& t = bird_donkey().topology();
  auto triangles = t.triangles();
  triangles[7].parent = triangles[7].parent + 1;
  const Verification_result r = verify(with_triangles(t, triangles), bird_donkey().all_points());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.triangle, 7u);
  EXPECT_TRUE(mentions(r, "the parent is")) << r.message();
}

TEST(Verify, WrongTriangleLevelIsCaught) {
  const Hierarchy_topology& t = bird_donkey().topology();
  auto triangles = t.triangles();
  triangles[12].level += 1;
  const Verification_result r = verify(with_triangles(t, triangles), bird_donkey().all_points());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.triangle, 12u);
  EXPECT_TRUE(mentions(r, "the level is")) << r.message();
}

TEST(Verify, WrongEventLevelIsCaught) {
  const Hierarchy_topology& t = bird_donkey().topology();
  auto events = t.events();
  events[3].level = events[3].level + 5;
  const Verification_result r = verify(with_events(t, events), bird_donkey().all_points());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.event, 3u);
}

TEST(Verify, WrongBaseAndRootAreCaught) {
  const Hierarchy_topology& t = bird_donkey().topology();
  auto triangles = t.triangles();
  std::swap(triangles[20].base[0], triangles[20].base[1]);
  Verification_result r = verify(with_triangles(t, triangles), bird_donkey().all_points());
  ASSERT_FALSE(r);
  EXPECT_TRUE(mentions(r, "the base is")) << r.message();
  triangles = t.triangles();
  triangles.back().detail = triangles.back().base[0];
  r = verify(with_triangles(t, triangles), bird_donkey().all_points());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.triangle, triangles.size() - 1);
}

TEST(Verify, AdjacentRemovalsAtOneLevelAreCaught) {
  // Removing the two neighbours 1 and 2 of a square... of a pentagon at one level.
  const std::vector<Point> pentagon{Point(0, 0), Point(2, 0), Point(3, 2), Point(1, 3), Point(-1, 2)};
  const std::vector<Hierarchy_event> events{Hierarchy_event::removal(1, 1), Hierarchy_event::removal(2, 1)};
  EXPECT_THROW(derive_topology(5, events), Topology_error);
  const Hierarchy_topology t(5, 5, events, {});
  const Verification_result r = verify(t, {pentagon});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.event, 1u);
  EXPECT_TRUE(mentions(r, "adjacent")) << r.message();
}

// The removals of one level are never adjacent, but a neighbour of one may
// go at the next level.
TEST(Verify, ANeighbourOfOneLevelsRemovalMayGoAtTheNext) {
  const std::vector<Hierarchy_event> events{Hierarchy_event::removal(1, 1), Hierarchy_event::removal(3, 1),
                                            Hierarchy_event::removal(2, 2)};
  const Hierarchy_topology t = derive_topology(6, events);
  EXPECT_EQ(t.level_count(), 3);
  const std::vector<Hierarchy_event> adjacent{Hierarchy_event::removal(1, 1), Hierarchy_event::removal(3, 1),
                                              Hierarchy_event::removal(2, 1)};
  EXPECT_THROW(derive_topology(6, adjacent), Topology_error);
}

TEST(Verify, BadInsertionIsCaught) {
  // An inserted point that makes the square non-simple.
  const std::vector<Point> square{Point(0, 0), Point(4, 0), Point(4, 4), Point(0, 4), Point(2, 6)};
  const std::vector<Hierarchy_event> events{Hierarchy_event::insertion(4, 0, 1, 1), Hierarchy_event::removal(1, 1),
                                            Hierarchy_event::removal(2, 2)};
  const Hierarchy_topology t = derive_topology(4, events);
  std::vector<Point> points = square;
  const Verification_result r = verify(t, {points});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.event, 0u);
  EXPECT_TRUE(mentions(r, "inserting vertex 4")) << r.message();
  points[4] = Point(2, 0);  // on the edge: fine
  EXPECT_TRUE(verify(t, {points})) << verify(t, {points}).message();
}

TEST(Json, RoundTripIsExact) {
  const Hierarchy& h = bird_donkey();
  std::stringstream text;
  write_hierarchy_json(text, to_document(h));
  const Hierarchy_document doc = read_hierarchy_json(text, "memory");
  EXPECT_FALSE(doc.has_rational_coordinates());
  const Hierarchy back = hierarchy_of<Epick_hierarchy_traits>(doc);
  EXPECT_EQ(back.topology().triangles(), h.topology().triangles());
  EXPECT_EQ(back.all_points(), h.all_points());
  EXPECT_TRUE(verify_hierarchy(back));
  std::stringstream again;
  write_hierarchy_json(again, to_document(back));
  EXPECT_EQ(again.str(), text.str());
}

// A refinement point at 1/3 of an edge, held exactly: the file writes it as
// a rational and reads it back exactly; the inexact kernel refuses it.
TEST(Json, ExactKernelWritesRationalsAndReadsThemBack) {
  using EPoint = Epeck::Point_2;
  const std::vector<EPoint> points{EPoint(0, 0), EPoint(1, 0), EPoint(1, 1), EPoint(0, 1), EPoint(Epeck::FT(1) / 3, 0)};
  const std::vector<Hierarchy_event> events{Hierarchy_event::insertion(4, 0, 1, 1), Hierarchy_event::removal(1, 1),
                                            Hierarchy_event::removal(4, 2)};
  const Compatible_hierarchy_2<Epeck_hierarchy_traits> h(derive_topology(4, events), {points});
  ASSERT_TRUE(verify_hierarchy(h)) << verify_hierarchy(h).message();
  std::stringstream text;
  write_hierarchy_json(text, to_document(h));
  EXPECT_NE(text.str().find("\"1/3\""), std::string::npos);
  const Hierarchy_document doc = read_hierarchy_json(text, "memory");
  ASSERT_TRUE(doc.has_rational_coordinates());
  const auto back = hierarchy_of<Epeck_hierarchy_traits>(doc);
  EXPECT_EQ(back.points(0), h.points(0));
  EXPECT_TRUE(verify_hierarchy(back));
  EXPECT_THROW(points_of<Epick_hierarchy_traits>(doc), Invalid_input);
}

namespace {
std::string import_error(const std::string& json) {
  std::istringstream in(json);
  try {
    read_hierarchy_json(in, "h.json");
  } catch (const File_error& e) {
    return e.what();
  }
  return "";
}
const char* valid_json = R"({"format": "polyblend.hierarchy", "version": 1, "shape_count": 1,
  "input_vertex_count": 4, "vertex_count": 4,
  "points": [[[0, 0], [1, 0], [1, 1], [0, 1]]],
  "events": [{"op": "remove", "vertex": 0, "level": 1}],
  "triangles": [{"detail": 0, "base": [3, 1], "level": 1, "parent": 1},
                {"detail": 1, "base": [3, 2], "level": 2, "parent": null}],
  "root": 1})";
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}
}  // namespace

TEST(Json, ImportNamesTheBadField) {
  EXPECT_EQ(import_error(valid_json), "");
  EXPECT_NE(import_error("{").find("h.json: not valid JSON"), std::string::npos);
  EXPECT_NE(import_error("[1]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "polyblend.hierarchy", "other")).find("format"), std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "\"version\": 1", "\"version\": 3")).find("version"), std::string::npos);
  // Version 2 holds the rings, so a version 1 document relabelled lacks them.
  EXPECT_NE(import_error(replaced(valid_json, "\"version\": 1", "\"version\": 2")).find("rings"), std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "\"vertex\": 0", "\"vertex\": 9")).find("events[0].vertex"),
            std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "\"vertex\": 0", "\"vertex\": \"a\"")).find("events[0].vertex"),
            std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "\"op\": \"remove\"", "\"op\": \"move\"")).find("events[0].op"),
            std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "\"parent\": 1", "\"parent\": 7")).find("triangles[0].parent"),
            std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "[1, 1]", "[1, \"x\"]")).find("points[0][2][1]"), std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "[1, 1]", "[1]")).find("points[0][2]"), std::string::npos);
  EXPECT_NE(
      import_error(replaced(valid_json, "\"vertex_count\": 4", "\"vertex_count\": 1000000000")).find("vertex_count"),
      std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "\"root\": 1", "\"root\": 0")).find("root"), std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "\"level\": 1}]", "\"level\": -3}]")).find("events[0].level"),
            std::string::npos);
  EXPECT_NE(import_error(replaced(valid_json, "[1, 1]", "[\"1/0\", 1]")).find("rational"), std::string::npos);
}

TEST(Json, ImportedRulesAreLeftToTheVerifier) {
  std::istringstream in(replaced(valid_json, "\"parent\": 1}", "\"parent\": 0}"));
  const Hierarchy_document doc = read_hierarchy_json(in, "h.json");
  const Verification_result r =
      verify_hierarchy<Epick_hierarchy_traits>(doc.topology, points_of<Epick_hierarchy_traits>(doc));
  EXPECT_FALSE(r);
  std::istringstream good(valid_json);
  const Hierarchy_document ok = read_hierarchy_json(good, "h.json");
  EXPECT_TRUE(verify_hierarchy<Epick_hierarchy_traits>(ok.topology, points_of<Epick_hierarchy_traits>(ok)));
}

// A rational coordinate reads as GMP's quotient truncated toward zero, for
// parts of any length and quotients from subnormal to the largest double.
TEST(Json, RationalCoordinatesReadAsTheirTruncatedQuotient) {
  CGAL::Random random(41);
  auto digits = [&](int count) {
    std::string s(1, static_cast<char>('1' + random.get_int(0, 9)));
    for (int i = 1; i < count; ++i) s += static_cast<char>('0' + random.get_int(0, 10));
    return s;
  };
  for (int round = 0; round < 600; ++round) {
    // One after the other: the order of a sum's operands is the compiler's.
    const std::string numerator = digits(1 + random.get_int(0, round % 3 == 0 ? 330 : 30));
    const std::string denominator = digits(1 + random.get_int(0, round % 4 == 0 ? 330 : 30));
    const std::string text =
        (round % 2 ? "-" : "") + std::string(round % 5 == 0 ? "00" : "") + numerator + "/" + denominator;
    const CGAL::Gmpq q(text);
    if (CGAL::abs(q) > CGAL::Gmpq(std::numeric_limits<double>::max())) continue;
    std::istringstream in(replaced(valid_json, "[1, 1]", "[\"" + text + "\", 1]"));
    const Hierarchy_document doc = read_hierarchy_json(in, "h.json");
    ASSERT_EQ(doc.points[0][2][0].value, CGAL::to_double(q)) << text;
  }
  // Down among the subnormals, below the smallest (0, and -0), and the largest magnitude that fits.
  std::ostringstream largest;
  largest << CGAL::Gmpq(std::numeric_limits<double>::max()).numerator() << "/1";
  for (const std::string& text : {"1/1" + std::string(320, '0'), "3/7" + std::string(315, '0'),
                                  "1/1" + std::string(330, '0'), "-9/1" + std::string(400, '0'), largest.str()}) {
    std::istringstream in(replaced(valid_json, "[1, 1]", "[\"" + text + "\", 1]"));
    EXPECT_EQ(read_hierarchy_json(in, "h.json").points[0][2][0].value, CGAL::to_double(CGAL::Gmpq(text))) << text;
  }
}

namespace {
Hierarchy_document valid_document() {
  std::istringstream in(valid_json);
  return read_hierarchy_json(in, "h.json");
}
std::string written(const Hierarchy_document& doc) {
  std::ostringstream out;
  write_hierarchy_json(out, doc);
  return out.str();
}
}  // namespace

// Every double, of every magnitude and either sign of zero, reads back as
// the same bits: the writer's digits are the shortest that do.
TEST(Json, WrittenNumbersReadBackAsTheSameBits) {
  CGAL::Random random(7);
  Hierarchy_document doc = valid_document();
  std::vector<double> values{0.0,
                             -0.0,
                             1.0,
                             -100.0,
                             1e-5,
                             0.1,
                             1e15,
                             1e16,
                             1e20,
                             123456789012345680000.0,
                             5e-324,
                             2.2250738585072014e-308,
                             std::numeric_limits<double>::max(),
                             535.0132883687249};
  while (values.size() < 2000) {
    const double mantissa = random.get_double(-1.0, 1.0);
    values.push_back(std::ldexp(mantissa, random.get_int(-1074, 1024)));
  }
  for (std::size_t i = 0; i < values.size(); i += 8) {
    for (std::size_t k = 0; k < 8; ++k) doc.points[0][k / 2][k % 2] = {values[std::min(i + k, values.size() - 1)], ""};
    std::istringstream in(written(doc));
    const Hierarchy_document back = read_hierarchy_json(in, "h.json");
    for (std::size_t k = 0; k < 8; ++k) {
      const double want = doc.points[0][k / 2][k % 2].value, got = back.points[0][k / 2][k % 2].value;
      ASSERT_EQ(std::memcmp(&want, &got, sizeof want), 0) << want << " read back as " << got;
    }
  }
}

// What no reader would take back is refused where it is, not written.
TEST(Json, WriterRefusesCoordinatesNoReaderTakesBack) {
  const auto refusal = [](Hierarchy_document doc, const Exact_coordinate& c) {
    doc.points[0][2][1] = c;
    try {
      written(doc);
    } catch (const Invalid_input& e) {
      EXPECT_EQ(e.shape(), 0u);
      EXPECT_EQ(e.vertex(), 2u);
      return e.reason();
    }
    return std::string();
  };
  const Hierarchy_document doc = valid_document();
  EXPECT_EQ(refusal(doc, {0.5, ""}), "");
  EXPECT_EQ(refusal(doc, {0.5, "1/2"}), "");
  EXPECT_NE(refusal(doc, {std::numeric_limits<double>::infinity(), ""}).find("not finite"), std::string::npos);
  EXPECT_NE(refusal(doc, {std::nan(""), ""}).find("not finite"), std::string::npos);
  for (const char* bad : {"1/0", "1", "1/-2", "a/2", "1/2\"", "/2", "1/"})
    EXPECT_NE(refusal(doc, {0.5, bad}).find("is not \"p/q\""), std::string::npos) << bad;
}
