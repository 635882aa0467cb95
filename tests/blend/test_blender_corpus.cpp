// Blends of hierarchies made by the construction: the corpus sets, an
// articulated arm, a corpus shape under rigid motion.
#include "test_geometry.h"
#include "test_support.h"

#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/check_simple.h>
#include <polyblend/base/numbers.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/svg_document.h>
#include <polyblend/io/wkt.h>
#include "blend/Blender_engine.h"  // private: the testing hook allow_wide_lanes

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace polyblend;
using polyblend_test::Epick;
using namespace polyblend_test;

using Hierarchy = Compatible_hierarchy_2<Compatible_hierarchy_traits_2<Epick>>;

std::vector<Epick::Point_2> to_points(const Polygon_2d& polygon) { return polyblend_test::to_kernel<Epick>(polygon); }

Numeric_hierarchy numeric_hierarchy(const std::vector<Polygon_2d>& shapes,
                                    const Compatible_hierarchy_options& options = {}) {
  std::vector<std::vector<Epick::Point_2>> points;
  for (const Polygon_2d& shape : shapes) points.push_back(to_points(shape));
  return make_numeric_hierarchy(Hierarchy(points, options));
}

// The hierarchy of a corpus set, built once per test program.
const Numeric_hierarchy& corpus_hierarchy(const std::string& set) {
  static std::map<std::string, std::unique_ptr<Numeric_hierarchy>> cache;
  std::unique_ptr<Numeric_hierarchy>& h = cache[set];
  if (!h)
    h = std::make_unique<Numeric_hierarchy>(make_numeric_hierarchy(Hierarchy(polyblend_test::load_set<Epick>(set))));
  return *h;
}

// A lower bound of the diameter (the larger side of the bounding box), so
// that tolerances relative to it are no looser than relative to the diameter.
double extent(const Polygon_2d& polygon) {
  double x0 = polygon[0].x, x1 = x0, y0 = polygon[0].y, y1 = y0;
  for (const Point_2d& p : polygon) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return std::max(x1 - x0, y1 - y0);
}

Polygon_2d input_points(const Numeric_hierarchy& h, std::size_t s) {
  const Polygon_2d& p = h.points(s);
  return Polygon_2d(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(h.input_vertex_count()));
}

// ---- the articulated arm ------------------------------------------------------

// An arm of width 1: the upper arm [0, 10] x [-0.5, 0.5] and the forearm
// [10, 20] x [-0.5, 0.5], sampled every 0.5 (82 vertices, CCW). The elbow
// turns about its inner corner, the pivot (10, 0.5); the outer elbow corner
// turns by half the angle, as a joint's skin would. Indices: 20 outer elbow,
// 41 the hand's top corner, 61 the pivot, 81 the shoulder's top corner.
constexpr std::size_t hand_top = 41, pivot_index = 61, shoulder_top = 81;

Polygon_2d arm(double elbow_angle) {
  const Point_2d pivot{10, 0.5};
  Polygon_2d out;
  for (int i = 0; i <= 20; ++i) out.push_back({0.5 * i, -0.5});
  out.back() = rotated(out.back(), pivot, elbow_angle / 2);
  for (int i = 1; i <= 20; ++i) out.push_back(rotated({10 + 0.5 * i, -0.5}, pivot, elbow_angle));
  for (int i = 20; i >= 1; --i) out.push_back(rotated({10 + 0.5 * i, 0.5}, pivot, elbow_angle));
  out.push_back(pivot);
  for (int i = 19; i >= 0; --i) out.push_back({0.5 * i, 0.5});
  return out;
}

