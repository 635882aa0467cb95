// corresponding_outlines: n vertices, simple and counterclockwise outputs on
// the whole corpus, starts aligned by the turning-function shift, anchors on
// common indices, and mended corner cuts.
#include "test_geometry.h"
#include "test_support.h"

#include <polyblend/base/numbers.h>
#include <polyblend/correspondence/resample.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace polyblend;
using namespace polyblend_test;

namespace {

std::vector<Polygon_2d> load_outlines(const std::string& set) {
  std::vector<Polygon_2d> out;
  for (const std::string& file : set_files(set)) out.push_back(read_poly(file));
  return out;
}

// An independent opinion: CGAL's own simplicity test and orientation.
bool simple_and_counterclockwise(const Polygon_2d& polygon) {
  const std::vector<Epick::Point_2> p = to_kernel<Epick>(polygon);
  return CGAL::is_simple_2(p.begin(), p.end(), Epick()) &&
         CGAL::orientation_2(p.begin(), p.end(), Epick()) == CGAL::COUNTERCLOCKWISE;
}

// Rotated by 0.7 radians, scaled by 1.5 and moved.
Point_2d moved(const Point_2d& p) {
  const Point_2d q = rotated(p, {0, 0}, 0.7);
  return {1.5 * q.x + 300, 1.5 * q.y - 20};
}

Polygon_2d moved(const Polygon_2d& polygon) {
  Polygon_2d out;
  for (const Point_2d& p : polygon) out.push_back(moved(p));
  return out;
}

// The same vertices, starting at vertex `start`.
Polygon_2d restarted(const Polygon_2d& polygon, std::size_t start) {
  Polygon_2d out(polygon.begin() + start, polygon.end());
  out.insert(out.end(), polygon.begin(), polygon.begin() + start);
  return out;
}

// The same polygon, walked the other way from vertex 0; input vertex i is
// vertex (m - i) mod m of the result.
Polygon_2d reversed(const Polygon_2d& polygon) {
  Polygon_2d out{polygon.front()};
  out.insert(out.end(), polygon.rbegin(), polygon.rend() - 1);
  return out;
}

std::vector<std::size_t> reversed_indices(const std::vector<std::size_t>& anchors, std::size_t m) {
  std::vector<std::size_t> out;
  for (std::size_t a : anchors) out.push_back((m - a) % m);
  return out;
}

// The index of an exact copy of `p` among the vertices, or npos.
std::size_t index_of(const Polygon_2d& polygon, const Point_2d& p) {
  const auto it = std::find(polygon.begin(), polygon.end(), p);
  return it == polygon.end() ? Invalid_input::npos : static_cast<std::size_t>(it - polygon.begin());
}

double distance_to_outline(const Point_2d& p, const Polygon_2d& outline) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Point_2d &a = outline[i], &b = outline[(i + 1) % outline.size()];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    nearest = std::min(nearest, distance(p, {a.x + t * dx, a.y + t * dy}));
  }
  return nearest;
}

Invalid_input refusal(const std::vector<Polygon_2d>& outlines, std::size_t n,
                      const Correspondence_options& options = {}) {
  try {
    corresponding_outlines(outlines, n, options);
  } catch (const Invalid_input& e) {
    return e;
  }
  return Invalid_input(Invalid_input::npos, Invalid_input::npos, "accepted");
}

const Polygon_2d square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};

}  // namespace

TEST(Corresponding_outlines, ExactlyNSimpleCounterclockwiseVerticesOnTheCorpus) {
  // n = N / 4 and 50 include the uneven resamplings of the corpus that cut
  // corners into crossings (a coastline of the geo sets) and need mending.
  for (const std::string& set : corpus_sets()) {
    const std::vector<Polygon_2d> outlines = load_outlines(set);
    const std::size_t size = outlines[0].size();
    for (const std::size_t n : {size, size / 4, std::size_t{50}}) {
      const std::vector<Polygon_2d> out = corresponding_outlines(outlines, n);
      ASSERT_EQ(out.size(), outlines.size());
      for (std::size_t s = 0; s < out.size(); ++s) {
        EXPECT_EQ(out[s].size(), n) << set << " shape " << s;
        EXPECT_TRUE(simple_and_counterclockwise(out[s])) << set << " shape " << s << " n " << n;
      }
    }
  }
}

