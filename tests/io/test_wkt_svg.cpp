// Polygon input from WKT and from SVG path data: what each reader accepts,
// the vertices it produces, and errors that name the position and the reason.
#include "test_geometry.h"
#include "test_support.h"

#include <polyblend/base/limits.h>
#include <polyblend/base/numbers.h>
#include <polyblend/io/svg_path.h>
#include <polyblend/io/wkt.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/WKT.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace polyblend;
using namespace polyblend_test;

namespace {

Polygon_2d wkt(const std::string& text) {
  std::istringstream in(text);
  return read_wkt_polygon(in, "s.wkt");
}

std::string wkt_error(const std::string& text) {
  try {
    wkt(text);
  } catch (const File_error& e) {
    return e.what();
  }
  return "accepted";
}

Svg_path_options svg_coordinates(double tolerance = 0.0) {
  Svg_path_options options;
  options.flip_y = false;
  options.tolerance = tolerance;
  return options;
}

Polygon_2d svg(const std::string& d, const Svg_path_options& options = svg_coordinates()) {
  return read_svg_path(d, options, "s.svg");
}

std::string svg_error(const std::string& d, const Svg_path_options& options = svg_coordinates()) {
  try {
    svg(d, options);
  } catch (const File_error& e) {
    return e.what();
  }
  return "accepted";
}

std::string temporary_file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_" + name)).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

Point_2d cubic_point(const std::array<Point_2d, 4>& p, double t) {
  const double s = 1 - t, a = s * s * s, b = 3 * s * s * t, c = 3 * s * t * t, d = t * t * t;
  return {a * p[0].x + b * p[1].x + c * p[2].x + d * p[3].x, a * p[0].y + b * p[1].y + c * p[2].y + d * p[3].y};
}

double distance_to_segment(const Point_2d& p, const Point_2d& a, const Point_2d& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
  const double t = length2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0.0;
  return distance(p, {a.x + t * dx, a.y + t * dy});
}

// The largest distance from the points of a curve to an open polyline.
template <class Curve>
double deviation(const Polygon_2d& polyline, Curve curve) {
  double worst = 0;
  for (int k = 0; k <= 4000; ++k) {
    const Point_2d p = curve(k / 4000.0);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i)
      nearest = std::min(nearest, distance_to_segment(p, polyline[i], polyline[i + 1]));
    worst = std::max(worst, nearest);
  }
  return worst;
}

Polygon_2d translated(Polygon_2d polygon, double dx, double dy) {
  for (Point_2d& p : polygon) p = {p.x + dx, p.y + dy};
  return polygon;
}

}  // namespace

// --- WKT ---------------------------------------------------------------------

TEST(Wkt_reader, ReadsWhatToWktWrites) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1e6, 1e6);
  Polygon_2d polygon{{0.1, -2.5e-300}, {1e300, 3}, {-0.0, 1.0 / 3}};
  for (int i = 0; i < 20; ++i) polygon.push_back({uniform(random), uniform(random)});
  EXPECT_EQ(wkt(to_wkt(polygon)), polygon);
}

TEST(Wkt_reader, AcceptsAnyCaseAnyWhitespaceAndAnyNumberForm) {
  const Polygon_2d expected{{0, 0}, {10, 0}, {10.5, 0.1}, {-0.5, 7}};
  EXPECT_EQ(wkt("\n  polygon\t(\r\n(0 0,1e1 0 , +10.5 1E-1,\n-.5 7.,0.0 -0e3 ) )  \n"), expected);
  EXPECT_EQ(wkt("Polygon((0 0,10 0,10.5 0.1,-0.5 7,0 0))"), expected);
}

TEST(Wkt_reader, AgreesWithCgalsReader) {
  for (const std::string& text :
       std::vector<std::string>{"POLYGON ((0 0, 4 0, 4 3, 1 5, 0 0))", "POLYGON((1.5 -2,3e2 7.25,-1e-3 4,1.5 -2))",
                                to_wkt({{0.1, 0.2}, {1.0 / 3, 0.5}, {-7, 1e10}})}) {
    CGAL::Polygon_with_holes_2<CGAL::Exact_predicates_inexact_constructions_kernel> cgal;
    std::istringstream in(text);
    ASSERT_TRUE(CGAL::IO::read_polygon_WKT(in, cgal)) << text;
    Polygon_2d theirs;
    for (const auto& p : cgal.outer_boundary()) theirs.push_back({p.x(), p.y()});
    EXPECT_EQ(wkt(text), theirs) << text;
  }
}