// On the greedy schedule's hierarchy both triangle blends keep the forearm
// and bend it halfway; the linear blend shortens it. The frame blend
// averages the apex coordinates, so a leg that turns against its base
// shortens by the cosine of half the turn: on this arm the forearm comes out
// 1.0% short (9.900 of 10), the paper's blend keeps it to 0.2%. The rounds
// schedule makes large triangles across the elbow, whose blend shortens the
// forearm by 4.1% (frame) and 2.7% (paper), with the same bend
// (doc/blending.md).
TEST(ArticulatedMotion, ForearmKeepsItsLengthAndBendsHalfway) {
  const double bend = 150 * pi / 180;
  const Polygon_2d straight = arm(0), bent = arm(bend);
  ASSERT_EQ(straight.size(), 82u);
  const auto forearm = [](const Polygon_2d& p) { return distance(p[hand_top], p[pivot_index]); };
  const auto elbow_angle = [](const Polygon_2d& p) {
    const Point_2d upper{p[pivot_index].x - p[shoulder_top].x, p[pivot_index].y - p[shoulder_top].y};
    const Point_2d fore{p[hand_top].x - p[pivot_index].x, p[hand_top].y - p[pivot_index].y};
    return std::atan2(upper.x * fore.y - upper.y * fore.x, upper.x * fore.x + upper.y * fore.y);
  };
  struct Case {
    Removal_schedule schedule;
    Triangle_blend blend;
    double tolerance;
  };
  const Case cases[] = {{Removal_schedule::greedy, Triangle_blend::frame, 0.101},
                        {Removal_schedule::greedy, Triangle_blend::paper, 0.1},
                        {Removal_schedule::rounds, Triangle_blend::frame, 0.42},
                        {Removal_schedule::rounds, Triangle_blend::paper, 0.28}};
  for (const Case& c : cases) {
    Compatible_hierarchy_options construction;
    construction.schedule = c.schedule;
    const Numeric_hierarchy h = numeric_hierarchy({straight, bent}, construction);
    Blender_options options;
    options.triangle_blend = c.blend;
    const Polygon_2d hierarchical = blend(h, {0.5, 0.5}, false, options);
    const Polygon_2d linear = linear_blend(h, {0.5, 0.5});
    std::printf(
        "[ info     ] arm at t = 0.5, %s schedule, %s blend: forearm %.3f (hierarchical), %.3f (linear), of "
        "10; bend %.1f degrees (hierarchical)\n",
        c.schedule == Removal_schedule::greedy ? "greedy" : "rounds",
        c.blend == Triangle_blend::frame ? "frame" : "paper", forearm(hierarchical), forearm(linear),
        elbow_angle(hierarchical) * 180 / pi);
    EXPECT_NEAR(forearm(hierarchical), 10.0, c.tolerance);
    EXPECT_NEAR(elbow_angle(hierarchical), bend / 2, 5 * pi / 180);
    EXPECT_LT(forearm(linear), 9.0);
  }
}

// ---- rigid motion of a corpus shape ------------------------------------------------

TEST(CorpusRigidMotion, RotatedCopiesBlendToTheIntermediateRotation) {
  const Polygon_2d shape = read_poly(polyblend_test::data_dir() + "/sets/paper-bird-donkey-n200/mdi-bird.poly");
  const double tolerance = 1e-9 * extent(shape);
  for (int degrees : {10, 60, 90, 135, 170}) {
    const double angle = degrees * pi / 180;
    Polygon_2d moved;
    for (const Point_2d& p : shape) {
      const Point_2d r = rotated(p, {0, 0}, angle);
      moved.push_back({r.x + 250, r.y - 40});
    }
    const Numeric_hierarchy h = numeric_hierarchy({shape, moved});
    Blender blender(h);
    for (double t : {0.25, 0.5, 0.75}) {
      Polygon_2d expected;
      for (const Point_2d& p : shape) expected.push_back(rotated(p, {0, 0}, t * angle));
      EXPECT_LE(distance_up_to_translation(blender.blend({1 - t, t}), expected), tolerance)
          << degrees << " degrees, t = " << t;
    }
    if (degrees == 90)
      std::printf("[ info     ] bird rotated by 90 degrees, t = 0.5: linear blend keeps %.1f%% of the area\n",
                  100 * signed_area(linear_blend(h, {0.5, 0.5})) / signed_area(shape));
    EXPECT_LT(signed_area(linear_blend(h, {0.5, 0.5})), 0.995 * signed_area(shape));
  }
}

// ---- the orientation of the blend ---------------------------------------------------

