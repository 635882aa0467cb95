// Construction of compatible hierarchies: small cases worked out by hand,
// the selection rule against a brute-force reference, random sets and the corpus.
#include "test_support.h"

#include <polyblend/base/numbers.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/hierarchy_json.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

using namespace polyblend;
using namespace polyblend_test;
using Point = Epick::Point_2;
using Hierarchy = Compatible_hierarchy_2<Epick_hierarchy_traits>;

namespace {

constexpr std::size_t none = Hierarchy_triangle::no_parent;

// The reference removability: the polygon without v, in every shape, is
// simple with the orientation it had (CGAL's own tests).
bool removable_by_reference(const std::vector<std::vector<Point>>& before,
                            const std::vector<std::vector<Point>>& after) {
  for (std::size_t s = 0; s < before.size(); ++s)
    if (!CGAL::is_simple_2(after[s].begin(), after[s].end(), Epick()) ||
        CGAL::orientation_2(after[s].begin(), after[s].end(), Epick()) !=
            CGAL::orientation_2(before[s].begin(), before[s].end(), Epick()))
      return false;
  return true;
}

// The paper's angle vector, computed here independently of the library.
std::vector<double> reference_angle_vector(const std::vector<std::vector<Point>>& polygons, std::size_t i) {
  std::vector<double> low, high;
  for (const auto& poly : polygons) {
    const std::size_t n = poly.size();
    const Point &u = poly[(i + n - 1) % n], &v = poly[i], &w = poly[(i + 1) % n];
    const double sign = CGAL::orientation_2(poly.begin(), poly.end(), Epick()) == CGAL::COUNTERCLOCKWISE ? 1 : -1;
    const double ax = w.x() - v.x(), ay = w.y() - v.y(), bx = u.x() - v.x(), by = u.y() - v.y();
    double theta = CGAL::collinear(u, v, w) ? pi : std::atan2(sign * (ax * by - ay * bx), ax * bx + ay * by);
    if (theta < 0) theta += 2 * pi;
    (theta < pi ? low : high).push_back(theta);
  }
  std::sort(low.begin(), low.end());
  std::sort(high.rbegin(), high.rend());
  low.insert(low.end(), high.begin(), high.end());
  return low;
}

// a is smaller than b by more than rounding noise in its first clear difference.
bool clearly_smaller(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::abs(a[k] - b[k]) > 1e-9) return a[k] < b[k];
  return false;
}

// The selection and forced-refinement cases are about removals alone.
Compatible_hierarchy_options without_size_restriction() {
  Compatible_hierarchy_options options;
  options.size_restriction = false;
  return options;
}

template <class Any_hierarchy>
void expect_structure(const Any_hierarchy& h) {
  const Hierarchy_topology& t = h.topology();
  std::size_t removals = 0;
  for (const auto& e : t.events()) removals += e.kind == Hierarchy_event::Kind::remove;
  ASSERT_EQ(t.triangles().size(), removals + 1);
  EXPECT_EQ(t.polygon_at_level(t.level_count()).size(), 3u);
  EXPECT_EQ(t.triangles().back().parent, none);
  EXPECT_EQ(t.vertex_count(), t.input_vertex_count() + t.inserted_vertex_count());
}

void expect_every_level_simple(const Hierarchy& h) {
  for (int level = 0; level <= h.level_count(); ++level)
    for (std::size_t s = 0; s < h.shape_count(); ++s) {
      const auto polygon = h.polygon(s, level);
      ASSERT_TRUE(CGAL::is_simple_2(polygon.begin(), polygon.end(), Epick())) << "shape " << s << " level " << level;
    }
}

std::string json_of(const Hierarchy& h) {
  std::ostringstream out;
  write_hierarchy_json(out, to_document(h));
  return out.str();
}

}  // namespace

// A square with its edge midpoints (paper Fig. 4b): the four corners have
// equal angle vectors and are pairwise non-adjacent, so they share level 1;
// of the remaining diamond one vertex goes at level 2, the rest is the root.
TEST(Construction, EqualAngleVectorsShareALevel) {
  const std::vector<Point> square{Point(0, 0), Point(1, 0), Point(2, 0), Point(2, 1),
                                  Point(2, 2), Point(1, 2), Point(0, 2), Point(0, 1)};
  const Hierarchy h({square});
  const std::vector<Hierarchy_triangle> expected{{0, {{7, 1}}, 1, 4}, {2, {{1, 3}}, 1, 4}, {4, {{3, 5}}, 1, 5},
                                                 {6, {{5, 7}}, 1, 5}, {1, {{7, 3}}, 2, 5}, {3, {{7, 5}}, 3, none}};
  EXPECT_EQ(h.topology().triangles(), expected);
  EXPECT_EQ(h.level_count(), 3);
  EXPECT_EQ(h.topology().polygon_at_level(1), (std::vector<Vertex_id>{1, 3, 5, 7}));
  EXPECT_EQ(h.topology().polygon_at_level(2), (std::vector<Vertex_id>{3, 5, 7}));
}

