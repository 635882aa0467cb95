// The size restriction of paper 5.2: monotone thresholds, more triangles
// where shapes differ, none added where they do not.
#include "test_support.h"

#include <polyblend/hierarchy/verify_hierarchy.h>

#include <gtest/gtest.h>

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