// An upright heart and an upright star blend into an upright shape. With the
// paper's placement the root triangle's base edge alone turns the whole
// blend; the default placement keeps it to the inputs' orientation.
TEST(BlendOrientation, HeartAndStarBlendUpright) {
  const std::string shapes = std::string(POLYBLEND_TEST_DATA_DIR) + "/../../examples/shapes/";
  const std::vector<Polygon_2d> outlines =
      corresponding_outlines({read_svg_file(shapes + "heart.svg"), read_wkt_polygon(shapes + "star.wkt")}, 120);
  const Numeric_hierarchy h = numeric_hierarchy(outlines);
  Blender_options paper;
  paper.placement = Placement::paper;
  paper.triangle_blend = Triangle_blend::paper;
  for (double t : {0.25, 0.5, 0.75}) {
    const std::vector<double> w = {1 - t, t};
    const Polygon_2d linear = linear_blend(h, w);
    const double turned = std::abs(rigid_fit(blend(h, w), linear).angle()) * 180 / pi;
    const double turned_paper = std::abs(rigid_fit(blend(h, w, false, paper), linear).angle()) * 180 / pi;
    std::printf("[ info     ] heart and star at t = %.2f: turned %.2f degrees from the linear blend (paper: %.2f)\n", t,
                turned, turned_paper);
    EXPECT_LE(turned, 2.0) << "t = " << t;
  }
}

// The default blend keeps the area where the paper's swells it: over a morph
// through each small corpus set, the mean area drift from the weighted mean
// of the input areas.
TEST(BlendArea, DefaultBlendKeepsTheAreaOfTheSmallCorpusSets) {
  Blender_options paper;
  paper.triangle_blend = Triangle_blend::paper;
  for (const std::string& set : polyblend_test::corpus_sets()) {
    const Numeric_hierarchy& h = corpus_hierarchy(set);
    if (h.input_vertex_count() > 500) continue;
    std::vector<double> areas;
    for (std::size_t s = 0; s < h.shape_count(); ++s) areas.push_back(signed_area(input_points(h, s)));
    Blender frame(h), edge_lengths(h, paper);
    double drift = 0, drift_paper = 0;
    constexpr std::size_t frames = 21;
    for (std::size_t k = 0; k < frames; ++k) {
      const std::vector<double> w = morph_through_shapes(h.shape_count(), k, frames);
      double mean = 0;
      for (std::size_t s = 0; s < w.size(); ++s) mean += w[s] * areas[s];
      drift += std::abs(signed_area(frame.blend(w)) / mean - 1) / frames;
      drift_paper += std::abs(signed_area(edge_lengths.blend(w)) / mean - 1) / frames;
    }
    std::printf("[ info     ] %s: mean area drift %.2f%% (paper's blend %.2f%%)\n", set.c_str(), 100 * drift,
                100 * drift_paper);
    EXPECT_LE(drift, 0.03) << set;
    EXPECT_LT(drift, drift_paper) << set;
  }
}

// Where the processor has AVX2 the frame turns four slots at a time; the
// blends are those of two at a time, bit for bit, with both triangle blends
// and with repair, on every small corpus set.
TEST(WideLanes, BlendTheSameBitsAsTwoAtATime) {
  if (!internal::wide_lanes()) GTEST_SKIP() << "the frame turns two slots at a time here (no AVX2)";
  Blender_options paper, repair;
  paper.triangle_blend = Triangle_blend::paper;
  repair.repair = true;
  std::size_t compared = 0;
  for (const std::string& set : polyblend_test::corpus_sets()) {
    const Numeric_hierarchy& h = corpus_hierarchy(set);
    if (h.input_vertex_count() > 500) continue;
    for (const Blender_options& options : {Blender_options(), paper, repair}) {
      Blender wide(h, options);
      internal::allow_wide_lanes(false);
      Blender pairs(h, options);
      internal::allow_wide_lanes(true);
      constexpr std::size_t frames = 7;
      for (std::size_t k = 0; k < frames; ++k, ++compared) {
        const std::vector<double> w = morph_through_shapes(h.shape_count(), k, frames);
        ASSERT_EQ(wide.blend(w, k % 2 == 1), pairs.blend(w, k % 2 == 1)) << set << ", frame " << k;
      }
    }
  }
  EXPECT_GT(compared, 100u);
}