TEST(Corresponding_outlines, AlignsARotatedRestartedCopyWithTheKnownShift) {
  const Polygon_2d bird = load_outlines("paper-bird-donkey-n200")[0];
  const std::size_t m = bird.size();
  // copy[i] is bird[i + 37] moved: bird's vertex 0 is the copy's vertex m - 37,
  // which the optimal shift must find (P's start moves forward to match Q's).
  const Polygon_2d copy = restarted(moved(bird), 37);
  Correspondence_options turning;
  turning.align_in_place = false;
  for (const std::size_t n : {m, std::size_t{64}}) {
    const std::vector<Polygon_2d> out = corresponding_outlines({bird, copy}, n, turning);
    EXPECT_LT(distance(out[1][0], copy[m - 37]), 1e-9);
    EXPECT_LT(max_distance(out[1], moved(out[0])), 1e-9) << "n " << n;
  }
  // The copy given clockwise is walked backwards, and aligned all the same.
  const std::vector<Polygon_2d> out = corresponding_outlines({bird, reversed(copy)}, m, turning);
  EXPECT_LT(max_distance(out[1], moved(out[0])), 1e-9);
}

TEST(Corresponding_outlines, AlignsACopyRestartedBetweenVertices) {
  const Polygon_2d bird = load_outlines("paper-bird-donkey-n200")[0];
  // Start the copy a third of the way along edge 120: a new vertex there.
  const Point_2d &a = bird[120], &b = bird[121];
  Polygon_2d copy{{a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3}};
  for (std::size_t i = 121; i < 120 + bird.size() + 1; ++i) copy.push_back(bird[i % bird.size()]);
  Correspondence_options turning;
  turning.align_in_place = false;
  const std::vector<Polygon_2d> out = corresponding_outlines({bird, moved(copy)}, 150, turning);
  EXPECT_LT(max_distance(out[1], moved(out[0])), 1e-9);
}

// In place, the start is the one whose samples lie closest to the first
// outline's: a copy restarted at a vertex and moved a little is matched to
// within a spacing of the 512 trial starts, and an upright bird and donkey
// are matched head to head, where the turning function turns the donkey
// round and their linear blend collapses.
TEST(Corresponding_outlines, AlignsInPlaceWhereTheShapesAre) {
  const std::vector<Polygon_2d> pair = load_outlines("paper-bird-donkey-n200");
  const Polygon_2d& bird = pair[0];
  Polygon_2d copy = restarted(bird, 37);
  for (Point_2d& p : copy) p = {p.x + 3, p.y - 2};
  double perimeter = 0;
  for (std::size_t i = 0; i < bird.size(); ++i) perimeter += distance(bird[i], bird[(i + 1) % bird.size()]);
  const std::vector<Polygon_2d> out = corresponding_outlines({bird, copy}, 100);
  EXPECT_LT(distance(out[1][0], {out[0][0].x + 3, out[0][0].y - 2}), perimeter / 512);
  const auto kept_area = [](const std::vector<Polygon_2d>& o) {
    Polygon_2d mid;
    for (std::size_t i = 0; i < o[0].size(); ++i)
      mid.push_back({0.5 * (o[0][i].x + o[1][i].x), 0.5 * (o[0][i].y + o[1][i].y)});
    return signed_area(mid) / (0.5 * (signed_area(o[0]) + signed_area(o[1])));
  };
  Correspondence_options turning;
  turning.align_in_place = false;
  const double in_place = kept_area(corresponding_outlines(pair, 200));
  const double by_turning = kept_area(corresponding_outlines(pair, 200, turning));
  std::printf(
      "[ info     ] bird and donkey, linear blend at 0.5: %.0f%% of the mean area aligned in place, %.0f%% by "
      "the turning function\n",
      100 * in_place, 100 * by_turning);
  EXPECT_GT(in_place, 0.75);
}

TEST(Corresponding_outlines, AlignsLargeOutlinesThroughResampledCopies) {
  // 2000 vertices, more than alignment_samples: the shift is found on
  // 512-point copies, which sample the wiggles of a coastline differently, so
  // the start is right to a few of their spacings; on the whole outlines, exactly.
  const Polygon_2d italy = load_outlines("geo-italy-greece-japan-n2000")[1];
  const Polygon_2d copy = restarted(moved(italy), 1234);
  Correspondence_options turning;
  turning.align_in_place = false;
  const std::vector<Polygon_2d> out = corresponding_outlines({italy, copy}, 500, turning);
  double perimeter = 0;
  for (std::size_t i = 0; i < copy.size(); ++i) perimeter += distance(copy[i], copy[(i + 1) % copy.size()]);
  EXPECT_LT(distance(out[1][0], moved(out[0][0])), 8 * perimeter / 512);
  Correspondence_options whole = turning;
  whole.alignment_samples = 2000;
  EXPECT_LT(max_distance(corresponding_outlines({italy, copy}, 500, whole)[1], moved(out[0])), 1e-9);
}

