// Tests of the self-intersection repair (paper 7.2): repaired frames are
// simple, frames that were simple are left alone, flat roots are handled.
#include "test_geometry.h"
#include "test_support.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include "blend/repair/Indexed_ring.h"  // private: the ring under test

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace polyblend;
using polyblend_test::Epick;
using Hierarchy = Compatible_hierarchy_2<Compatible_hierarchy_traits_2<Epick>>;

// The repair's fixtures (tests/data/repair and the blends below that
// self-intersect) were found on hierarchies of the greedy schedule.
const Numeric_hierarchy& corpus_hierarchy(const std::string& set,
                                          Removal_schedule schedule = Compatible_hierarchy_options{}.schedule) {
  static std::map<std::pair<std::string, Removal_schedule>, std::unique_ptr<Numeric_hierarchy>> cache;
  std::unique_ptr<Numeric_hierarchy>& h = cache[{set, schedule}];
  Compatible_hierarchy_options options;
  options.schedule = schedule;
  if (!h)
    h = std::make_unique<Numeric_hierarchy>(
        make_numeric_hierarchy(Hierarchy(polyblend_test::load_set<Epick>(set), options)));
  return *h;
}

std::string describe(const Repair_report& r) {
  return "repair: " + std::to_string(r.base_vertices_pulled) + " base, " + std::to_string(r.detail_vertices_pulled) +
         " detail vertices pulled, " + std::to_string(r.details_slid) + " slid, " + std::to_string(r.drops_deferred) +
         " drops deferred, " + std::to_string(r.deferred_drops_taken_over) + " taken over, " +
         std::to_string(r.drops_forced) + " forced, pulled " + std::to_string(r.pull_toward_heaviest_shape) +
         " toward the heaviest shape" + (r.root_degenerate ? ", flat root" : "");
}

bool same_bits(const Polygon_2d& a, const Polygon_2d& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Point_2d)) == 0;
}

class Repair_corpus : public ::testing::TestWithParam<std::string> {};

// The RMS distance between the points of a and b over a's bounding-box diagonal.
double rms_distance_over_diagonal(const Polygon_2d& a, const Polygon_2d& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sum += (a[i].x - b[i].x) * (a[i].x - b[i].x) + (a[i].y - b[i].y) * (a[i].y - b[i].y);
  return std::sqrt(sum / static_cast<double>(a.size())) / bounding_box_diagonal(a);
}

// The guarantee: with repair, every frame of a morph is simple (exact
// check). And the repair stays close: every repaired output is within 1% of
// the diagonal (RMS) of the unrepaired blend, and changes it only near the
// edges that met, so that no vertex moves by more than 5% of the diagonal.
TEST_P(Repair_corpus, EveryFrameOfA101FrameMorphIsSimple) {
  const Numeric_hierarchy& h = corpus_hierarchy(GetParam());
  Blender plain(h), repaired(h, Blender_options{true});
  int plain_simple = 0, needed_repair = 0;
  double moved = 0, worst_moved = 0, farthest = 0;
  for (std::size_t k = 0; k < 101; ++k) {
    const std::vector<double> w = morph_through_shapes(h.shape_count(), k, 101);
    const Polygon_2d unrepaired = plain.blend(w);
    const bool was_simple = check_simple(unrepaired).simple;
    plain_simple += was_simple;
    const Polygon_2d& out = repaired.blend(w);
    const double rms = rms_distance_over_diagonal(unrepaired, out);
    moved += rms / 101;
    worst_moved = std::max(worst_moved, rms);
    farthest = std::max(farthest, polyblend_test::max_distance(unrepaired, out) / bounding_box_diagonal(unrepaired));
    const Simplicity_report report = check_simple(out);
    EXPECT_TRUE(report.simple) << "frame " << k << ": " << report.reason << "; " << describe(repaired.repair_report());
    EXPECT_TRUE(repaired.repair_report().simple) << "frame " << k;
    EXPECT_EQ(repaired.repair_report().drops_forced, 0u) << "frame " << k << " needed the last resort";
    EXPECT_EQ(repaired.repair_report().repaired, !was_simple) << "frame " << k;
    needed_repair += repaired.repair_report().repaired;
  }
  std::printf(
      "[ info     ] %s: %d of 101 frames simple without repair, %d repaired, moved %.3f%% (RMS; worst "
      "frame %.3f%%), farthest vertex %.2f%%\n",
      GetParam().c_str(), plain_simple, needed_repair, 100 * moved, 100 * worst_moved, 100 * farthest);
  EXPECT_LE(worst_moved, 0.01);
  EXPECT_LE(farthest, 0.05);
}