// On glyphs of one letter in several fonts, the default blends within 2% of
// the linear blend, closer than the greedy schedule, and the flat-first
// order closer still: the mean distance of the vertices from the linear
// blend's, after the best rigid alignment, over a morph through the fonts,
// in units of the bounding-box diagonal.
TEST(BlendDeviation, GlyphsBlendCloseToLinear) {
  Compatible_hierarchy_options flat_first;
  flat_first.removal_order = Removal_order::flat_first;
  const Compatible_hierarchy_options variants[] = {{}, flat_first, polyblend_test::greedy_schedule()};
  for (const std::string set : {"digits-2-4fonts-n150", "letters-M-5fonts-n120", "letters-S-4fonts-n150"}) {
    const auto shapes = polyblend_test::load_set<Epick>(set);
    double deviation[3] = {0, 0, 0};
    for (int v = 0; v < 3; ++v) {
      const Numeric_hierarchy h = make_numeric_hierarchy(Hierarchy(shapes, variants[v]));
      Blender blender(h);
      constexpr std::size_t frames = 21;
      for (std::size_t k = 0; k < frames; ++k) {
        const std::vector<double> w = morph_through_shapes(h.shape_count(), k, frames);
        const Polygon_2d linear = linear_blend(h, w), out = blender.blend(w);
        const Rigid_motion m = rigid_fit(out, linear);
        double sum = 0;
        for (std::size_t i = 0; i < out.size(); ++i) sum += distance(m(out[i]), linear[i]);
        deviation[v] += sum / static_cast<double>(out.size()) / bounding_box_diagonal(linear) / frames;
      }
    }
    std::printf("[ info     ] %s: mean deviation from linear %.2f%% (default), %.2f%% (flat first), %.2f%% (greedy)\n",
                set.c_str(), 100 * deviation[0], 100 * deviation[1], 100 * deviation[2]);
    EXPECT_LE(deviation[0], 0.02) << set;
    EXPECT_LT(deviation[0], deviation[2]) << set;
    EXPECT_LT(deviation[1], deviation[0]) << set;
  }
}

// ---- every corpus set ----------------------------------------------------------------

class Corpus_set : public ::testing::TestWithParam<std::string> {};

TEST_P(Corpus_set, UnitWeightsReproduceEveryMember) {
  const Numeric_hierarchy& h = corpus_hierarchy(GetParam());
  Blender blender(h);
  for (std::size_t s = 0; s < h.shape_count(); ++s) {
    std::vector<double> w(h.shape_count(), 0.0);
    w[s] = 1;
    const Polygon_2d expected = input_points(h, s);
    EXPECT_LE(max_distance(blender.blend(w), expected), 1e-9 * extent(expected)) << "member " << s;
  }
}

TEST_P(Corpus_set, TenWeightMixesGiveFiniteOutput) {
  const Numeric_hierarchy& h = corpus_hierarchy(GetParam());
  const std::size_t n = h.shape_count();
  Blender blender(h);
  // The share of simple outputs is measured (exactly, on the doubles), not
  // asserted: without repair the method promises no simplicity.
  auto simple = [](const Polygon_2d& p) {
    const auto points = polyblend_test::to_kernel<polyblend_test::Epick>(p);
    return CGAL::is_simple_2(points.begin(), points.end(), polyblend_test::Epick());
  };
  int simple_hierarchical = 0, simple_linear = 0;
  for (int mix = 0; mix < 10; ++mix) {
    // Mixes from one dominant shape to even weights, with and without scaling.
    std::vector<double> w(n);
    for (std::size_t s = 0; s < n; ++s) w[s] = 1.0 + ((mix + 3 * s) % 7) * (mix % 4);
    const Polygon_2d& out = blender.blend(w, mix % 2 == 1);
    ASSERT_EQ(out.size(), h.input_vertex_count());
    EXPECT_TRUE(
        std::all_of(out.begin(), out.end(), [](const Point_2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }))
        << "mix " << mix;
    simple_hierarchical += simple(out);
    simple_linear += simple(linear_blend(h, w));
  }
  std::printf("[ info     ] %s: simple outputs of 10 mixes: hierarchical %d, linear %d\n", GetParam().c_str(),
              simple_hierarchical, simple_linear);
}