// The same square in two shapes, the second mirrored (CW): the interior
// angles, measured on each shape's own interior, are the same, so is the result.
TEST(Construction, MirroredShapeMeasuresItsOwnInterior) {
  std::vector<Point> square{Point(0, 0), Point(1, 0), Point(2, 0), Point(2, 1),
                            Point(2, 2), Point(1, 2), Point(0, 2), Point(0, 1)};
  std::vector<Point> mirrored;
  for (const Point& p : square) mirrored.emplace_back(-p.x(), p.y());
  const Hierarchy single({square}), pair({square, mirrored});
  EXPECT_EQ(single.topology().triangles(), pair.topology().triangles());
}

// A vertex whose angle is small in one shape but reflex in the other waits
// for a vertex that is convex in both: the angle vector compares the sorted
// angles lexicographically (paper Eq. 1).
TEST(Construction, FirstRemovalHasTheSmallestAngleVector) {
  CGAL::Random random(3);
  for (int round = 0; round < 200; ++round) {
    const auto set = random_set<Epick>(2 + round % 3, 6 + round % 12, random);
    const Hierarchy h(set, without_size_restriction());
    const Vertex_id first = h.topology().events().front().vertex;
    ASSERT_EQ(h.topology().events().front().kind, Hierarchy_event::Kind::remove);
    const auto chosen = reference_angle_vector(set, first);
    for (std::size_t v = 0; v < set[0].size(); ++v) {
      std::vector<std::vector<Point>> rest = set;
      for (auto& shape : rest) shape.erase(shape.begin() + v);
      if (v == first) {
        ASSERT_TRUE(removable_by_reference(set, rest)) << "round " << round;
      } else if (removable_by_reference(set, rest)) {
        ASSERT_FALSE(clearly_smaller(reference_angle_vector(set, v), chosen)) << "round " << round << " vertex " << v;
      }
    }
  }
}

// Three random shapes in which, after two removals, no vertex is removable
// (paper Fig. 7): a corner is cut and the construction goes on.
TEST(Construction, ForcedRefinementCutsACorner) {
  const std::vector<std::vector<Point>> set{
      {Point(13.097880687564611, -32.80279403552413), Point(-29.758180491626263, -26.745272427797318),
       Point(66.963443625718355, -9.1015110723674297), Point(50.099426601082087, 98.086815979331732),
       Point(-73.489153943955898, 14.669020846486092), Point(-62.482096627354622, -99.646617565304041),
       Point(90.170746669173241, -87.16670498251915)},
      {Point(-98.684423044323921, -57.821444608271122), Point(24.411751329898834, -71.905404608696699),
       Point(61.300343554466963, -56.682376097887754), Point(78.216127026826143, -31.934693269431591),
       Point(16.929873265326023, -69.287979044020176), Point(86.532840225845575, 14.659718982875347),
       Point(-21.42070671543479, 18.774510640650988)},
      {Point(-37.084556370973587, 0.18820241093635559), Point(-76.648821868002415, 76.819298882037401),
       Point(-77.808549907058477, -97.589240502566099), Point(92.491869814693928, -54.279461596161127),
       Point(38.998830039054155, 79.864653013646603), Point(-40.613286290317774, 50.184518937021494),
       Point(-14.684025757014751, 29.338343814015388)}};
  const Hierarchy h(set, without_size_restriction());
  ASSERT_GE(h.statistics().forced_refinements, 1u);
  const auto& events = h.topology().events();
  const auto first_insert = std::find_if(
      events.begin(), events.end(), [](const Hierarchy_event& e) { return e.kind == Hierarchy_event::Kind::insert; });
  ASSERT_NE(first_insert, events.end());
  // Just before the cut, every alive vertex is blocked in some shape.
  const int level = first_insert->level;
  const std::vector<Vertex_id> alive = h.topology().polygon_at_level(level - 1);
  std::vector<std::vector<Point>> before;
  for (std::size_t s = 0; s < 3; ++s) before.push_back(h.polygon(s, level - 1));
  for (std::size_t i = 0; i < alive.size(); ++i) {
    std::vector<std::vector<Point>> rest = before;
    for (auto& shape : rest) shape.erase(shape.begin() + i);
    EXPECT_FALSE(removable_by_reference(before, rest)) << "vertex " << alive[i] << " was removable";
  }
  // The cut: a point on each edge of the corner, then the corner's removal.
  const Hierarchy_event &a = first_insert[0], &b = first_insert[1], &cut = first_insert[2];
  EXPECT_EQ(b.kind, Hierarchy_event::Kind::insert);
  EXPECT_EQ(cut.kind, Hierarchy_event::Kind::remove);
  EXPECT_EQ(a.before, cut.vertex);
  EXPECT_EQ(b.after, cut.vertex);
  expect_structure(h);
  expect_every_level_simple(h);
  EXPECT_TRUE(verify_hierarchy(h));
}