TEST(Corresponding_outlines, KeepsTheStartsWhenAsked) {
  const Polygon_2d bird = load_outlines("paper-bird-donkey-n200")[0];
  const Polygon_2d copy = restarted(moved(bird), 37);
  Correspondence_options options;
  options.align_starts = false;
  const std::vector<Polygon_2d> out = corresponding_outlines({bird, copy}, 100, options);
  EXPECT_EQ(out[0][0], bird[0]);
  EXPECT_EQ(out[1][0], copy[0]);
}

TEST(Corresponding_outlines, AnchorsLandOnOneIndex) {
  const std::vector<Polygon_2d> outlines = load_outlines("paper-dog-duck-turkey-n250");
  const std::vector<std::size_t> anchors{0, 40, 100, 170, 220};
  Correspondence_options options;
  options.anchors.assign(outlines.size(), anchors);
  const std::size_t n = 120;
  const std::vector<Polygon_2d> out = corresponding_outlines(outlines, n, options);
  for (std::size_t k = 0; k < anchors.size(); ++k) {
    const std::size_t index = index_of(out[0], outlines[0][anchors[k]]);
    ASSERT_NE(index, Invalid_input::npos) << "anchor " << k << " is an output vertex";
    // The corpus is evenly spaced, so the share of anchor k is about k / 250.
    EXPECT_NEAR(static_cast<double>(index), static_cast<double>(n * anchors[k]) / 250, 0.02 * n);
    if (k == 0) {
      EXPECT_EQ(index, 0u);
    }
    for (std::size_t s = 1; s < outlines.size(); ++s) EXPECT_EQ(index_of(out[s], outlines[s][anchors[k]]), index);
  }
  for (const Polygon_2d& p : out) EXPECT_TRUE(simple_and_counterclockwise(p));
}

TEST(Corresponding_outlines, AnchorsOfClockwiseOutlines) {
  const std::vector<Polygon_2d> outlines = load_outlines("paper-dog-duck-turkey-n250");
  const std::vector<std::size_t> anchors{10, 80, 150, 200};
  Correspondence_options options;
  options.anchors.assign(outlines.size(), anchors);
  const std::vector<Polygon_2d> expected = corresponding_outlines(outlines, 100, options);
  // One outline clockwise, its anchors the same vertices: they now run
  // against its own order but the same way round once it is counterclockwise.
  std::vector<Polygon_2d> mixed = outlines;
  mixed[1] = reversed(outlines[1]);
  Correspondence_options mixed_options = options;
  mixed_options.anchors[1] = reversed_indices(anchors, outlines[1].size());
  EXPECT_EQ(corresponding_outlines(mixed, 100, mixed_options), expected);
  // All clockwise, anchors increasing in their own order (the natural way to
  // list them): they go round clockwise, the same way for all.
  std::vector<Polygon_2d> clockwise;
  for (const Polygon_2d& p : outlines) clockwise.push_back(reversed(p));
  const std::vector<Polygon_2d> out = corresponding_outlines(clockwise, 100, options);
  for (std::size_t k = 0; k < anchors.size(); ++k) {
    const std::size_t index = index_of(out[0], clockwise[0][anchors[k]]);
    ASSERT_NE(index, Invalid_input::npos);
    for (std::size_t s = 1; s < out.size(); ++s) EXPECT_EQ(index_of(out[s], clockwise[s][anchors[k]]), index);
  }
}

TEST(Corresponding_outlines, OneAnchorIsTheStart) {
  const Polygon_2d bird = load_outlines("paper-bird-donkey-n200")[0];
  Correspondence_options options;
  options.anchors = {{5}, {0}};
  const std::vector<Polygon_2d> out = corresponding_outlines({bird, restarted(bird, 5)}, 80, options);
  EXPECT_EQ(out[0][0], bird[5]);
  EXPECT_LT(max_distance(out[0], out[1]), 1e-9);
}