INSTANTIATE_TEST_SUITE_P(Sets, Corpus_set, ::testing::ValuesIn(polyblend_test::corpus_sets()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace

// ---- relaxation ---------------------------------------------------------------------

namespace {

Blender_options relaxed(int steps = 10) {
  Blender_options options;
  options.relaxation_steps = steps;
  return options;
}

}  // namespace

// A rigid motion of the inputs is still reproduced exactly: every blended
// triangle is then the shape's own, so the relaxation has nothing to move.
TEST(Relaxation, RotatedCopiesStillBlendToTheIntermediateRotation) {
  const Polygon_2d shape = read_poly(polyblend_test::data_dir() + "/sets/paper-bird-donkey-n200/mdi-bird.poly");
  for (int degrees : {60, 170}) {
    const double angle = degrees * pi / 180;
    Polygon_2d moved;
    for (const Point_2d& p : shape) {
      const Point_2d r = rotated(p, {0, 0}, angle);
      moved.push_back({r.x + 250, r.y - 40});
    }
    Blender blender(numeric_hierarchy({shape, moved}), relaxed());
    for (double t : {0.25, 0.5}) {
      Polygon_2d expected;
      for (const Point_2d& p : shape) expected.push_back(rotated(p, {0, 0}, t * angle));
      EXPECT_LE(distance_up_to_translation(blender.blend({1 - t, t}), expected), 1e-9 * extent(shape))
          << degrees << " degrees, t = " << t;
    }
  }
}

// Over a morph through each small corpus set, the relaxed blend is simple in
// at least as many frames as the reconstruction, turns less (the absolute
// turning over the inputs' weighted mean), keeps the area within 3%, and
// gives each shape exactly at its own weight.
TEST(Relaxation, MoreFramesSimpleAndSmootherOnTheSmallCorpusSets) {
  for (const std::string& set : polyblend_test::corpus_sets()) {
    const Numeric_hierarchy& h = corpus_hierarchy(set);
    if (h.input_vertex_count() > 500) continue;
    std::vector<double> areas, turning;
    for (std::size_t s = 0; s < h.shape_count(); ++s) {
      areas.push_back(signed_area(input_points(h, s)));
      turning.push_back(absolute_turning(input_points(h, s)));
    }
    Blender plain(h), relaxing(h, relaxed());
    int simple[2] = {0, 0};
    double wiggle[2] = {0, 0}, drift = 0;
    constexpr std::size_t frames = 21;
    for (std::size_t k = 0; k < frames; ++k) {
      const std::vector<double> w = morph_through_shapes(h.shape_count(), k, frames);
      double area = 0, turn = 0;
      for (std::size_t s = 0; s < w.size(); ++s) area += w[s] * areas[s], turn += w[s] * turning[s];
      const Polygon_2d outputs[2] = {plain.blend(w), relaxing.blend(w)};
      for (int r = 0; r < 2; ++r) {
        simple[r] += check_simple(outputs[r]).simple;
        wiggle[r] += absolute_turning(outputs[r]) / turn / frames;
      }
      drift += std::abs(signed_area(outputs[1]) / area - 1) / frames;
      if (k == 0) EXPECT_EQ(outputs[1], input_points(h, 0)) << set;
    }
    std::printf(
        "[ info     ] %s: %d / %d frames simple relaxed (%d unrelaxed), wiggle %.3f (%.3f), area drift %.2f%%\n",
        set.c_str(), simple[1], static_cast<int>(frames), simple[0], wiggle[1], wiggle[0], 100 * drift);
    EXPECT_GE(simple[1], simple[0]) << set;
    EXPECT_LT(wiggle[1], wiggle[0]) << set;
    EXPECT_LE(drift, 0.03) << set;
  }
}

// The same frame twice gives the same bits, and a negative step count is refused.
TEST(Relaxation, IsReproducibleAndRefusesNegativeSteps) {
  const Numeric_hierarchy& h = corpus_hierarchy("paper-shark-kettle-airplane-n300");
  Blender a(h, relaxed()), b(h, relaxed());
  const std::vector<double> w = {0.2, 0.5, 0.3};
  const Polygon_2d first = a.blend(w);
  a.blend({0.6, 0.2, 0.2});
  EXPECT_EQ(a.blend(w), first);
  EXPECT_EQ(b.blend(w), first);
  EXPECT_NE(first, Blender(h).blend(w));
  EXPECT_THROW(Blender(h, relaxed(-1)), Invalid_input);
}