// With exact constructions the refinement points lie exactly on their edges.
TEST(Construction, ExactKernelPutsRefinementPointsOnTheEdges) {
  CGAL::Random random(1);
  int checked = 0;
  for (int round = 0; round < 60; ++round) {
    const auto set = random_set<Epeck>(3, 7 + round % 6, random);
    const Compatible_hierarchy_2<Epeck_hierarchy_traits> h(set);
    for (const auto& e : h.topology().events()) {
      if (e.kind != Hierarchy_event::Kind::insert) continue;
      for (std::size_t s = 0; s < 3; ++s) {
        const auto &p = h.points(s)[e.after], &m = h.points(s)[e.vertex], &q = h.points(s)[e.before];
        ASSERT_TRUE(CGAL::collinear(p, m, q) && CGAL::collinear_are_strictly_ordered_along_line(p, m, q));
        ++checked;
      }
    }
    ASSERT_TRUE(verify_hierarchy(h));
  }
  EXPECT_GT(checked, 0);
}

TEST(Construction, RandomSinglePolygonsReduceToTheirRoot) {
  CGAL::Random random(5);
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 3 + round % 40;
    const Hierarchy h({random_polygon<Epick>(n, random, round % 3 == 0 ? 15 : 0)});
    expect_structure(h);
    expect_every_level_simple(h);
    const Verification_result r = verify_hierarchy(h);
    ASSERT_TRUE(r) << "round " << round << ": " << r.message();
  }
}

TEST(Construction, RandomSetsOfTwoToFourShapes) {
  CGAL::Random random(9);
  std::size_t forced = 0;
  for (int round = 0; round < 300; ++round) {
    const auto set = random_set<Epick>(2 + round % 3, 5 + round % 20, random, round % 4 == 0 ? 20 : 0);
    const Hierarchy h(set);
    forced += h.statistics().forced_refinements > 0;
    expect_structure(h);
    expect_every_level_simple(h);
    const Verification_result r = verify_hierarchy(h);
    ASSERT_TRUE(r) << "round " << round << ": " << r.message();
  }
  EXPECT_GT(forced, 0u);  // the sets exercise the forced refinement
  std::printf("[ info     ] forced refinement in %zu of 300 random sets\n", forced);
}

// The flat-first order and the greedy schedule build other hierarchies by
// the same exact tests: every one verifies, on random sets (with forced
// refinement) as on the corpus.
TEST(Construction, OtherOrdersAndSchedulesBuildValidHierarchiesOfRandomSets) {
  Compatible_hierarchy_options flat_first;
  flat_first.removal_order = Removal_order::flat_first;
  for (const Compatible_hierarchy_options& options : {flat_first, greedy_schedule()}) {
    CGAL::Random random(13);
    for (int round = 0; round < 150; ++round) {
      const auto set = random_set<Epick>(2 + round % 3, 5 + round % 20, random, round % 4 == 0 ? 20 : 0);
      const Hierarchy h(set, options);
      expect_structure(h);
      expect_every_level_simple(h);
      const Verification_result r = verify_hierarchy(h);
      ASSERT_TRUE(r) << "round " << round << ": " << r.message();
    }
  }
}

namespace {

// The longest chain of parents, root excluded.
std::size_t parent_chain_length(const Hierarchy_topology& t) {
  const auto& triangles = t.triangles();
  std::vector<std::size_t> length(triangles.size(), 0);
  std::size_t longest = 0;
  // Parents are at higher levels, so they come later: walk from the root down.
  for (std::size_t k = triangles.size() - 1; k-- > 0;) {
    const std::size_t parent = triangles[k].parent;
    length[k] = parent == t.root() ? 1 : length[parent] + 1;
    longest = std::max(longest, length[k]);
  }
  return longest;
}

}  // namespace

