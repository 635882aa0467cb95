// check_simple against CGAL's is_simple on random polygons, and the first
// meeting edges on hand-made ones.
#include "test_support.h"

#include <polyblend/base/check_simple.h>
#include "base/exact_segments.h"  // private: the predicates under test

#include <gtest/gtest.h>

using namespace polyblend;
using namespace polyblend_test;

TEST(Check_simple, ReportsTheFirstMeetingEdges) {
  EXPECT_TRUE(check_simple({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  const Simplicity_report bowtie = check_simple({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  ASSERT_FALSE(bowtie);
  EXPECT_EQ(bowtie.first_edge, 0u);
  EXPECT_EQ(bowtie.second_edge, 2u);
  EXPECT_EQ(bowtie.reason, "edge 0 (0-1) and edge 2 (2-3) meet");
  // Vertex 4 touches edge 0 from above: edges 0 and 3, 0 and 4 meet.
  const Simplicity_report touch = check_simple({{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 0}, {0, 4}});
  ASSERT_FALSE(touch);
  EXPECT_EQ(touch.first_edge, 0u);
  EXPECT_EQ(touch.second_edge, 3u);
  // A spike folding back on its own edge: consecutive edges overlap.
  const Simplicity_report spike = check_simple({{0, 0}, {4, 0}, {2, 0}, {2, 3}});
  ASSERT_FALSE(spike);
  EXPECT_EQ(spike.first_edge, 0u);
  EXPECT_EQ(spike.second_edge, 1u);
  EXPECT_FALSE(check_simple({{0, 0}, {1, 0}}));
  EXPECT_FALSE(check_simple({{0, 0}, {1, 0}, {1, 0}, {0, 1}}));  // a repeated vertex
}

TEST(Check_simple, AgreesWithCgalOnRandomPolygonsAndTheirDamage) {
  CGAL::Random random(17);
  int refused = 0;
  for (int round = 0; round < 400; ++round) {
    const auto polygon = random_polygon<Epick>(4 + round % 30, random, round % 2 ? 10 : 0);
    Polygon_2d p;
    for (const auto& q : polygon) p.push_back({q.x(), q.y()});
    if (round % 3)
      std::swap(p[random.get_int(0, static_cast<int>(p.size()))], p[random.get_int(0, static_cast<int>(p.size()))]);
    const auto k = to_kernel<Epick>(p);
    const bool reference = CGAL::is_simple_2(k.begin(), k.end(), Epick());
    ASSERT_EQ(static_cast<bool>(check_simple(p)), reference) << "round " << round;
    refused += !reference;
  }
  EXPECT_GT(refused, 50);
}

TEST(Check_simple, CorpusShapesAreSimple) {
  for (const std::string& set : corpus_sets())
    for (const std::string& file : set_files(set)) EXPECT_TRUE(check_simple(read_poly(file))) << file;
}

// The numeric stage's own exact predicates against CGAL's, on points that
// make them hard: on a few lines (collinear, or off by a rounding), repeated,
// and at magnitudes from subnormal to near the largest double.
TEST(Exact_segments, AgreeWithCgalOnDegenerateAndExtremePoints) {
  CGAL::Random random(29);
  const double scales[] = {1.0, 0x1p-1060, 1e-300, 0x1p-420, 1e-3, 1e7, 0x1p420, 1e300};
  auto point = [&](double scale) {
    const double t = random.get_int(-4, 5) / 4.0, u = random.get_int(-3, 4);
    const Point_2d on_line{scale * (1 + 3 * t), scale * (2 + 7 * t)};  // on one line, rounded
    if (random.get_int(0, 3) == 0) return Point_2d{scale * u, scale * random.get_int(-3, 4)};
    return on_line;
  };
  int collinear = 0, meeting = 0;
  for (int round = 0; round < 40000; ++round) {
    const double scale = scales[round % 8];
    const Point_2d a = point(scale), b = point(scale), c = point(scale), d = point(scale);
    const Epick::Point_2 ka(a.x, a.y), kb(b.x, b.y), kc(c.x, c.y), kd(d.x, d.y);
    const int reference = static_cast<int>(CGAL::orientation(ka, kb, kc));
    ASSERT_EQ(internal::orientation(a, b, c), reference) << "round " << round;
    collinear += reference == 0;
    const bool meet = CGAL::do_intersect(Epick::Segment_2(ka, kb), Epick::Segment_2(kc, kd));
    ASSERT_EQ(internal::polygon_edges_meet(a, b, c, d, false, false), meet) << "round " << round;
    meeting += meet;
    // Consecutive edges a -> b -> c meet beyond b exactly when they fold back.
    const bool folds = CGAL::collinear(ka, kb, kc) && !CGAL::collinear_are_strictly_ordered_along_line(ka, kb, kc);
    ASSERT_EQ(internal::polygon_edges_meet(a, b, b, c, true, false), folds) << "round " << round;
  }
  EXPECT_GT(collinear, 4000);
  EXPECT_GT(meeting, 4000);
}