TEST(Wkt_reader, ReadsFilesAndNamesThemInErrors) {
  const std::string path = temporary_file("polyblend_wkt_reader.wkt", "POLYGON ((0 0, 1 0, 0 1, 0 0))\n");
  EXPECT_EQ(read_wkt_polygon(path), (Polygon_2d{{0, 0}, {1, 0}, {0, 1}}));
  const std::string bad = temporary_file("polyblend_wkt_reader_bad.wkt", "POLYGON ((0 0, 1 0, 0 1, 0 0)\n");
  try {
    read_wkt_polygon(bad);
    ADD_FAILURE() << "accepted";
  } catch (const File_error& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":2:1: expected ')' closing the polygon, found the end of the input");
  }
  std::filesystem::remove(path);
  std::filesystem::remove(bad);
  EXPECT_THROW(read_wkt_polygon("/nonexistent/polyblend.wkt"), File_error);
}

TEST(Wkt_reader, ErrorsNameLineAndColumn) {
  EXPECT_EQ(wkt_error("POLYGON (\n  (0 0,\n   1 0,\n   1 y, 0 0))"), "s.wkt:4:6: expected a number, found 'y'");
}

TEST(Wkt_reader, RefusesAMissingNumber) {
  EXPECT_EQ(wkt_error("POLYGON ((0 0,1 ))"), "s.wkt:1:17: expected a number, found ')'");
}

TEST(Wkt_reader, RefusesAWordForANumber) {
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 x, 0 1, 0 0))"), "s.wkt:1:18: expected a number, found 'x'");
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 0x10 0, 0 1, 0 0))"), "s.wkt:1:16: expected a number, found '0x10'");
}

TEST(Wkt_reader, RefusesADecimalComma) {
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1,5 0, 0 1, 0 0))"), "s.wkt:1:17: expected a number, found ','");
}

TEST(Wkt_reader, RefusesNonFiniteNumbers) {
  EXPECT_EQ(wkt_error("POLYGON ((0 0, inf 0, 0 1, 0 0))"), "s.wkt:1:16: expected a finite number, found 'inf'");
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 nan, 0 1, 0 0))"), "s.wkt:1:18: expected a finite number, found 'nan'");
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1e999 0, 0 1, 0 0))"),
            "s.wkt:1:16: the number '1e999' is out of the range of doubles");
}

TEST(Wkt_reader, RefusesHolesAsOneOutline) {
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 9 0, 0 9, 0 0), (1 1, 2 1, 1 2, 1 1))"),
            "s.wkt:1:30: the polygon has a second ring, a hole, so it is not one outline (shapes with holes and parts "
            "are read by read_wkt_shape, as polyblend check does)");
}

TEST(Wkt_reader, RefusesOtherGeometryTypesByName) {
  EXPECT_EQ(wkt_error("MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0)))"),
            "s.wkt:1:1: MULTIPOLYGON is a shape of several parts, not one outline (shapes with holes and parts are "
            "read by read_wkt_shape, as polyblend check does)");
  EXPECT_EQ(wkt_error("  linestring (0 0, 1 1)"), "s.wkt:1:3: LINESTRING is not supported, only POLYGON");
  EXPECT_EQ(wkt_error("SRID=4326;POLYGON ((0 0, 1 0, 0 1, 0 0))"),
            "s.wkt:1:1: expected POLYGON, found 'SRID=4326;POLYGON'");
}

TEST(Wkt_reader, RefusesEmptyInput) {
  EXPECT_EQ(wkt_error(" \n "), "s.wkt:2:2: expected POLYGON, found the end of the input");
}

TEST(Wkt_reader, RefusesAnEmptyPolygon) {
  EXPECT_EQ(wkt_error("POLYGON EMPTY"), "s.wkt:1:9: POLYGON EMPTY has no outline");
}

TEST(Wkt_reader, RefusesZAndMCoordinates) {
  EXPECT_EQ(wkt_error("POLYGON Z ((0 0 0, 1 0 0, 0 1 0, 0 0 0))"),
            "s.wkt:1:9: POLYGON Z is not supported, only x y coordinates");
  EXPECT_EQ(wkt_error("POLYGON ((0 0 5, 1 0 5, 0 1 5, 0 0 5))"),
            "s.wkt:1:15: expected ',' or ')' after a point, found a third coordinate '5' (only x y is supported)");
}