TEST(Corresponding_outlines, MendsCornerCutsWithOriginalVertices) {
  // Random polygons resampled to fewer vertices than they have: the even
  // resampling often crosses itself; mended, the outputs are simple and lie
  // on the outline, and the rest are refused naming the shape.
  CGAL::Random random(11);
  int crossing = 0, mended = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Polygon_2d p;
    for (const Epick::Point_2& q : random_polygon<Epick>(40, random)) p.push_back({q.x(), q.y()});
    const std::vector<Epick::Point_2> plain = to_kernel<Epick>(resample_by_arc_length(p, 20));
    if (CGAL::is_simple_2(plain.begin(), plain.end(), Epick())) continue;
    ++crossing;
    try {
      const Polygon_2d out = corresponding_outlines({square, p}, 20)[1];
      ++mended;
      EXPECT_EQ(out.size(), 20u);
      EXPECT_TRUE(simple_and_counterclockwise(out));
      for (const Point_2d& q : out) EXPECT_LT(distance_to_outline(q, p), 1e-9);
    } catch (const Invalid_input& e) {
      EXPECT_EQ(e.shape(), 1u);
      EXPECT_NE(e.reason().find("more vertices are needed"), std::string::npos) << e.what();
    }
  }
  EXPECT_GE(crossing, 20);
  EXPECT_GE(mended, crossing * 9 / 10);
}

TEST(Corresponding_outlines_errors, OutlineNotSimple) {
  const Invalid_input e = refusal({square, {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}, 10);
  EXPECT_EQ(e.shape(), 1u);
  EXPECT_EQ(e.reason(), "the outline is not a simple polygon: edge 0 (0-1) and edge 2 (2-3) meet");
}

TEST(Corresponding_outlines_errors, TooFewVertices) {
  EXPECT_EQ(std::string(refusal({square}, 2).what()), "n must be at least 3, not 2");
  Correspondence_options options;
  options.alignment_samples = 2;
  EXPECT_EQ(std::string(refusal({square}, 4, options).what()), "alignment_samples must be at least 3");
}

TEST(Corresponding_outlines_errors, AnchorListsPerOutline) {
  Correspondence_options options;
  options.anchors = {{0, 2}};
  EXPECT_EQ(std::string(refusal({square, square}, 8, options).what()),
            "one anchor list per outline is needed, there are 1 for 2 outlines");
  options.anchors = {{0, 2}, {0}};
  const Invalid_input e = refusal({square, square}, 8, options);
  EXPECT_EQ(e.shape(), 1u);
  EXPECT_EQ(e.reason(), "1 anchors, shape 0 has 2");
  options.anchors = {{}, {}};
  EXPECT_EQ(std::string(refusal({square, square}, 8, options).what()), "shape 0: the anchor list is empty");
  options.anchors = {{0, 1, 2, 3}};
  EXPECT_EQ(std::string(refusal({square}, 3, options).what()), "4 anchors do not fit in 3 vertices");
}

TEST(Corresponding_outlines_errors, AnchorNotAVertex) {
  Correspondence_options options;
  options.anchors = {{0, 2}, {0, 4}};
  EXPECT_EQ(std::string(refusal({square, square}, 8, options).what()),
            "shape 1, vertex 4: anchor 1 is not a vertex of the outline, which has 4");
}

TEST(Corresponding_outlines_errors, AnchorRepeated) {
  Correspondence_options options;
  options.anchors = {{0, 2, 0}};
  EXPECT_EQ(std::string(refusal({square}, 8, options).what()), "shape 0, vertex 0: anchor 2 repeats an earlier anchor");
}

TEST(Corresponding_outlines_errors, AnchorsOutOfOrder) {
  Correspondence_options options;
  options.anchors = {{0, 2, 1, 3}};
  EXPECT_EQ(std::string(refusal({square}, 8, options).what()),
            "shape 0: the anchors are not in the order met going round the outline");
}

TEST(Corresponding_outlines_errors, AnchorsTheOtherWayRound) {
  Correspondence_options options;
  options.anchors = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_EQ(std::string(refusal({square, square}, 8, options).what()),
            "shape 1: the anchors go round the outline the other way from shape 0's");
}

namespace {

// A ring of n vertices on the ellipse of radii rx, ry about c, turning
// counterclockwise, or clockwise for a hole.
Polygon_2d ellipse(Point_2d c, double rx, double ry, std::size_t n, bool clockwise) {
  Polygon_2d ring;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = (clockwise ? -2.0 : 2.0) * pi * static_cast<double>(i) / static_cast<double>(n);
    ring.push_back({c.x + rx * std::cos(a), c.y + ry * std::sin(a)});
  }
  return ring;
}

Point_2d vertex_centroid(const Polygon_2d& ring) {
  Point_2d c{0, 0};
  for (const Point_2d& p : ring) c = {c.x + p.x / ring.size(), c.y + p.y / ring.size()};
  return c;
}

}  // namespace

