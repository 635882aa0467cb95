// Tests of the weight propagation (Weight_field), the per-frame mixing and
// the keyframed weights (Weight_track), on a hierarchy written by hand and on
// corpus hierarchies.
#include "allocation_counter.h"
#include "test_geometry.h"
#include "test_support.h"

#include <polyblend/base/Invalid_input.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/handover.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

namespace {

using namespace polyblend;
using polyblend_test::Epick;
using polyblend_test::max_distance;

// ---- the hand-made hierarchy -------------------------------------------------
//
// A hexagon 0..5 and the events
//   remove 1 (level 1)               T0 = (1; 0 -> 2)        ring 0 2 3 4 5
//   insert 6 between 0 and 2         (level 2)               ring 0 6 2 3 4 5
//   remove 3 (level 2)               T1 = (3; 2 -> 4)        ring 0 6 2 4 5
//   insert 7 between 2 and 4         (level 3)               ring 0 6 2 7 4 5
//   remove 6 (level 3)               T2 = (6; 0 -> 2)        ring 0 2 7 4 5
//   remove 7 (level 4)               T3 = (7; 2 -> 4)        ring 0 2 4 5
//   remove 4 (level 5)               T4 = (4; 2 -> 5)        ring 0 2 5
//   root                             T5 = (0; 5 -> 2), level 6
// Parents (the triangle of a base vertex with the smallest level above):
//   T0 -> T5, T1 -> T4, T2 -> T5, T3 -> T4, T4 -> T5.
// Edges: T0 {0,1} {1,2} {0,2}; T1 {2,3} {3,4} {2,4}; T2 {0,6} {2,6} {0,2};
//   T3 {2,7} {4,7} {2,4}; T4 {2,4} {4,5} {2,5}; T5 {0,5} {0,2} {2,5}.
//   Shared: {0,2} by T0 T2 T5, {2,4} by T1 T3 T4, {2,5} by T4 T5.
// Link graph (parent-child and shared edges; T0-T2 and T1-T3 only by edges):
//   T0: T2 T5   T1: T3 T4   T2: T0 T5   T3: T1 T4   T4: T1 T3 T5   T5: T0 T2 T4
Hierarchy_topology hand_topology() {
  using E = Hierarchy_event;
  return derive_topology(6, {E::removal(1, 1), E::insertion(6, 0, 2, 2), E::removal(3, 2), E::insertion(7, 2, 4, 3),
                             E::removal(6, 3), E::removal(7, 4), E::removal(4, 5)});
}

TEST(WeightField, HandHierarchyHasTheExpectedTopology) {
  const Hierarchy_topology topo = hand_topology();
  ASSERT_EQ(topo.triangles().size(), 6u);
  const std::vector<std::size_t> parents{5, 4, 5, 4, 5};
  for (std::size_t t = 0; t < 5; ++t) EXPECT_EQ(topo.triangles()[t].parent, parents[t]) << t;
  const Weight_field field(topo, {{{{0, 2}}, false}, {{{3, 5}}, false}}, 1.0);
  const std::vector<std::vector<std::size_t>> links{{2, 5}, {3, 4}, {0, 5}, {1, 4}, {1, 3, 5}, {0, 2, 4}};
  for (std::size_t t = 0; t < 6; ++t) EXPECT_EQ(field.neighbours(t), links[t]) << t;
}

// Groups A = {0, 1, 2}, B = {3, 4, 5}. Vertex 6 is inserted between 0 and 2
// (both A) and takes A; vertex 7 between 2 (A) and 4 (B) takes none.
// Seeds A: T0 (detail 1), T2 (detail 6), T5 (root, vertices 0 and 2).
// Seeds B: T1 (detail 3), T4 (detail 4), T5 (root, vertex 5). T3 seeds nothing.
// Depths A: T0 0, T2 0, T5 0, T4 1 (T5), T1 2 (T4), T3 2 (T4).
// Depths B: T1 0, T4 0, T5 0, T3 1 (T1), T0 1 (T5), T2 1 (T5).
TEST(WeightField, DepthsMatchTheHandComputation) {
  const Weight_field field(hand_topology(), {{{{0, 2}}, false}, {{{3, 5}}, true}}, 1.0);
  EXPECT_EQ(field.group_of(6), 0u);
  EXPECT_EQ(field.group_of(7), Weight_field::no_group);
  const std::vector<std::uint32_t> a{0, 2, 0, 2, 1, 0}, b{1, 0, 1, 1, 0, 0};
  for (std::size_t t = 0; t < 6; ++t) {
    EXPECT_EQ(field.depth(0, t), a[t]) << t;
    EXPECT_EQ(field.depth(1, t), b[t]) << t;
  }
  // sigma 1: e = exp(-d^2), all above the default epsilon. T3 holds A at
  // depth 2 and B at depth 1; B has the scaling flag.
  const Information_list info = field.information(3);
  ASSERT_EQ(info.size(), 2u);
  const double ea = std::exp(-4.0), eb = std::exp(-1.0);
  EXPECT_EQ(info[0].group, 0u);
  EXPECT_DOUBLE_EQ(info[0].weight, ea);
  EXPECT_DOUBLE_EQ(info[1].weight, eb);
  EXPECT_DOUBLE_EQ(info[0].share, ea / (ea + eb));
  EXPECT_DOUBLE_EQ(field.scaling_weight(3), eb / (ea + eb));
  EXPECT_DOUBLE_EQ(field.scaling_weight(1), 1 / (1 + ea));  // T1: B at depth 0, A at depth 2
}

TEST(WeightField, EpsilonCutsAndUnreachedTrianglesTakeTheirNearestGroups) {
  // epsilon 0.5 keeps depth 0 only (exp(-1) < 0.5). T3 is depth 0 for
  // neither group and takes B, its nearest (depth 1 against 2).
  const Weight_field cut(hand_topology(), {{{{0, 2}}, false}, {{{3, 5}}, false}}, 1.0, 0.5);
  ASSERT_EQ(cut.information(3).size(), 1u);
  EXPECT_EQ(cut.information(3)[0].group, 1u);
  EXPECT_EQ(cut.information(3)[0].share, 1.0);
  ASSERT_EQ(cut.information(5).size(), 2u);  // the root seeds both
  EXPECT_EQ(cut.information(5)[0].share, 0.5);
  // Groups A = {0, 1, 2, 3}, B = {4, 5}: T3 (vertex 7 between 2 in A and 4
  // in B) is at depth 1 from A (via T1) and from B (via T4): a tie, equal shares.
  const Weight_field tie(hand_topology(), {{{{0, 3}}, false}, {{{4, 5}}, false}}, 1.0, 0.5);
  EXPECT_EQ(tie.depth(0, 3), 1u);
  EXPECT_EQ(tie.depth(1, 3), 1u);
  ASSERT_EQ(tie.information(3).size(), 2u);
  EXPECT_EQ(tie.information(3)[0].share, 0.5);
  EXPECT_EQ(tie.information(3)[1].share, 0.5);
}

TEST(WeightField, RowsAreTheInformationWeightedMeansAndSumToOne) {
  const Weight_field field(hand_topology(), {{{{0, 2}}, false}, {{{3, 5}}, false}}, 2.0);
  const Group_weights weights({{3, 1, 0}, {0, 1, 1}});  // normalised: (0.75, 0.25, 0), (0, 0.5, 0.5)
  const Triangle_weights w = field.mix(weights);
  ASSERT_EQ(w.shape.size(), 18u);
  for (std::size_t t = 0; t < 6; ++t) {
    const double ea = std::exp(-std::pow(field.depth(0, t), 2) / 2.0),
                 eb = std::exp(-std::pow(field.depth(1, t), 2) / 2.0);
    const double expected[3] = {0.75 * ea / (ea + eb), (0.25 * ea + 0.5 * eb) / (ea + eb), 0.5 * eb / (ea + eb)};
    double sum = 0;
    for (std::size_t s = 0; s < 3; ++s) {
      EXPECT_NEAR(w.shape[t * 3 + s], expected[s], 1e-15) << t << " " << s;
      sum += w.shape[t * 3 + s];
    }
    EXPECT_NEAR(sum, 1.0, 1e-15) << t;
    EXPECT_EQ(w.scaling[t], 0.0);
  }
}

TEST(WeightField, RefusesGroupsThatDoNotSplitTheVertices) {
  const Hierarchy_topology topo = hand_topology();
  auto message = [&](const std::vector<Vertex_group>& groups, double sigma = 1.0, double epsilon = 1e-4) {
    try {
      Weight_field(topo, groups, sigma, epsilon);
    } catch (const Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({{{{0, 2}}, false}, {{{2, 5}}, false}}), "group 1, range 0: vertex 2 is also in group 0");
  EXPECT_EQ(message({{{{0, 2}}, false}, {{{4, 5}}, false}}), "vertex 3 is in no group");
  EXPECT_EQ(message({{{{0, 2}}, false}, {{{3, 6}}, false}}),
            "group 1, range 0: vertex 6 is out of range (the shapes have 6 vertices)");
  EXPECT_EQ(message({{{{2, 0}, {3, 5}}, false}}), "group 0, range 0: range [2, 0] is reversed");
  EXPECT_EQ(message({{{{0, 5}}, false}, {{}, false}}), "group 1: the group has no vertex");
  EXPECT_EQ(message({{{{0, 5}}, false}}, 0.0), "sigma 0 is not a positive finite number");
  EXPECT_EQ(message({{{{0, 5}}, false}}, 1.0, 1.0), "epsilon 1 is not in (0, 1)");
}

TEST(GroupWeights, NormalisesAndRefuses) {
  Group_weights w(2, 3);
  EXPECT_EQ(w.row(1)[2], 1.0 / 3);
  w.assign(0, {2, 1, 1});
  EXPECT_EQ(w.row(0)[0], 0.5);
  EXPECT_EQ(w.row(0)[1], 0.25);
  EXPECT_THROW(w.assign(0, {1, -1, 1}), Invalid_input);
  EXPECT_THROW(w.assign(0, {0, 0, 0}), Invalid_input);
  EXPECT_THROW(w.assign(0, {1, 1}), Invalid_input);
  EXPECT_THROW(w.assign(2, {1, 1, 1}), Invalid_input);
  try {
    w.assign(1, {1, -0.5, 1});
  } catch (const Invalid_input& e) {
    EXPECT_STREQ(e.what(), "shape 1: group 1: weight -0.5 is negative");
  }
}

// ---- keyframes ------------------------------------------------------------------

const std::vector<Weight_key> fig14_keys{
    {0.0, {1, 0, 0}}, {0.2, {0.3, 0.1, 0.6}}, {0.5, {0.5, 0.5, 0}}, {0.6, {0.1, 0.3, 0.6}}, {1.0, {0, 1, 0}}};

TEST(WeightTrack, KeyTimesGiveTheKeysExactly) {
  for (Interpolation mode : {Interpolation::linear, Interpolation::smooth}) {
    const Weight_track track(fig14_keys, mode);
    for (const Weight_key& key : fig14_keys) EXPECT_EQ(track.at(key.time), key.weights) << key.time;
    EXPECT_EQ(track.at(-1.0), fig14_keys.front().weights);
    EXPECT_EQ(track.at(2.0), fig14_keys.back().weights);
  }
  const Weight_track linear(fig14_keys, Interpolation::linear);
  EXPECT_NEAR(linear.at(0.1)[0], 0.65, 1e-15);
  EXPECT_NEAR(linear.at(0.55)[2], 0.3, 1e-15);
  EXPECT_EQ(Weight_track(std::vector<double>{1, 2}).at(0.7), (std::vector<double>{1, 2}));
}

TEST(WeightTrack, SmoothStaysWithinTheKeysAndIsMonotoneBetweenMonotoneKeys) {
  // Uneven secants make the plain cubic overshoot; the limited slopes must not.
  const std::vector<Weight_key> keys{{0.0, {0, 1}},   {0.1, {0.05, 0.2}}, {0.15, {0.9, 0.15}},
                                     {0.8, {1, 0.1}}, {0.9, {0.2, 0.9}},  {1.0, {0.2, 1}}};
  const Weight_track track(keys, Interpolation::smooth);
  // +1: rises, -1: falls, 0: flat, per channel on (0, 0.8], (0.8, 0.9], (0.9, 1].
  const int trend[3][2] = {{+1, -1}, {-1, +1}, {0, +1}};
  std::vector<double> previous = track.at(0.0);
  for (int i = 1; i <= 100000; ++i) {
    const double t = i / 100000.0;
    const std::vector<double> w = track.at(t);
    const auto next =
        std::lower_bound(keys.begin(), keys.end(), t, [](const Weight_key& k, double x) { return k.time < x; });
    const Weight_key &a = *(next - 1), &b = *next;  // a.time < t <= b.time
    const int region = t <= 0.8 ? 0 : t <= 0.9 ? 1 : 2;
    for (std::size_t s = 0; s < 2; ++s) {
      ASSERT_GE(w[s], std::min(a.weights[s], b.weights[s])) << t << " " << s;
      ASSERT_LE(w[s], std::max(a.weights[s], b.weights[s])) << t << " " << s;
      const double step = w[s] - previous[s];
      const double signed_step = trend[region][s] * step;
      ASSERT_TRUE(trend[region][s] == 0 ? step == 0 : signed_step >= 0) << t << " " << s << " " << step;
    }
    previous = w;
  }
}

TEST(WeightTrack, SmoothIsNotLinear) {
  const Weight_track smooth(fig14_keys, Interpolation::smooth), linear(fig14_keys, Interpolation::linear);
  EXPECT_GT(std::abs(smooth.at(0.3)[0] - linear.at(0.3)[0]), 1e-3);
}

TEST(WeightTrack, RefusesBadKeys) {
  auto message = [](const std::vector<Weight_key>& keys) {
    try {
      Weight_track(keys, Interpolation::smooth);
    } catch (const Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({}), "expected at least one key");
  EXPECT_EQ(message({{0.0, {1, 0}}, {1.5, {0, 1}}}), "key 1: time 1.5 is not in [0, 1]");
  EXPECT_EQ(message({{0.5, {1, 0}}, {0.5, {0, 1}}}), "key 1: time 0.5 does not follow 0.5 (times must increase)");
  EXPECT_EQ(message({{0.0, {1, 0}}, {1.0, {0, 1, 0}}}), "key 1: expected 2 weights (one per shape), found 3");
  EXPECT_EQ(message({{0.0, {1, 0}}, {1.0, {0, -2}}}), "shape 1: key 1: weight -2 is negative");
  EXPECT_EQ(message({{0.0, {0, 0}}}), "key 0: the weights are all zero");
}

// ---- corpus hierarchies ---------------------------------------------------------

const Numeric_hierarchy& corpus_hierarchy() {
  static const Numeric_hierarchy h = make_numeric_hierarchy(
      Compatible_hierarchy_2<>(polyblend_test::load_set<Epick>("animals-ph-dog-cat-horse-n200")));
  return h;
}

// Three groups: vertices [0, 59], [60, 139], [140, N - 1].
std::vector<Vertex_group> thirds(const Numeric_hierarchy& h, bool scaling = false) {
  const auto last = static_cast<Vertex_id>(h.input_vertex_count() - 1);
  return {{{{0, 59}}, scaling}, {{{60, 139}}, false}, {{{140, last}}, false}};
}

// test_geometry.h has no diameter; the blending tests measure errors against it.
double diameter(const Polygon_2d& p) {
  double d = 0;
  for (const Point_2d& a : p)
    for (const Point_2d& b : p) d = std::max(d, polyblend_test::distance(a, b));
  return d;
}

std::vector<double> row_vector(const Group_weights& w, std::size_t g) { return {w.row(g), w.row(g) + w.shape_count()}; }

TEST(WeightFieldCorpus, LargeSigmaGivesTheUniformBlendOfTheMeanGroupWeights) {
  const Numeric_hierarchy& h = corpus_hierarchy();
  const Group_weights weights({{1, 0, 0}, {0.2, 0.3, 0.5}, {0, 1, 3}});
  std::vector<double> mean(3, 0.0);
  for (std::size_t g = 0; g < 3; ++g)
    for (std::size_t s = 0; s < 3; ++s) mean[s] += weights.row(g)[s] / 3;
  Blender blender(h);
  const Polygon_2d uniform = blender.blend(mean);
  const Weight_field field(h.topology(), thirds(h), 1e14);
  const Polygon_2d spread = blender.blend(field.mix(weights));
  EXPECT_LE(max_distance(spread, uniform), 1e-9 * diameter(uniform));
  // A moderate sigma is clearly not uniform: the test can tell them apart.
  const Weight_field local(h.topology(), thirds(h), 4.0);
  EXPECT_GT(max_distance(blender.blend(local.mix(weights)), uniform), 1e-3 * diameter(uniform));
}

TEST(WeightFieldCorpus, OneGroupIsTheUniformBlendBitForBit) {
  const Numeric_hierarchy& h = corpus_hierarchy();
  const auto last = static_cast<Vertex_id>(h.input_vertex_count() - 1);
  for (bool scaling : {false, true}) {
    const Weight_field field(h.topology(), {{{{0, 40}, {41, last}}, scaling}}, 4.0);
    for (const std::vector<double>& w : {std::vector<double>{2, 1, 1}, std::vector<double>{0.1, 0.7, 0.35}}) {
      const Group_weights weights({w});
      Blender a(h), b(h);
      const Polygon_2d& mixed = a.blend(field.mix(weights));
      const Polygon_2d& uniform = b.blend(row_vector(weights, 0), scaling);
      ASSERT_EQ(mixed.size(), uniform.size());
      for (std::size_t i = 0; i < mixed.size(); ++i) ASSERT_EQ(mixed[i], uniform[i]) << i;
    }
  }
}

TEST(WeightFieldCorpus, SmallSigmaKeepsEachGroupsTrianglesAtItsWeights) {
  const Numeric_hierarchy& h = corpus_hierarchy();
  const Weight_field field(h.topology(), thirds(h, true), 0.1);
  const Group_weights weights({{1, 0, 0}, {0, 1, 0}, {0.25, 0.25, 0.5}});
  const Triangle_weights w = field.mix(weights);
  const auto& triangles = h.topology().triangles();
  std::size_t checked = 0;
  for (std::size_t t = 0; t + 1 < triangles.size(); ++t) {
    const std::size_t g = field.group_of(triangles[t].detail);
    if (g == Weight_field::no_group) continue;
    ++checked;
    for (std::size_t s = 0; s < 3; ++s) ASSERT_EQ(w.shape[t * 3 + s], weights.row(g)[s]) << t;
    ASSERT_EQ(w.scaling[t], g == 0 ? 1.0 : 0.0) << t;
  }
  EXPECT_GE(checked, h.input_vertex_count() - 3);
}

TEST(WeightFieldCorpus, EveryRowSumsToOne) {
  const Numeric_hierarchy& h = corpus_hierarchy();
  for (double sigma : {0.1, 2.0, 40.0}) {
    const Weight_field field(h.topology(), thirds(h, true), sigma);
    const Triangle_weights w = field.mix(Group_weights({{1, 0, 0}, {0, 5, 1}, {1, 1, 1}}));
    for (std::size_t t = 0; t < h.triangle_count(); ++t) {
      double sum = 0;
      for (std::size_t s = 0; s < 3; ++s) sum += w.shape[t * 3 + s];
      ASSERT_NEAR(sum, 1.0, 1e-15) << t;
      ASSERT_GE(w.scaling[t], 0.0);
      ASSERT_LE(w.scaling[t], 1.0);
    }
  }
}

TEST(WeightFieldCorpus, HundredFrameMorphIsFiniteAndFramesAllocateNothing) {
  const Numeric_hierarchy& h = corpus_hierarchy();
  const Weight_field field(h.topology(), thirds(h), 2.0);
  const std::vector<Weight_track> tracks{
      Weight_track({{0, {1, 0, 0}}, {1, {0, 1, 0}}}, Interpolation::linear),
      Weight_track({{0, {1, 0, 0}}, {0.5, {0, 0, 1}}, {1, {0, 1, 0}}}, Interpolation::smooth),
      Weight_track(std::vector<double>{0, 1, 0})};
  Group_weights weights(3, 3);
  Triangle_weights w;
  Blender blender(h);
  for (int f = 0; f < 100; ++f) {
    weights.assign(tracks, f / 99.0);
#if POLYBLEND_TEST_COUNTS_ALLOCATIONS
    const long before = allocation_count.load();
#endif
    field.mix(weights, w);
    if (f > 0) {
#if POLYBLEND_TEST_COUNTS_ALLOCATIONS
      EXPECT_EQ(allocation_count.load(), before) << "frame " << f;
#endif
    }
    const Polygon_2d& out = blender.blend(w);
    for (const Point_2d& p : out) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << "frame " << f;
  }
#if POLYBLEND_TEST_COUNTS_ALLOCATIONS
  const long before = allocation_count.load();
  weights.assign(tracks, 0.3);
  EXPECT_EQ(allocation_count.load(), before);
#endif
}

}  // namespace
