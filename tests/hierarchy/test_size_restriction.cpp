// The size restriction of paper 5.2: monotone thresholds, more triangles
// where shapes differ, none added where they do not.
#include "test_support.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/base/limits.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/hierarchy/verify_hierarchy.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace polyblend;
using namespace polyblend_test;
using Hierarchy = Compatible_hierarchy_2<Epick_hierarchy_traits>;

namespace {

Compatible_hierarchy_options with_size_restriction(bool on) {
  Compatible_hierarchy_options options;
  options.size_restriction = on;
  return options;
}

// Builds with an observer that checks every threshold against its previous
// value, and that it is called once a level.
void expect_monotone_thresholds(const std::vector<std::vector<Epick::Point_2>>& shapes, Removal_schedule schedule) {
  std::vector<double> previous;
  int steps = 0;
  Compatible_hierarchy_options options;
  options.schedule = schedule;
  options.size_thresholds_observer = [&](const std::vector<double>& thresholds) {
    if (!previous.empty())
      for (std::size_t s = 0; s < thresholds.size(); ++s) EXPECT_GE(thresholds[s], previous[s]) << "step " << steps;
    previous = thresholds;
    ++steps;
  };
  const Hierarchy h(shapes, options);
  EXPECT_TRUE(verify_hierarchy(h));
  EXPECT_EQ(steps, h.level_count() - 1);  // no step makes the root
}

}  // namespace

TEST(Size_restriction, ThresholdsNeverDecrease) {
  for (const Removal_schedule schedule : {Removal_schedule::greedy, Removal_schedule::rounds}) {
    for (const char* set : {"paper-bird-donkey-n200", "animals-fa-fish-dove-crow-n200", "letters-M-5fonts-n120"})
      expect_monotone_thresholds(load_set<Epick>(set), schedule);
    CGAL::Random random(4);
    for (int round = 0; round < 50; ++round)
      expect_monotone_thresholds(random_set<Epick>(3, 10 + round, random), schedule);
  }
}

TEST(Size_restriction, StronglyDifferentShapesGetMoreTriangles) {
  for (const std::string& set : corpus_sets()) {
    if (set.find("n20000") != std::string::npos) continue;  // the same holds; it only takes longer
    const auto shapes = load_set<Epick>(set);
    const Hierarchy on(shapes, with_size_restriction(true)), off(shapes, with_size_restriction(false));
    EXPECT_GT(on.statistics().d_max, 0.2) << set;
    EXPECT_GT(on.topology().triangles().size(), off.topology().triangles().size()) << set;
    EXPECT_EQ(on.topology().triangles().size(),
              off.topology().triangles().size() + on.statistics().size_refinement_vertices +
                  on.statistics().forced_refinement_vertices - off.statistics().forced_refinement_vertices)
        << set;
    EXPECT_LE(on.statistics().size_refinement_vertices,
              static_cast<std::size_t>(std::round(shapes[0].size() * on.statistics().d_max)))
        << set;
  }
}

TEST(Size_restriction, IdenticalShapesGetNoMoreTriangles) {
  for (const std::string& set : corpus_sets()) {
    if (set.find("n20000") != std::string::npos) continue;
    const auto shape = load_set<Epick>(set).front();
    const Hierarchy on({shape, shape}, with_size_restriction(true)), off({shape, shape}, with_size_restriction(false));
    EXPECT_LT(on.statistics().d_max, 1e-6) << set;
    EXPECT_EQ(on.topology().triangles().size(), off.topology().triangles().size()) << set;
  }
}

TEST(Size_restriction, GivenDmaxIsUsed) {
  const auto shapes = load_set<Epick>("paper-bird-donkey-n200");
  Compatible_hierarchy_options options;
  options.d_max = 3.0;
  const Hierarchy more(shapes, options);
  EXPECT_EQ(more.statistics().d_max, 3.0);
  EXPECT_GT(more.topology().triangles().size(), Hierarchy(shapes).topology().triangles().size());
  EXPECT_TRUE(verify_hierarchy(more));
}

TEST(Size_restriction, ExactKernelHierarchiesVerify) {
  const Compatible_hierarchy_2<Epeck_hierarchy_traits> h(load_set<Epeck>("jet-spider-n300"));
  EXPECT_GT(h.statistics().size_refinement_vertices, 0u);
  EXPECT_TRUE(verify_hierarchy(h));
}

namespace {

// A star-shaped polygon of n vertices with random radii in [0.3, 1].
Polygon_2d star(std::size_t n, CGAL::Random& random) {
  Polygon_2d p;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = (static_cast<double>(k) + 0.9 * random.get_double()) * 2 * M_PI / static_cast<double>(n);
    const double radius = random.get_double(0.3, 1.0);
    p.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return p;
}

double largest_of_every_pair(const std::vector<Polygon_2d>& shapes) {
  double largest = 0;
  for (std::size_t a = 0; a < shapes.size(); ++a)
    for (std::size_t b = a + 1; b < shapes.size(); ++b)
      largest = std::max(largest, turning_function_distance(shapes[a], shapes[b]));
  return largest;
}

}  // namespace