// A frame that was simple comes back unchanged, bit for bit.
TEST_P(Repair_corpus, SimpleFramesAreLeftUnchanged) {
  const Numeric_hierarchy& h = corpus_hierarchy(GetParam());
  Blender plain(h), repaired(h, Blender_options{true});
  for (std::size_t k = 0; k < 101; k += 10) {
    const std::vector<double> w = morph_through_shapes(h.shape_count(), k, 101);
    const Polygon_2d before = plain.blend(w);
    if (!check_simple(before).simple) continue;
    EXPECT_TRUE(same_bits(repaired.blend(w), before)) << "frame " << k;
    EXPECT_FALSE(repaired.repair_report().repaired);
  }
}

INSTANTIATE_TEST_SUITE_P(Sets, Repair_corpus, ::testing::ValuesIn(polyblend_test::corpus_sets()), [](const auto& info) {
  std::string name = info.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
});

// Paper Fig. 15: a blend of simple shapes that self-intersects, and the same
// blend with repair, which is simple and differs from it.
// One shape of weight 1 is that shape to the bit, with repair or without,
// at every level: the reconstruction alone gives it up to rounding, and on
// a near-degenerate shape the repair then moved it (14% on a mixed-scale input).
TEST_P(Repair_corpus, UnitWeightsGiveEachShapeExactly) {
  const Numeric_hierarchy& h = corpus_hierarchy(GetParam());
  for (const bool repair : {false, true}) {
    Blender blender(h, Blender_options{repair});
    for (std::size_t s = 0; s < h.shape_count(); ++s) {
      std::vector<double> w(h.shape_count(), 0.0);
      w[s] = 2.5;  // normalised to 1
      const Polygon_2d shape(h.points(s).begin(), h.points(s).begin() + h.input_vertex_count());
      EXPECT_TRUE(same_bits(blender.blend(w), shape)) << "shape " << s << ", repair " << repair;
      EXPECT_FALSE(blender.repair_report().repaired);
      EXPECT_TRUE(same_bits(blender.blend(w, true), shape)) << "shape " << s << " with scaling";
      const int level = h.level_count() / 2;
      const Level_polygon coarse = blender.blend_level(Triangle_weights::uniform(h, w, false), level);
      for (std::size_t i = 0; i < coarse.ids.size(); ++i)
        EXPECT_EQ(coarse.points[i], h.points(s)[coarse.ids[i]]) << "level " << level << ", vertex " << coarse.ids[i];
    }
  }
}

TEST(Repair, SelfIntersectingBlendBecomesSimple) {
  const Numeric_hierarchy& h = corpus_hierarchy("jet-spider-n300", Removal_schedule::greedy);
  Blender plain(h), repaired(h, Blender_options{true});
  const std::vector<double> w = {0.5, 0.5};
  const Polygon_2d before = plain.blend(w);
  ASSERT_FALSE(check_simple(before).simple) << "the unrepaired blend is expected to self-intersect";
  const Polygon_2d after = repaired.blend(w);
  EXPECT_TRUE(check_simple(after).simple) << check_simple(after).reason;
  const Repair_report& r = repaired.repair_report();
  EXPECT_TRUE(r.repaired);
  EXPECT_GT(r.base_vertices_pulled + r.detail_vertices_pulled, 0u);
  EXPECT_FALSE(same_bits(before, after));
  double largest = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
    largest = std::max(largest, polyblend_test::distance(before[i], after[i]));
  EXPECT_GT(r.largest_move, 0.0);
  EXPECT_NEAR(r.largest_move, largest / bounding_box_diagonal(before), 1e-12);
  std::printf(
      "[ info     ] jet-spider at (0.5, 0.5): %zu base and %zu detail vertices pulled back, "
      "%zu drops deferred\n",
      r.base_vertices_pulled, r.detail_vertices_pulled, r.drops_deferred);
}

// The repair changes a frame only near the edges that met: on the repaired
// frames of a letters-M morph (placed as the paper places them, so that the
// plain and the repaired output share their frame), every vertex but those
// the report counts as left repaired is exactly where the plain blend put
// it, and those are few.
TEST(Repair, RepairedFramesKeepThePlainBlendAwayFromTheCrossings) {
  const Numeric_hierarchy& h = corpus_hierarchy("letters-M-5fonts-n120");
  Blender_options options;
  options.placement = Placement::paper;
  Blender plain(h, options);
  options.repair = true;
  Blender repaired(h, options);
  int frames = 0;
  for (std::size_t k = 0; k < 101; ++k) {
    const std::vector<double> w = morph_through_shapes(h.shape_count(), k, 101);
    const Polygon_2d before = plain.blend(w);
    if (check_simple(before).simple) continue;
    ++frames;
    const Polygon_2d after = repaired.blend(w);
    ASSERT_TRUE(check_simple(after).simple) << "frame " << k;
    std::size_t unchanged = 0;
    for (std::size_t i = 0; i < after.size(); ++i) unchanged += after[i].x == before[i].x && after[i].y == before[i].y;
    const std::size_t left = repaired.repair_report().vertices_left_repaired;
    EXPECT_GT(left, 0u) << "frame " << k;
    EXPECT_LE(left, after.size() / 10) << "frame " << k;
    EXPECT_GE(unchanged, after.size() - left) << "frame " << k;
  }
  EXPECT_GT(frames, 0) << "the morph is expected to need repair";
}