TEST(Wkt_reader, RefusesARingThatIsNotClosed) {
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 0, 0 1))"),
            "s.wkt:1:21: the ring is not closed: its last point (0 1) differs from its first (0 0)");
}

TEST(Wkt_reader, RefusesARingWithTooFewPoints) {
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 0, 0 0))"),
            "s.wkt:1:24: a ring needs at least 4 points (3 vertices and the closing point), this one has 3");
}

TEST(Wkt_reader, RefusesAMissingParenthesis) {
  EXPECT_EQ(wkt_error("POLYGON (0 0, 1 0, 0 1, 0 0)"), "s.wkt:1:10: expected '(' opening a ring, found '0'");
  EXPECT_EQ(wkt_error("POLYGON 0 0"), "s.wkt:1:9: expected '(' after POLYGON, found '0'");
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 0, 0 1, 0 0)"),
            "s.wkt:1:30: expected ')' closing the polygon, found the end of the input");
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 0 0 1, 0 0))"),
            "s.wkt:1:20: expected ',' or ')' after a point, found a third coordinate '0' (only x y is supported)");
}

TEST(Wkt_reader, RefusesTrailingData) {
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 0, 0 1, 0 0)) x"), "s.wkt:1:32: unexpected 'x' after the polygon");
  EXPECT_EQ(wkt_error("POLYGON ((0 0, 1 0, 0 1, 0 0)))"), "s.wkt:1:31: unexpected ')' after the polygon");
}

TEST(Wkt_reader, ShowsUnprintableBytes) {
  EXPECT_EQ(wkt_error(std::string("POLYGON ((0 0\x01, 1 0, 0 1, 0 0))")),
            "s.wkt:1:13: expected a number, found '0\\x01'");
}

// --- SVG path data: the commands ---------------------------------------------

TEST(Svg_path, LinesAbsoluteAndRelative) {
  const Polygon_2d expected{{10, 20}, {30, 20}, {30, 40}};
  EXPECT_EQ(svg("M 10 20 L 30 20 L 30 40 Z"), expected);
  EXPECT_EQ(svg("m 10 20 l 20 0 l 0 20 z"), expected);
}

TEST(Svg_path, HorizontalAndVerticalLinesAbsoluteAndRelative) {
  const Polygon_2d expected{{1, 2}, {11, 2}, {11, 12}, {1, 12}};
  EXPECT_EQ(svg("M1 2 H11 V12 H1 Z"), expected);
  EXPECT_EQ(svg("m1 2 h10 v10 h-10 z"), expected);
  EXPECT_EQ(svg("M1 2 H 5 11 V 3 12 H1"), (Polygon_2d{{1, 2}, {5, 2}, {11, 2}, {11, 3}, {11, 12}, {1, 12}}));
}