// Two shapes of one part with a small hole on the left and a large one on
// the right, the second with other vertex counts, its rings listed in
// another order, moved and scaled: the rings pair up by place, every ring
// gets one count in both, the larger hole more than the smaller, and the
// outputs are valid with parts counterclockwise and holes clockwise.
TEST(Corresponding_shapes, MatchesRingsByPlaceAndSharesVerticesByPerimeter) {
  const Shape_2d a{
      {ellipse({0, 0}, 10, 6, 40, false), ellipse({-5, 0}, 1, 1, 9, true), ellipse({4, 0}, 3, 2, 12, true)},
      {Shape_2d::outer, 0, 0}};
  const Shape_2d b{
      {ellipse({100 + 2 * 4, 50}, 2 * 3.2, 2 * 2.1, 17, true), ellipse({100, 50}, 2 * 9.5, 2 * 6.5, 55, false),
       ellipse({100 - 2 * 5.2, 50}, 2 * 1.1, 2 * 0.9, 7, true)},
      {1, Shape_2d::outer, 1}};
  ASSERT_TRUE(check_valid(a));
  ASSERT_TRUE(check_valid(b));
  const std::vector<Shape_2d> out = corresponding_shapes({a, b}, 120);
  ASSERT_EQ(out.size(), 2u);
  for (const Shape_2d& shape : out) {
    EXPECT_EQ(shape.part_of, a.part_of);
    ASSERT_EQ(shape.rings.size(), 3u);
    EXPECT_TRUE(check_valid(shape)) << check_valid(shape).reason;
    EXPECT_GT(signed_area(shape.rings[0]), 0);
    EXPECT_LT(signed_area(shape.rings[1]), 0);
    EXPECT_LT(signed_area(shape.rings[2]), 0);
  }
  std::size_t total = 0;
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(out[0].rings[j].size(), out[1].rings[j].size());
    total += out[0].rings[j].size();
  }
  EXPECT_EQ(total, 120u);
  EXPECT_GT(out[0].rings[2].size(), out[0].rings[1].size());
  // Ring 1 of the output is the small hole on the left in both shapes.
  EXPECT_LT(vertex_centroid(out[1].rings[1]).x, 100 - 5);
  EXPECT_GT(vertex_centroid(out[1].rings[2]).x, 100 + 5);
}

TEST(Corresponding_shapes, RefusesRingsThatDoNotPairUp) {
  const Shape_2d one{{ellipse({0, 0}, 10, 6, 40, false), ellipse({0, 0}, 2, 2, 9, true)}, {Shape_2d::outer, 0}};
  const Shape_2d two{{ellipse({0, 0}, 4, 4, 20, false), ellipse({20, 0}, 4, 4, 20, false)},
                     {Shape_2d::outer, Shape_2d::outer}};
  const auto refusal = [](const std::vector<Shape_2d>& shapes, std::size_t n, Correspondence_options options = {}) {
    try {
      corresponding_shapes(shapes, n, options);
    } catch (const Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal({one, two}, 60),
            "shape 1: has 2 parts where the first shape has 1; corresponding shapes have the same rings");
  const Shape_2d solid = Shape_2d::of_polygon(ellipse({0, 0}, 10, 6, 40, false));
  EXPECT_EQ(refusal({one, solid}, 60),
            "shape 1: has 0 holes in the part that matches ring 0 of the first shape where the first shape has 1; "
            "corresponding shapes have the same rings");
  EXPECT_NE(refusal({one, one}, 5).find("too few for 2 rings"), std::string::npos);
  Correspondence_options anchored;
  anchored.anchors = {{0}, {0}};
  EXPECT_NE(refusal({one, one}, 60, anchored).find("anchors"), std::string::npos);
  Shape_2d touching = one;
  touching.rings[1] = ellipse({8, 0}, 2, 2, 9, true);  // reaches the part's edge
  EXPECT_NE(refusal({one, touching}, 60).find("shape 1: is not a valid shape"), std::string::npos);
}