// Hundreds of random sets of 2 and 3 CGAL random polygons, each blended at
// several weights, with and without the size restriction: every repaired
// blend is simple. With it, some inserted vertices cannot be dropped at any
// level; the output is then pulled toward the heaviest shape, and the share
// of blends that needed it and how far are measured.
struct Random_blends {
  int blends = 0, repaired = 0, forced = 0;
  double worst_pull = 0, pull_sum = 0, pulled_share_sum = 0;
  // Distances of repaired outputs from the unrepaired blend, in RMS radii.
  double forced_distance_sum = 0, other_distance_sum = 0;
};

// The RMS distance between the points of a and b over the RMS radius of a.
double relative_distance(const Polygon_2d& a, const Polygon_2d& b) {
  Point_2d c{0, 0};
  for (const Point_2d& p : a) c.x += p.x / static_cast<double>(a.size()), c.y += p.y / static_cast<double>(a.size());
  double radius = 0, distance = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    radius += (a[i].x - c.x) * (a[i].x - c.x) + (a[i].y - c.y) * (a[i].y - c.y);
    distance += (a[i].x - b[i].x) * (a[i].x - b[i].x) + (a[i].y - b[i].y) * (a[i].y - b[i].y);
  }
  return std::sqrt(distance / radius);
}

Random_blends blend_random_sets(bool size_restriction) {
  Random_blends totals;
  CGAL::Random random(20261214);
  Compatible_hierarchy_options options;
  options.size_restriction = size_restriction;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t shapes = 2 + trial % 2, n = 8 + random.get_int(0, 40);
    const Numeric_hierarchy h =
        make_numeric_hierarchy(Hierarchy(polyblend_test::random_set<Epick>(shapes, n, random), options));
    Blender blender(h, Blender_options{true}), plain(h);
    for (int mix = 0; mix < 4; ++mix) {
      std::vector<double> w;
      for (std::size_t s = 0; s < shapes; ++s) w.push_back(random.get_double(0.05, 1.0));
      const Polygon_2d& out = blender.blend(w, mix % 2 == 1);
      const Simplicity_report report = check_simple(out);
      const Repair_report& r = blender.repair_report();
      EXPECT_TRUE(report.simple) << "trial " << trial << ", mix " << mix << ": " << report.reason << "; "
                                 << describe(r);
      EXPECT_TRUE(r.simple) << "trial " << trial << ", mix " << mix;
      ++totals.blends;
      totals.repaired += r.repaired;
      totals.forced += r.drops_forced > 0;
      totals.worst_pull = std::max(totals.worst_pull, r.pull_toward_heaviest_shape);
      totals.pull_sum += r.pull_toward_heaviest_shape;
      totals.pulled_share_sum +=
          static_cast<double>(r.vertices_pulled_toward_heaviest_shape) / static_cast<double>(out.size());
      if (r.repaired)
        (r.drops_forced ? totals.forced_distance_sum : totals.other_distance_sum) +=
            relative_distance(plain.blend(w, mix % 2 == 1), out);
    }
  }
  return totals;
}

TEST(Repair, RandomSetsBlendToSimplePolygons) {
  for (bool size_restriction : {false, true}) {
    const Random_blends b = blend_random_sets(size_restriction);
    std::printf(
        "[ info     ] size restriction %s: %d random blends, %d needed repair, %d forced drops; "
        "pull toward the heaviest shape: mean %.3g over those, worst %.3g, of %.0f%% of the vertices on "
        "average; distance from the unrepaired "
        "blend (RMS radii): mean %.3g with forced drops, %.3g without\n",
        size_restriction ? "on" : "off", b.blends, b.repaired, b.forced, b.forced ? b.pull_sum / b.forced : 0.0,
        b.worst_pull, b.forced ? 100 * b.pulled_share_sum / b.forced : 0.0,
        b.forced ? b.forced_distance_sum / b.forced : 0.0,
        b.repaired > b.forced ? b.other_distance_sum / (b.repaired - b.forced) : 0.0);
    EXPECT_GT(b.repaired, 0);
    // Without inserted vertices the last resort is never needed; with them
    // it is, and this test covers it.
    if (size_restriction)
      EXPECT_GT(b.forced, 0);
    else
      EXPECT_EQ(b.forced, 0);
  }
}