TEST(Svg_path, ImplicitRepetitions) {
  const Polygon_2d expected{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_EQ(svg("M0 0 10 0 10 10 0 10z"), expected) << "the pairs after a moveto are linetos";
  EXPECT_EQ(svg("m0 0 10 0 0 10 -10 0z"), expected) << "relative ones after a relative moveto";
  EXPECT_EQ(svg("M0 0 L10 0, 10 10 , 0 10"), expected);
  EXPECT_EQ(svg("M0,0L10,0L10,10L0,10Z"), expected);
}

TEST(Svg_path, PackedNumbers) {
  // 1.5.5 is 1.5 then .5; -1-2 is -1 then -2; exponents in both cases.
  EXPECT_EQ(svg("M1.5.5L-1-2l1e1-1E-1z"), (Polygon_2d{{1.5, 0.5}, {-1, -2}, {9, -2.1}}));
  EXPECT_EQ(svg("M+1.e1 .5e+1L2e-0-3 4,5"), (Polygon_2d{{10, 5}, {2, -3}, {4, 5}}));
}

TEST(Svg_path, FlipsYByDefault) {
  const Polygon_2d flipped = read_svg_path("M0 0 L10 0 L10 10 Z");
  EXPECT_EQ(flipped, (Polygon_2d{{0, 0}, {10, 0}, {10, -10}}));
  EXPECT_FALSE(std::signbit(flipped[0].y)) << "no negative zero";
  EXPECT_LT(signed_area(flipped), 0) << "clockwise on the screen, clockwise with y up";
}

TEST(Svg_path, DropsDuplicatesAndTheClosingPoint) {
  EXPECT_EQ(svg("M0 0 L0 0 L10 0 L10 0 L10 10 L0 0 Z"), (Polygon_2d{{0, 0}, {10, 0}, {10, 10}}));
  EXPECT_EQ(svg("M0 0 L10 0 L10 10 L0 0 L0 0"), (Polygon_2d{{0, 0}, {10, 0}, {10, 10}}));
}

TEST(Svg_path, CubicWithinTheToleranceInWangsPieceCount) {
  const std::array<Point_2d, 4> control{{{0, 0}, {0, 10}, {10, 10}, {10, 0}}};
  const Polygon_2d p = svg("M0 0 C 0 10 10 10 10 0 Z", svg_coordinates(0.01));
  // M = |P0 - 2 P1 + P2| = 10 sqrt 2, n = ceil(sqrt(6 M / (8 * 0.01))) = 33.
  ASSERT_EQ(p.size(), 34u);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_LT(distance(p[i], cubic_point(control, i / 33.0)), 1e-12);
  EXPECT_EQ(p.back(), (Point_2d{10, 0}));
  EXPECT_LE(deviation(p, [&](double t) { return cubic_point(control, t); }), 0.01);
  EXPECT_LT(max_distance(svg("m5 5 c 0 10 10 10 10 0 z", svg_coordinates(0.01)), translated(p, 5, 5)), 1e-12);
}

TEST(Svg_path, SmoothCubicReflectsThePreviousControlPoint) {
  const Polygon_2d explicit_cubics = svg("M0 0 C0 10 10 10 10 0 C 10 -10 20 -10 20 0");
  EXPECT_EQ(svg("M0 0 C0 10 10 10 10 0 S 20 -10 20 0"), explicit_cubics);
  EXPECT_EQ(svg("M0 0 c0 10 10 10 10 0 s 10 -10 10 0"), explicit_cubics);
  EXPECT_EQ(svg("M0 0 C0 10 10 10 10 0 S 20 -10 20 0 S 30 10 30 0"),
            svg("M0 0 C0 10 10 10 10 0 S 20 -10 20 0 C 20 10 30 10 30 0"));
  // With no cubic before it, the first control point is the current point.
  EXPECT_EQ(svg("M0 0 L0 5 S10 10 10 0"), svg("M0 0 L0 5 C0 5 10 10 10 0"));
}

TEST(Svg_path, QuadraticsAndSmoothQuadratics) {
  const Polygon_2d explicit_quadratics = svg("M0 0 Q5 10 10 0 Q15 -10 20 0");
  const Polygon_2d q = svg("M0 0 Q5 10 10 0", svg_coordinates(0.01));
  // M = |P0 - 2 P1 + P2| = 20, n = ceil(sqrt(2 M / (8 * 0.01))) = 23; t = 1/2 is not a sample.
  ASSERT_EQ(q.size(), 24u);
  EXPECT_LT(distance(q[1], {10.0 / 23 - 0.0, 20.0 / 23 * (1 - 1.0 / 23)}), 1e-12);
  EXPECT_EQ(svg("m0 0 q5 10 10 0 q5 -10 10 0"), explicit_quadratics);
  EXPECT_EQ(svg("M0 0 Q5 10 10 0 T20 0"), explicit_quadratics);
  EXPECT_EQ(svg("M0 0 Q5 10 10 0 t10 0"), explicit_quadratics);
  // A T with no quadratic before it is a straight line.
  EXPECT_EQ(svg("M0 0 L 5 5 T 10 0"), (Polygon_2d{{0, 0}, {5, 5}, {10, 0}}));
}

TEST(Svg_path, ArcIsAHalfCircleWithinTheTolerance) {
  // From (0, 0) to (10, 0) with radius 5: the centre is (5, 0); sweep 1 turns
  // towards increasing angles, i.e. through (5, -5) in SVG coordinates.
  for (const bool sweep : {true, false}) {
    const Polygon_2d p = svg(std::string("M0 0 A 5 5 0 0 ") + (sweep ? "1" : "0") + " 10 0", svg_coordinates(0.01));
    // The step s with 5 (1 - cos(s / 2)) = 0.01 leaves ceil(pi / s) = 25 pieces.
    ASSERT_EQ(p.size(), 26u);
    for (const Point_2d& q : p) {
      EXPECT_NEAR(distance(q, {5, 0}), 5.0, 1e-12);
      EXPECT_LE(sweep ? q.y : -q.y, 1e-12);
    }
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
      EXPECT_LE(5.0 - distance({(p[i].x + p[i + 1].x) / 2, (p[i].y + p[i + 1].y) / 2}, {5, 0}), 0.01 + 1e-12);
  }
}

TEST(Svg_path, ArcRelativeAndPackedFlags) {
  const Polygon_2d absolute = svg("M10 10 A 5 5 0 0 1 20 10");
  EXPECT_EQ(svg("M10 10 a 5 5 0 0 1 10 0"), absolute);
  EXPECT_EQ(svg("M10 10a5 5 0 0110 0"), absolute) << "flags written together and with the next number";
  EXPECT_EQ(svg("M10 10a5,5,0,0,1,10,0"), absolute);
  EXPECT_EQ(svg("M10 10 A -5 -5 0 0 1 20 10"), absolute) << "negative radii count as positive";
}

TEST(Svg_path, LargeArcFlagChoosesTheLongerWay) {
  // Radius 10 through (0, 0) and (10, 0): the centre is 8.66 off the chord.
  auto reach = [](const Polygon_2d& p) {
    double y = 0;
    for (const Point_2d& q : p) y = std::max(y, std::abs(q.y));
    return y;
  };
  EXPECT_NEAR(reach(svg("M0 0 A 10 10 0 0 1 10 0", svg_coordinates(1e-4))), 10 - std::sqrt(75.0), 1e-4);
  EXPECT_NEAR(reach(svg("M0 0 A 10 10 0 1 1 10 0", svg_coordinates(1e-4))), 10 + std::sqrt(75.0), 1e-4);
}

TEST(Svg_path, ArcRadiiTooSmallAreScaledUp) {
  const Polygon_2d scaled = svg("M0 0 A 1 1 0 0 1 10 0");
  const Polygon_2d exact = svg("M0 0 A 5 5 0 0 1 10 0");
  ASSERT_EQ(scaled.size(), exact.size());
  EXPECT_LT(max_distance(scaled, exact), 1e-12);
}

TEST(Svg_path, RotatedEllipticalArcs) {
  // An ellipse of radii 10 and 5 with its x axis turned by 90 degrees: 5 wide, 10 high.
  const Polygon_2d p = svg("M 0 -10 A 10 5 90 1 1 0 10 A 10 5 90 1 1 0 -10 Z", svg_coordinates(0.01));
  EXPECT_GT(p.size(), 20u);
  // Half ellipses have an ill-conditioned centre (F.6.5 takes a square root of
  // a rounding error), hence 1e-6.
  for (const Point_2d& q : p) EXPECT_NEAR(q.x * q.x / 25 + q.y * q.y / 100, 1.0, 1e-6);
  EXPECT_NEAR(signed_area(p), pi * 50, pi * 50 * 0.01);
}

// Arcs of large radii are nearly straight: their points are taken relative
// to an end point, so they stay on the arc (a radius of 1e17 made a point
// 100 units off a 10 x 10 square), and one whose sagitta is below the
// tolerance is its chord.
TEST(Svg_path, ArcsOfLargeRadiiStayOnTheArc) {
  for (const double r : {20.0, 1e3, 1e6, 1e9}) {
    std::ostringstream d;
    d << std::setprecision(17) << "M0 0 L10 0 A " << r << ' ' << r << " 0 0 1 10 10 L0 10 Z";
    const Polygon_2d p = svg(d.str(), svg_coordinates(0.1 / r));  // some ten pieces at every radius
    // A point of the circle through (10, 0) and (10, 10) at height y lies
    // (25 - (y - 5)^2) / (sqrt(r^2 - (y - 5)^2) + sqrt(r^2 - 25)) off the chord.
    std::size_t on_the_arc = 0;
    for (const Point_2d& q : p) {
      if (q.x < 5 || q.y <= 0 || q.y >= 10) continue;
      const double e = q.y - 5, off = (25 - e * e) / (std::sqrt(r * r - e * e) + std::sqrt(r * r - 25));
      EXPECT_NEAR(std::abs(q.x - 10), off, 1e-12 + 1e-9 * off) << r << " at y " << q.y;
      ++on_the_arc;
    }
    EXPECT_GE(on_the_arc, 5u) << r;
  }
  const Polygon_2d square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (const char* r : {"1e17", "1e100", "1e300", "1.7e308"})
    EXPECT_EQ(svg(std::string("M0 0 L10 0 A ") + r + " " + r + " 0 0 1 10 10 L0 10 Z"), square) << r;
}

TEST(Svg_path, DegenerateArcs) {
  EXPECT_EQ(svg("M0 0 A 0 5 0 0 1 10 0 L 10 10 Z"), (Polygon_2d{{0, 0}, {10, 0}, {10, 10}}))
      << "a zero radius draws a line";
  EXPECT_EQ(svg("M0 0 L10 0 A 5 5 0 0 1 10 0 L10 10Z"), (Polygon_2d{{0, 0}, {10, 0}, {10, 10}}))
      << "equal end points omit the arc";
}

TEST(Svg_path, DefaultToleranceIsAFractionOfTheSize) {
  // The box of the control points has the diagonal 10 sqrt 2; the tolerance
  // 1/1000 of it gives n = ceil(sqrt(750)) = 28 pieces.
  EXPECT_EQ(svg("M0 0 C 0 10 10 10 10 0 Z").size(), 29u);
  EXPECT_EQ(svg("M0 0 C 0 1000 1000 1000 1000 0 Z").size(), 29u);
  EXPECT_EQ(svg("M0 0 C 0 10 10 10 10 0 Z", svg_coordinates(1.0)).size(), 5u);  // ceil(sqrt(10.6))
}

TEST(Svg_path, ChoosesTheLargestContourOrTheOneAsked) {
  const std::string d = "M2 2 H4 V4 H2 Z M0 0 H10 V10 H0 Z M5 5 h1 v1 z";
  EXPECT_EQ(svg(d), (Polygon_2d{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  Svg_path_options options = svg_coordinates();
  options.contour = 0;
  EXPECT_EQ(svg(d, options), (Polygon_2d{{2, 2}, {4, 2}, {4, 4}, {2, 4}}));
  options.contour = 2;
  EXPECT_EQ(svg(d, options), (Polygon_2d{{5, 5}, {6, 5}, {6, 6}}));
}

TEST(Svg_path, DrawingAfterClosepathStartsASubpathAtTheSamePoint) {
  Svg_path_options options = svg_coordinates();
  options.contour = 1;
  EXPECT_EQ(svg("M1 1 H10 V10 Z L1 -5 h5 z", options), (Polygon_2d{{1, 1}, {1, -5}, {6, -5}}));
}

// --- SVG path data: malformed input ------------------------------------------

TEST(Svg_path_errors, EmptyData) {
  EXPECT_EQ(svg_error(" \n"), "s.svg: character 3 of the path data: the path data is empty");
}

TEST(Svg_path_errors, NoMovetoFirst) {
  EXPECT_EQ(svg_error("L 1 1"),
            "s.svg: character 1 of the path data: the path data must start with a moveto (M or m), found 'L'");
  EXPECT_EQ(svg_error("10 10"), "s.svg: character 1 of the path data: expected a command, found '1'");
}

TEST(Svg_path_errors, UnknownCommand) {
  EXPECT_EQ(svg_error("M0 0 X 1"), "s.svg: character 6 of the path data: unknown command 'X'");
}

TEST(Svg_path_errors, MissingNumber) {
  EXPECT_EQ(svg_error("M0 0 L 10"),
            "s.svg: character 10 of the path data: expected a number, found the end of the path data");
  EXPECT_EQ(svg_error("M0 0 C 1 1 2 L 3 3"), "s.svg: character 14 of the path data: expected a number, found 'L'");
}

TEST(Svg_path_errors, NotANumber) {
  EXPECT_EQ(svg_error("M0 0 L 1 x"), "s.svg: character 10 of the path data: expected a number, found 'x'");
  EXPECT_EQ(svg_error("M0 0 L 1 -."), "s.svg: character 10 of the path data: expected a number, found '-'");
}

TEST(Svg_path_errors, NumberOutOfRange) {
  EXPECT_EQ(svg_error("M1e999 0"),
            "s.svg: character 2 of the path data: the number '1e999' is out of the range of doubles");
}

TEST(Svg_path_errors, BadArcFlag) {
  EXPECT_EQ(svg_error("M0 0 A 5 5 0 2 1 10 0"),
            "s.svg: character 14 of the path data: expected an arc flag (0 or 1), found '2'");
}

TEST(Svg_path_errors, CommaAfterCommand) {
  EXPECT_EQ(svg_error("M,0 0"), "s.svg: character 2 of the path data: expected a number, found ','");
}

TEST(Svg_path_errors, DanglingComma) {
  EXPECT_EQ(svg_error("M0 0 L1 1,"),
            "s.svg: character 11 of the path data: expected a number after ',', found the end of the path data");
  EXPECT_EQ(svg_error("M0 0 L1 1, L 2 2"),
            "s.svg: character 12 of the path data: expected a number after ',', found 'L'");
  EXPECT_EQ(svg_error("M0 0 L1,,1"), "s.svg: character 9 of the path data: expected a number, found ','");
}

TEST(Svg_path_errors, NumberAfterClosepath) {
  EXPECT_EQ(svg_error("M0 0 L1 0 L1 1 Z 5"), "s.svg: character 18 of the path data: expected a command, found '5'");
}

TEST(Svg_path_errors, StrayCharacter) {
  EXPECT_EQ(svg_error("M0 0 L1 1 ; L 2 2"),
            "s.svg: character 11 of the path data: expected a number or a command, found ';'");
  EXPECT_EQ(svg_error(std::string("M0 0 L1 1 \x01")),
            "s.svg: character 11 of the path data: expected a number or a command, found the byte 1");
}

TEST(Svg_path_errors, NoSuchContour) {
  Svg_path_options options = svg_coordinates();
  options.contour = 3;
  EXPECT_EQ(svg_error("M0 0 H1 V1 Z", options), "s.svg: there is no contour 3, the path has 1");
  options.contour = 0;
  EXPECT_EQ(svg_error("M0 0 H1 Z M 0 0 H 1 V 1 Z", options), "s.svg: contour 0 has fewer than 3 distinct vertices");
}

TEST(Svg_path_errors, NoArea) {
  EXPECT_EQ(svg_error("M0 0 L10 0 Z M 1 1 L 2 2 L 3 3"), "s.svg: no contour of the path encloses an area");
}

TEST(Svg_path_errors, BadTolerance) {
  EXPECT_THROW(svg("M0 0 H1 V1 Z", svg_coordinates(-1)), Invalid_input);
  EXPECT_THROW(svg("M0 0 H1 V1 Z", svg_coordinates(std::numeric_limits<double>::quiet_NaN())), Invalid_input);
}

namespace {
Shape_2d wkt_shape(const std::string& text) {
  std::istringstream in(text);
  return read_wkt_shape(in, "s.wkt");
}
std::string wkt_shape_error(const std::string& text) {
  return file_refusal([&] { wkt_shape(text); });
}
}  // namespace

TEST(Wkt_shape_reader, ReadsAPolygonWithHoles) {
  const Shape_2d s = wkt_shape("POLYGON ((0 0, 9 0, 9 9, 0 9, 0 0), (1 1, 2 1, 1 2, 1 1),\n (5 5, 6 5, 5 6, 5 5))");
  ASSERT_EQ(s.rings.size(), 3u);
  EXPECT_EQ(s.part_of, (std::vector<std::size_t>{Shape_2d::outer, 0, 0}));
  EXPECT_EQ(s.rings[0].size(), 4u);
  EXPECT_EQ(s.rings[2][1], (Point_2d{6, 5}));
  EXPECT_EQ(s.part_count(), 1u);
  EXPECT_EQ(s.hole_count(), 2u);
}

TEST(Wkt_shape_reader, ReadsAMultipolygonPartByPart) {
  const Shape_2d s =
      wkt_shape("multipolygon (((0 0, 9 0, 9 9, 0 0), (6 1, 8 1, 8 3, 6 1)), ((20 0, 21 0, 20 1, 20 0)))");
  EXPECT_EQ(s.part_of, (std::vector<std::size_t>{Shape_2d::outer, 0, Shape_2d::outer}));
  EXPECT_EQ(s.rings[2].front(), (Point_2d{20, 0}));
  EXPECT_EQ(wkt_shape("POLYGON ((0 0, 1 0, 0 1, 0 0))").part_of, (std::vector<std::size_t>{Shape_2d::outer}));
}

TEST(Wkt_shape_reader, RefusesMalformedRingsAndPolygons) {
  EXPECT_EQ(wkt_shape_error("POLYGON ((0 0, 9 0, 0 9, 0 0), (1 1, 2 1, 1 2))"),
            "s.wkt:1:43: the ring is not closed: its last point (1 2) differs from its first (1 1)");
  EXPECT_EQ(wkt_shape_error("POLYGON ((0 0, 9 0, 0 9, 0 0), (1 1, 1 1))"),
            "s.wkt:1:41: a ring needs at least 4 points (3 vertices and the closing point), this one has 2");
  EXPECT_EQ(wkt_shape_error("POLYGON ((0 0, 9 0, 0 9, 0 0) (1 1, 2 1, 1 2, 1 1))"),
            "s.wkt:1:31: expected ',' or ')' after a ring, found '('");
  EXPECT_EQ(wkt_shape_error("MULTIPOLYGON ((0 0, 1 0, 0 1, 0 0))"),
            "s.wkt:1:16: expected '(' opening a ring, found '0'");
  EXPECT_EQ(wkt_shape_error("MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0)) ((2 0, 3 0, 2 1, 2 0)))"),
            "s.wkt:1:38: expected ',' or ')' after a polygon of the MULTIPOLYGON, found '('");
  EXPECT_EQ(wkt_shape_error("MULTIPOLYGON EMPTY"), "s.wkt:1:14: MULTIPOLYGON EMPTY has no outline");
  EXPECT_EQ(wkt_shape_error("MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0))) x"),
            "s.wkt:1:39: unexpected 'x' after the multipolygon");
  EXPECT_EQ(wkt_shape_error("LINESTRING (0 0, 1 1)"),
            "s.wkt:1:1: LINESTRING is not supported, only POLYGON and MULTIPOLYGON");
}

TEST(Wkt_shape_reader, RefusesMoreVerticesThanTheCapInAll) {
  std::string part = "((0 0";
  for (std::size_t i = 1; i <= max_file_vertices / 2; ++i)
    part += ", " + std::to_string(i) + " " + std::to_string(i % 2);
  part += ", 0 0))";
  const std::string message = wkt_shape_error("MULTIPOLYGON (" + part + ", " + part + ")");
  EXPECT_NE(message.find("the shape has more than " + std::to_string(max_file_vertices) + " vertices in all"),
            std::string::npos)
      << message;
}

TEST(Wkt_shape_reader, ReadsBackWhatToWktWrites) {
  for (const char* text :
       {"POLYGON ((0 0, 9 0, 9 9, 0 0), (6 1, 8 1, 8 3, 6 1))",
        "MULTIPOLYGON (((0 0, 9 0, 9 9, 0 0), (6 1, 8 1, 8 3, 6 1)), ((20 0, 21 0, 20 1, 20 0), (20.1 0.1, 20.3 "
        "0.1, 20.1 0.3, 20.1 0.1)), ((30 0, 31 0, 30 1, 30 0)))",
        "POLYGON ((0.1 0.2, 0.3333333333333333 0.5, -7 1e+10, 0.1 0.2))"}) {
    const Shape_2d s = wkt_shape(text);
    EXPECT_EQ(to_wkt(s), text);
    const Shape_2d back = wkt_shape(to_wkt(s));
    EXPECT_EQ(back.rings, s.rings);
    EXPECT_EQ(back.part_of, s.part_of);
  }
  // Rings out of WKT's order come back part by part.
  const Shape_2d mixed{{{{0, 0}, {1, 0}, {0, 1}}, {{5, 0}, {6, 0}, {5, 1}}, {{0.1, 0.1}, {0.2, 0.1}, {0.1, 0.2}}},
                       {Shape_2d::outer, Shape_2d::outer, 0}};
  EXPECT_EQ(to_wkt(mixed),
            "MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0), (0.1 0.1, 0.2 0.1, 0.1 0.2, 0.1 0.1)), ((5 0, 6 0, 5 1, 5 0)))");
  EXPECT_THROW(to_wkt(Shape_2d{}), Invalid_input);
  EXPECT_THROW(to_wkt(Shape_2d{{{{0, 0}, {1, 0}, {0, 1}}}, {0}}), Invalid_input);
}