// Rounds remove a maximal independent set a level: on the corpus, a tenth
// of the levels or fewer, and parent chains at most half as long, as the
// greedy schedule's.
TEST(Construction, RoundsShortenTheChainsOfParents) {
  for (const std::string& name : small_corpus_sets()) {
    const auto set = load_set<Epick>(name);
    const Hierarchy rounds(set), paper(set, greedy_schedule());
    const std::size_t chain = parent_chain_length(rounds.topology()),
                      paper_chain = parent_chain_length(paper.topology());
    std::printf("[ info     ] %s: %d levels, chains up to %zu (greedy: %d levels, chains up to %zu)\n", name.c_str(),
                rounds.level_count(), chain, paper.level_count(), paper_chain);
    EXPECT_LE(10 * rounds.level_count(), paper.level_count()) << name;
    EXPECT_LE(2 * chain, paper_chain) << name;
  }
}

// Every corpus set up to 2,000 vertices; the angle-vector tests cover the
// 20,000-vertex set, whose construction and check take most of a minute.
TEST(Construction, FlatFirstOrderBuildsValidHierarchiesOfTheCorpus) {
  Compatible_hierarchy_options options;
  options.removal_order = Removal_order::flat_first;
  for (const std::string& name : small_corpus_sets()) {
    const auto set = load_set<Epick>(name);
    const Hierarchy h(set, options), paper(set);
    expect_structure(h);
    const Verification_result r = verify_hierarchy(h);
    EXPECT_TRUE(r) << name << ": " << r.message();
    EXPECT_NE(json_of(h), json_of(paper)) << name << ": the order changes the hierarchy";
  }
}

class Corpus : public ::testing::TestWithParam<std::string> {};

TEST_P(Corpus, BothKernelsBuildValidHierarchies) {
  const Hierarchy h(load_set<Epick>(GetParam()));
  expect_structure(h);
  const Verification_result r = verify_hierarchy(h);
  EXPECT_TRUE(r) << r.message();
  if (h.topology().input_vertex_count() <= 2000)  // within the default budget of the second opinion
    EXPECT_EQ(r.levels_checked_independently, r.level_count + 1);
  else
    EXPECT_GE(r.levels_checked_independently, 2);

  // The exact kernel's refinement points are exact midpoints, the other's are
  // rounded: the keys differ in the last bits, so the hierarchies may too.
  const Compatible_hierarchy_2<Epeck_hierarchy_traits> exact(load_set<Epeck>(GetParam()));
  expect_structure(exact);
  EXPECT_TRUE(verify_hierarchy(exact));
}

TEST_P(Corpus, SameInputGivesByteIdenticalJson) {
  const auto set = load_set<Epick>(GetParam());
  EXPECT_EQ(json_of(Hierarchy(set)), json_of(Hierarchy(set)));
}

INSTANTIATE_TEST_SUITE_P(Sets, Corpus, ::testing::ValuesIn(corpus_sets()), [](const auto& info) {
  std::string name = info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
});

TEST(Construction, CapOnCreatedVerticesGivesAClearError) {
  CGAL::Random random(9);
  for (int round = 0; round < 400; ++round) {
    const auto set = random_set<Epick>(3, 8 + round % 10, random);
    Compatible_hierarchy_options options = greedy_schedule();  // which needs forced refinement more often
    options.size_restriction = false;
    if (Hierarchy(set, options).statistics().forced_refinements == 0) continue;
    options.max_created_vertices = 1;
    try {
      Hierarchy h(set, options);
      FAIL() << "the cap of 1 created vertex was not enforced";
    } catch (const Construction_error& e) {
      EXPECT_NE(std::string(e.what()).find("cap of 1 created vertices"), std::string::npos) << e.what();
    }
    return;
  }
  FAIL() << "no random set needed forced refinement";
}

// d_max shares the pairs of shapes among the threads; how many does not
// change the hierarchy.
TEST(Construction, ThreadCountDoesNotChangeTheHierarchy) {
  const auto shapes = load_set<Epick>("letters-M-5fonts-n120");  // 10 pairs
  Compatible_hierarchy_options one, three;
  one.threads = 1;
  three.threads = 3;
  const Hierarchy a(shapes, one), b(shapes, three), c(shapes);
  EXPECT_GT(a.statistics().d_max, 0.0);
  EXPECT_EQ(a.statistics().d_max, b.statistics().d_max);
  EXPECT_EQ(a.statistics().d_max, c.statistics().d_max);
  EXPECT_EQ(a.topology().triangles(), b.topology().triangles());
}