// d_max is the largest distance of every pair up to exact_d_max_shapes
// shapes; beyond, to a billionth, whenever the search says its bounds ruled
// out every pair it did not measure; else at least half of it and never more. The
// same pairs are measured whatever the thread count.
TEST(Size_restriction, DmaxIsTheLargestDistanceWhereTheBoundsAllowAndNeverBelowHalf) {
  CGAL::Random random(5);
  for (const std::size_t count :
       {std::size_t{2}, std::size_t{3}, std::size_t{4}, exact_d_max_shapes, exact_d_max_shapes + 1, std::size_t{40}}) {
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<Polygon_2d> shapes;
      for (std::size_t s = 0; s < count; ++s) shapes.push_back(star(5 + random.get_int(0, 20), random));
      const double exact = largest_of_every_pair(shapes);
      const auto search = polyblend::largest_turning_distance_details(shapes, 4000, 1);
      const auto threaded = polyblend::largest_turning_distance_details(shapes, 4000, 3);
      EXPECT_EQ(threaded.d_max, search.d_max) << count;
      EXPECT_EQ(threaded.measured, search.measured) << count;
      EXPECT_EQ(largest_turning_distance(shapes, 4000, 1), search.d_max) << count;
      EXPECT_LE(search.measured, count * (count - 1) / 2) << count;
      if (count <= exact_d_max_shapes) {
        EXPECT_TRUE(search.exact) << count;
        EXPECT_EQ(search.d_max, exact) << count;
      } else if (search.exact) {
        EXPECT_NEAR(search.d_max, exact, 1e-9 * exact + 1e-12) << count;
      } else {
        EXPECT_LE(search.d_max, exact) << count;
        EXPECT_GE(search.d_max, exact / 2) << count;
      }
    }
  }
}

// Copies of one shape: no pivot is taken twice, and every pair is measured once.
TEST(Size_restriction, DmaxOfCopiesOfOneShape) {
  CGAL::Random random(3);
  const std::vector<Polygon_2d> shapes(exact_d_max_shapes + 4, star(12, random));
  const auto search = polyblend::largest_turning_distance_details(shapes, 4000, 2);
  EXPECT_TRUE(search.exact);
  EXPECT_NEAR(search.d_max, largest_of_every_pair(shapes), 1e-12);
  EXPECT_LT(search.measured, shapes.size() * (shapes.size() - 1) / 2);
}

// Many variations of a few shapes, as in a morph through a family of
// outlines: the pivots' bounds rule out most pairs, and d_max is still the
// largest distance of every pair.
TEST(Size_restriction, DmaxOfAFamilyOfShapesMeasuresFewPairs) {
  CGAL::Random random(11);
  std::vector<Polygon_2d> parents;
  for (int p = 0; p < 3; ++p) parents.push_back(star(24, random));
  std::vector<Polygon_2d> shapes;
  for (std::size_t s = 0; s < 60; ++s) {
    Polygon_2d shape = parents[s % parents.size()];
    for (Point_2d& q : shape) {
      const double scale = 1.0 + 0.02 * (random.get_double() - 0.5);
      q = {q.x * scale, q.y * scale};
    }
    shapes.push_back(shape);
  }
  const auto search = polyblend::largest_turning_distance_details(shapes, 4000, 2);
  EXPECT_TRUE(search.exact);
  const double exact = largest_of_every_pair(shapes);
  EXPECT_NEAR(search.d_max, exact, 1e-9 * exact + 1e-12);
  EXPECT_LT(search.measured, shapes.size() * (shapes.size() - 1) / 2 / 5) << search.measured;
}

// A comb of thin teeth folds back when resampled coarsely: finer copies are
// tried, up to four times the size, then the shape itself if it is no
// larger; a larger one is refused rather than measured in quadratic time.
TEST(Size_restriction, DmaxNeverMeasuresAHugeShapeThatFoldsWhenResampled) {
  Polygon_2d comb{{0, -1}};
  const std::size_t teeth = 60;
  for (std::size_t k = 0; k < teeth; ++k) {
    const double x = static_cast<double>(k);
    comb.insert(comb.end(), {{x, 0}, {x, 10}, {x + 0.01, 10}, {x + 0.01, 0}});
  }
  comb.push_back({static_cast<double>(teeth), -1});
  ASSERT_TRUE(check_simple(comb));
  CGAL::Random random(1);
  const std::vector<Polygon_2d> pair{comb, star(40, random)};  // a star: its copies turn once
  const std::size_t n = comb.size();
  const auto folds = [&](std::size_t size) {
    if (size >= n) return false;
    const Polygon_2d copy = resample_by_arc_length(comb, size);
    double turn = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const Point_2d &a = copy[(i + size - 1) % size], &b = copy[i], &c = copy[(i + 1) % size];
      turn += std::atan2((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x),
                         (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y));
    }
    return std::abs(std::abs(turn) - 2 * M_PI) > 1e-6;
  };
  // A size whose copies fold at 1, 2 and 4 times it: refused.
  std::size_t refused = 0, measured_whole = 0;
  for (std::size_t size = 4; 4 * size < n && !refused; ++size)
    if (folds(size) && folds(2 * size) && folds(4 * size)) refused = size;
  // A size whose copies fold until they would not be smaller than the shape: measured whole.
  for (std::size_t size = (n + 3) / 4; size < n && !measured_whole; ++size)
    if (folds(size) && (2 * size >= n || folds(2 * size))) measured_whole = size;
  ASSERT_NE(refused, 0u);
  ASSERT_NE(measured_whole, 0u);
  EXPECT_EQ(largest_turning_distance(pair, measured_whole, 1), turning_function_distance(pair[0], pair[1]));
  try {
    largest_turning_distance(pair, refused, 1);
    ADD_FAILURE() << "a comb whose copies of " << refused << " to " << 4 * refused << " points fold was measured";
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.shape(), 0u);
    EXPECT_NE(e.reason().find("give d_max (--dmax)"), std::string::npos) << e.reason();
  }
}