// A pair of random polygons whose hierarchy has a refinement vertex that no
// level of this blend can drop (tests/data/repair): the last resort pulls
// the output toward the heaviest shape, part of the way, and it is simple.
TEST(Repair, UndroppableRefinementVertexPullsTowardTheHeaviestShape) {
  const std::string dir = polyblend_test::data_dir() + "/repair/forced-drop/";
  const Numeric_hierarchy h =
      make_numeric_hierarchy(Hierarchy({polyblend_test::to_kernel<Epick>(read_poly(dir + "a.poly")),
                                        polyblend_test::to_kernel<Epick>(read_poly(dir + "b.poly"))},
                                       polyblend_test::greedy_schedule()));
  const std::vector<double> w = {0.79048283710144462, 0.11343992014881224};
  Blender plain(h), repaired(h, Blender_options{true});
  ASSERT_FALSE(check_simple(plain.blend(w)).simple);
  const Polygon_2d out = repaired.blend(w);
  const Repair_report& r = repaired.repair_report();
  EXPECT_GT(r.drops_forced, 0u);
  EXPECT_GT(r.pull_toward_heaviest_shape, 0);
  EXPECT_LT(r.pull_toward_heaviest_shape, 1);
  EXPECT_GT(r.vertices_pulled_toward_heaviest_shape, 0u);
  EXPECT_LT(r.vertices_pulled_toward_heaviest_shape, out.size()) << "the pull is local here";
  EXPECT_TRUE(r.simple);
  EXPECT_TRUE(check_simple(out).simple) << check_simple(out).reason;
  EXPECT_TRUE(same_bits(repaired.blend(w), out)) << "the same frame twice";
}

// A shape and its mirror image, corresponded vertex to vertex: halfway every
// triangle, the root included, is flat. The root takes the first shape's
// root triangle and the repaired blend is simple.
TEST(Repair, FlatRootTakesTheHeaviestShapesRoot) {
  const Polygon_2d shape = read_poly(polyblend_test::data_dir() + "/sets/paper-bird-donkey-n200/mdi-bird.poly");
  Polygon_2d mirrored;
  for (const Point_2d& p : shape) mirrored.push_back({p.x, -p.y});
  const Numeric_hierarchy h = make_numeric_hierarchy(
      Hierarchy({polyblend_test::to_kernel<Epick>(shape), polyblend_test::to_kernel<Epick>(mirrored)}));
  Blender plain(h), repaired(h, Blender_options{true});
  ASSERT_FALSE(check_simple(plain.blend({0.5, 0.5})).simple);
  const Polygon_2d& out = repaired.blend({0.5, 0.5});
  EXPECT_TRUE(repaired.repair_report().root_degenerate);
  EXPECT_TRUE(check_simple(out).simple) << check_simple(out).reason;
}

// Levels too: the blend of any level with repair is simple.
TEST(Repair, EveryLevelIsSimpleWithRepair) {
  const Numeric_hierarchy& h = corpus_hierarchy("jet-spider-n300");
  Blender blender(h, Blender_options{true});
  const Triangle_weights w = Triangle_weights::uniform(h, {0.5, 0.5});
  const int stride = std::max(1, h.level_count() / 8);
  for (int level = h.level_count(); level >= 0; level -= stride) {
    const Level_polygon p = blender.blend_level(w, level);
    EXPECT_TRUE(check_simple(p.points).simple) << "level " << level << ": " << check_simple(p.points).reason;
  }
}

}  // namespace

// The repair's ring counts its vertices through every change, a detail
// vertex taking over a deferred one's place included.
TEST(Repair, IndexedRingCountsItsVerticesThroughEveryChange) {
  using polyblend::internal::repair::Indexed_ring;
  // Ids 0-3 input, 4-5 inserted; a square with 4 and 5 on its edges.
  std::vector<double> state{0, 0, 4, 0, 4, 4, 0, 4, 2, 0, 4, 2};
  Indexed_ring ring(6, 4);
  ring.reset(state.data());
  ring.start(0, 1, 2);
  ring.insert_after(2, 3, {0, 4});
  ring.insert_after(0, 4, {2, 0});
  EXPECT_EQ(ring.size(), 5u);
  ring.take_over(0, 5);  // 5 replaces 4, at its place
  EXPECT_EQ(ring.size(), 5u);
  EXPECT_EQ(ring.vertices(), (std::vector<Vertex_id>{0, 5, 1, 2, 3}));
  EXPECT_EQ(ring.at(5), (Point_2d{2, 0}));
  EXPECT_FALSE(ring.alive(4));
  ring.unlink(5);
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_EQ(ring.vertices(), (std::vector<Vertex_id>{0, 1, 2, 3}));
  EXPECT_FALSE(ring.edge_meets(0));
}
