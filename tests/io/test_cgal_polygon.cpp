// CGAL's stream format of polygons: what CGAL's own operator<< writes comes
// back exactly, CGAL's test files are read, and malformed files are refused
// with the line and the reason.
#include <polyblend/io/cgal_polygon.h>
#include <polyblend/io/shape_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>

using namespace polyblend;

namespace {

const std::string cgal_data = POLYBLEND_TEST_DATA_DIR "/cgal/Polygon/test/Polygon/data/";

Cgal_polygon_2d read(const std::string& text) {
  std::istringstream in(text);
  return read_cgal_polygon(in, "p.dat");
}

std::string refusal(const std::string& text) {
  try {
    read(text);
  } catch (const File_error& e) {
    return e.what();
  }
  return "accepted";
}

template <class Polygon>
Polygon_2d as_doubles(const Polygon& polygon) {
  Polygon_2d out;
  for (const auto& p : polygon.container()) out.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return out;
}

// A star of n vertices with random radii: simple, of doubles.
template <class Point>
std::vector<Point> random_star(std::mt19937& random, std::size_t n) {
  std::uniform_real_distribution<double> radius(0.5, 2), shift(-1e3, 1e3);
  const double cx = shift(random), cy = shift(random);
  std::vector<Point> points;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * std::acos(-1.0) * static_cast<double>(i) / static_cast<double>(n), r = radius(random);
    points.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  return points;
}

}  // namespace

TEST(Cgal_polygon, WhatCgalWritesComesBackExactly) {
  // Epick writes decimals, an exact rational kernel writes p/q.
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Rational = CGAL::Simple_cartesian<CGAL::Exact_rational>;
  std::mt19937 random(5);
  for (int trial = 0; trial < 50; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial) * 7;
    const std::vector<Epick::Point_2> star = random_star<Epick::Point_2>(random, n);
    const CGAL::Polygon_2<Epick> inexact(star.begin(), star.end());
    std::ostringstream text;
    text << std::setprecision(17) << inexact;
    EXPECT_EQ(read(text.str()).outer, as_doubles(inexact)) << text.str();
    CGAL::Polygon_2<Rational> exact;
    for (const Epick::Point_2& p : inexact.container()) exact.push_back(Rational::Point_2(p.x(), p.y()));
    std::ostringstream rational;
    rational << exact;
    EXPECT_NE(rational.str().find('/'), std::string::npos);
    EXPECT_EQ(read(rational.str()).outer, as_doubles(inexact)) << rational.str();
  }
}

TEST(Cgal_polygon, APolygonWithHolesGivesItsBoundaryAndHoles) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  CGAL::Polygon_2<K> outer, hole_a, hole_b;
  for (auto [x, y] : {std::pair{0, 0}, {10, 0}, {10, 10}, {0, 10}}) outer.push_back(K::Point_2(x, y));
  for (auto [x, y] : {std::pair{1, 1}, {2, 1}, {2, 2}}) hole_a.push_back(K::Point_2(x, y));
  for (auto [x, y] : {std::pair{5, 5}, {6, 5}, {6, 6}, {5, 6}}) hole_b.push_back(K::Point_2(x, y));
  CGAL::Polygon_with_holes_2<K> with_holes(outer);
  with_holes.add_hole(hole_a);
  with_holes.add_hole(hole_b);
  std::ostringstream text;
  text << with_holes;
  const Cgal_polygon_2d read_back = read(text.str());
  EXPECT_EQ(read_back.outer, as_doubles(outer));
  ASSERT_EQ(read_back.holes.size(), 2u);
  EXPECT_EQ(read_back.holes[0], as_doubles(hole_a));
  EXPECT_EQ(read_back.holes[1], as_doubles(hole_b));
  const Cgal_polygon_2d no_holes = read("3 0 0 1 0 0 1 0");
  EXPECT_EQ(no_holes.outer, (Polygon_2d{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_TRUE(no_holes.holes.empty());
}

TEST(Cgal_polygon, CgalsTestFilesAreRead) {
  // An answer flag, then the polygon in rationals.
  EXPECT_EQ(read_cgal_polygon(cgal_data + "simple6.dat").outer, (Polygon_2d{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(read_cgal_polygon(cgal_data + "simple10.dat").outer, (Polygon_2d{{0, 0}, {1, 0}, {1, 2}, {1, 1}, {0, 1}}));
  // A bare list of points.
  const Polygon_2d collinear = read_cgal_polygon(cgal_data + "polygon_cartesian_collinear_points.dat").outer;
  ASSERT_EQ(collinear.size(), 11u);
  EXPECT_EQ(collinear.front(), (Point_2d{-5, 0.1}));
  EXPECT_EQ(collinear[1], (Point_2d{-5.196152422706632024, 0.1}));
  // Through the shape file dispatch, as the command line reads them.
  EXPECT_EQ(read_shape_file(cgal_data + "simple6.dat").size(), 4u);
}

TEST(Cgal_polygon, MalformedFilesNameTheLineAndTheReason) {
  EXPECT_EQ(refusal(""), "p.dat: the file holds no numbers");
  EXPECT_EQ(refusal("3\n0 0\n1 x\n"), "p.dat:3: expected a number, found 'x'");
  EXPECT_EQ(refusal("3\n0 0\n+-1 0\n0 1"), "p.dat:3: expected a number, found '+-1'");
  EXPECT_EQ(read("3 +0 0 +1 0 0 +1").outer, (Polygon_2d{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_EQ(refusal("3\n0 0\n1 1/0\n0 1"), "p.dat:3: the rational '1/0' has a zero denominator");
  EXPECT_EQ(refusal("3 0 0 1e999 0 0 1"), "p.dat:1: the number '1e999' is out of the range of doubles");
  EXPECT_EQ(refusal("4\n0 0\n1 0\n0 1\n"), "p.dat:1: the vertex count 4 asks for 4 points, and 3 follow");
  EXPECT_EQ(refusal("2.5\n0 0\n1 0\n0 1\n"), "p.dat:1: the vertex count must be a whole number, found 2.5");
  EXPECT_EQ(refusal("3 0 0 1 0 0 1 1 3 0 0"), "p.dat:1: the vertex count of hole 0 3 asks for 3 points, and 1 follow");
  EXPECT_EQ(refusal("3 0 0 1 0 0 1 0 7"), "p.dat:1: numbers follow the last hole, where the polygon with holes ends");
  EXPECT_EQ(refusal("200000 0 0 1 0 0 1"),
            "p.dat:1: a vertex count above 100000, the most vertices polyblend reads of a shape");
  EXPECT_EQ(refusal(std::string("3 0 0 1 0\0 1", 13)), "p.dat:1: binary data (a NUL byte)");
}
