// Near-degenerate input: vertices one ulp off a line, slivers, huge and tiny
// coordinates side by side, shapes near the ends of the double range. The
// construction decides with exact predicates, so each such set gives
// hierarchies that verify with both kernels; the blend runs on doubles and
// gives finite points within its range (limits.h), and a clear refusal
// beyond it, where doubles cannot hold it.
#include "test_support.h"

#include <polyblend/blend/Blender.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace polyblend;
using namespace polyblend_test;

namespace {

using Shapes = std::vector<Polygon_2d>;

template <class Kernel>
std::vector<std::vector<typename Kernel::Point_2>> in_kernel(const Shapes& shapes) {
  std::vector<std::vector<typename Kernel::Point_2>> out;
  for (const Polygon_2d& shape : shapes) out.push_back(to_kernel<Kernel>(shape));
  return out;
}

// Builds and verifies with one kernel; returns the verdict's message.
template <class Kernel>
std::string verified(const Shapes& shapes) {
  const Compatible_hierarchy_2<Compatible_hierarchy_traits_2<Kernel>> h(in_kernel<Kernel>(shapes));
  return verify_hierarchy(h).message();
}

bool finite(const Polygon_2d& polygon) {
  for (const Point_2d& p : polygon)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return true;
}

void expect_verified_with_both_kernels(const Shapes& shapes) {
  EXPECT_EQ(verified<Epick>(shapes), "valid");
  EXPECT_EQ(verified<Epeck>(shapes), "valid");
}

// Both kernels build hierarchies that verify, and the blend at equal weights
// (with and without repair, with and without scaling) has finite points.
void expect_robust(const Shapes& shapes) {
  expect_verified_with_both_kernels(shapes);
  const Compatible_hierarchy_2<> h(in_kernel<Epick>(shapes));
  const Numeric_hierarchy numeric = make_numeric_hierarchy(h);
  for (const bool repair : {false, true}) {
    Blender blender(numeric, Blender_options{repair});
    for (const bool scaling : {false, true})
      EXPECT_TRUE(finite(blender.blend(std::vector<double>(shapes.size(), 1.0), scaling)))
          << "repair " << repair << ", scaling " << scaling;
  }
}

// Both kernels build hierarchies that verify, but doubles cannot hold the
// blend: the numeric hierarchy is refused with a message that says so.
void expect_verified_but_blend_refused(const Shapes& shapes, const std::string& advice) {
  expect_verified_with_both_kernels(shapes);
  const Compatible_hierarchy_2<> h(in_kernel<Epick>(shapes));
  try {
    make_numeric_hierarchy(h);
    ADD_FAILURE() << "the blend was not refused";
  } catch (const Invalid_input& e) {
    EXPECT_NE(e.reason().find(advice), std::string::npos) << e.what();
  }
}

Polygon_2d scaled(Polygon_2d polygon, double factor) {
  for (Point_2d& p : polygon) p = {p.x * factor, p.y * factor};
  return polygon;
}

const Polygon_2d hexagon{{0, 0}, {2, -1}, {4, 0}, {4, 2}, {2, 3}, {0, 2}};
const Polygon_2d notched{{0, 0}, {2, 1}, {4, 0}, {4, 2}, {2, 1.5}, {0, 2}};

// A line of vertices along y = x / 3 (not exactly representable), each one
// ulp above or below the double nearest to the line, closed by one apex.
Polygon_2d ulp_zigzag(std::size_t n) {
  Polygon_2d out;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    const double y = x / 3;
    out.push_back({x, i % 2 ? std::nextafter(y, 1e9) : std::nextafter(y, -1e9)});
  }
  out.push_back({n / 2.0, 10.0});
  return out;
}

}  // namespace

TEST(Robustness, VerticesOneUlpOffALine) {
  const Polygon_2d zigzag = ulp_zigzag(11);
  Polygon_2d straight = zigzag;
  for (std::size_t i = 0; i + 1 < straight.size(); ++i) straight[i].y = straight[i].x / 3;
  expect_robust({zigzag, straight});
  expect_robust({zigzag, scaled(zigzag, -1)});  // mirrored: the opposite orientation
}

TEST(Robustness, Slivers) {
  // Thin by 1e-12 of their length: each almost a segment, still a polygon.
  const Polygon_2d sliver{{0, 0}, {1, 1e-12}, {2, 0}, {3, 1e-12}, {4, 0}, {2, -1e-12}};
  const Polygon_2d wedge{{0, 0}, {1, 1e-13}, {2, 3e-13}, {3, 6e-13}, {4, 1e-12}, {2, -1e-12}};
  expect_robust({sliver, wedge, hexagon});
}

TEST(Robustness, HugeAndTinyCoordinatesSideBySide) {
  // One shape spans 1e15 with detail of 1e-5 near the origin; the other is
  // an ordinary hexagon.
  const Polygon_2d mixed{{0, 0}, {1e-5, -1e-5}, {2e-5, 0}, {1e15, 1e15}, {2e-5, 3e-5}, {0, 2e-5}};
  expect_robust({mixed, hexagon});
  expect_robust({mixed, scaled(notched, 1e-5)});
}

TEST(Robustness, AtTheEndsOfTheBlendRange) {
  for (const double scale : {1e-70, 1e70}) {
    SCOPED_TRACE(scale);
    expect_robust({scaled(hexagon, scale), scaled(notched, scale)});
  }
}

// Regression: the construction refused these valid shapes as having zero
// area, from the turning function's area in doubles, which underflowed.
TEST(Robustness, NearTheEndsOfTheDoubleRange) {
  for (const double scale : {1e-300, 1e-150}) {
    SCOPED_TRACE(scale);
    expect_verified_but_blend_refused({scaled(hexagon, scale), scaled(notched, scale)}, "scale the shapes up");
  }
  for (const double scale : {1e150, 1e300, std::numeric_limits<double>::max() / 8}) {
    SCOPED_TRACE(scale);
    expect_verified_but_blend_refused({scaled(hexagon, scale), scaled(notched, scale)}, "scale the shapes down");
  }
}

TEST(Robustness, MixedScalesAcrossShapes) {
  expect_verified_but_blend_refused({scaled(hexagon, 1e-300), scaled(notched, 1e300)}, "scale the shapes down");
}

// Regression: a subnormal weight gave points that were not finite (its
// products with lengths underflowed, and a division by them overflowed). So
// small a weight moves the blend by nothing a double can show.
TEST(Robustness, SubnormalWeights) {
  const Compatible_hierarchy_2<> h(load_set<Epick>("paper-bird-donkey-n200"));
  const Numeric_hierarchy numeric = make_numeric_hierarchy(h);
  Blender blender(numeric);
  for (const double tiny : {1e-310, 1e-160, std::numeric_limits<double>::denorm_min()}) {
    SCOPED_TRACE(tiny);
    const Polygon_2d first = blender.blend({1.0, tiny});
    EXPECT_TRUE(finite(first));
    EXPECT_EQ(first, blender.blend({1.0, 0.0}));
    EXPECT_TRUE(finite(blender.blend({tiny, 1.0})));
  }
}
