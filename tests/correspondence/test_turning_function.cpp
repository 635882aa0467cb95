#include <polyblend/base/numbers.h>
#include <polyblend/correspondence/Turning_function_2.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <list>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace polyblend;

namespace {

// Transforms that are exact in double precision leave bit-identical turning
// functions (up to a constant angle), so the distance is 0 up to rounding of
// sums of the angles.
constexpr double exact_tolerance = 1e-9;
// Other similarity transforms perturb the breakpoints by a few ulps, more
// when a move far from the origin costs the edge vectors some bits; a
// breakpoint of P off by delta from its partner in Q leaves a sliver of width
// delta where f differs by a turn, so the squared distance is of the order of
// delta times the sum of squared turns and the distance of the order of
// sqrt(eps) ~ 1e-8, up to a few 1e-7 for the moves below. The distance of the
// rounded copies really is that large: this is no error of the computation.
constexpr double similar_tolerance = 2e-6;

// A uniform double in [0, 1), the same on every platform (unlike
// std::uniform_real_distribution).
double uniform(std::mt19937& random) { return static_cast<double>(random()) / 4294967296.0; }

// A star-shaped polygon around the origin: increasing angles whose gaps stay
// below pi (for n >= 4), random radii. Simple, counterclockwise for n >= 4.
Polygon_2d star_polygon(std::size_t n, std::mt19937& random) {
  Polygon_2d polygon;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = (static_cast<double>(k) + 0.9 * uniform(random)) * 2.0 * pi / static_cast<double>(n);
    const double radius = 0.3 + 0.7 * uniform(random);
    polygon.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return polygon;
}

// A star-shaped polygon with all but 6 of its vertices on a short arc, so
// that most of its breakpoints crowd into a small part of [0, 1).
Polygon_2d crowded_star_polygon(std::size_t n, std::mt19937& random) {
  const std::size_t crowded = n - 6;
  const double arc = 0.05;
  Polygon_2d polygon;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = k < crowded ? arc * static_cast<double>(k) / static_cast<double>(crowded)
                                     : arc + (2.0 * pi - arc) * static_cast<double>(k - crowded) / 6.0;
    const double radius = k < crowded ? 1.0 + 1e-5 * uniform(random) : 0.3 + 0.7 * uniform(random);
    polygon.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return polygon;
}

Polygon_2d random_star_polygon(std::mt19937& random, std::size_t min_size = 3, std::size_t max_size = 40) {
  const std::size_t n = min_size + static_cast<std::size_t>(random() % (max_size - min_size + 1));
  return star_polygon(n, random);
}

// A smooth outline like a real one: a circle bent by harmonics 2..20 of
// amplitude `roughness` / k with random phases, sampled at n angles, and
// uneven steps between the samples.
Polygon_2d smooth_outline(std::size_t n, double roughness, std::mt19937& random) {
  std::vector<double> phase(21);
  for (double& p : phase) p = 2.0 * pi * uniform(random);
  Polygon_2d polygon;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = (static_cast<double>(k) + 0.5 * uniform(random)) * 2.0 * pi / static_cast<double>(n);
    double radius = 1.0;
    for (int h = 2; h <= 20; ++h) radius += roughness / h * std::cos(h * angle + phase[static_cast<std::size_t>(h)]);
    polygon.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return polygon;
}

double twice_area(const Polygon_2d& polygon) {
  double sum = 0.0;
  for (std::size_t v = 0; v < polygon.size(); ++v) {
    const Point_2d& p = polygon[v];
    const Point_2d& q = polygon[(v + 1) % polygon.size()];
    sum += p.x * q.y - p.y * q.x;
  }
  return sum;
}

Polygon_2d reversed(Polygon_2d polygon) {
  std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

// The reversal that turning_function undoes exactly: p0, p(n-1), ..., p1.
Polygon_2d reversed_from_vertex_zero(Polygon_2d polygon) {
  std::reverse(polygon.begin() + 1, polygon.end());
  return polygon;
}

Polygon_2d counterclockwise(const Polygon_2d& polygon) {
  return twice_area(polygon) < 0.0 ? reversed(polygon) : polygon;
}

Polygon_2d rotated(const Polygon_2d& polygon, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Polygon_2d out;
  for (const Point_2d& p : polygon) out.push_back({c * p.x - s * p.y, s * p.x + c * p.y});
  return out;
}

Polygon_2d quarter_turned(const Polygon_2d& polygon) {
  Polygon_2d out;
  for (const Point_2d& p : polygon) out.push_back({-p.y, p.x});
  return out;
}

Polygon_2d scaled_and_moved(const Polygon_2d& polygon, double factor, Point_2d offset) {
  Polygon_2d out;
  for (const Point_2d& p : polygon) out.push_back({factor * p.x + offset.x, factor * p.y + offset.y});
  return out;
}

Polygon_2d restarted(const Polygon_2d& polygon, std::size_t first) {
  Polygon_2d out(polygon.begin() + static_cast<std::ptrdiff_t>(first), polygon.end());
  out.insert(out.end(), polygon.begin(), polygon.begin() + static_cast<std::ptrdiff_t>(first));
  return out;
}

// The same counterclockwise polygon starting at the point a fraction
// `shift` of the perimeter after vertex 0 (a new vertex unless it is one).
Polygon_2d restarted_at_fraction(const Polygon_2d& polygon, double shift) {
  const std::size_t n = polygon.size();
  std::vector<double> lengths(n);
  double perimeter = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    const Point_2d& p = polygon[v];
    const Point_2d& q = polygon[(v + 1) % n];
    lengths[v] = std::hypot(q.x - p.x, q.y - p.y);
    perimeter += lengths[v];
  }
  double remaining = shift * perimeter;
  std::size_t v = 0;
  while (remaining >= lengths[v]) remaining -= lengths[v++];
  const Point_2d& p = polygon[v];
  const Point_2d& q = polygon[(v + 1) % n];
  const double r = remaining / lengths[v];
  if (r < 1e-9) return restarted(polygon, v);
  Polygon_2d out = restarted(polygon, (v + 1) % n);
  if (r < 1.0 - 1e-9) out.insert(out.begin(), {p.x + r * (q.x - p.x), p.y + r * (q.y - p.y)});
  return out;
}

// Theta(s) of the extended turning function, for any real s.
double theta(const Turning_function& f, double s) {
  const double laps = std::floor(s);
  const double u = s - laps;
  const auto piece = std::upper_bound(f.breakpoints.begin(), f.breakpoints.end(), u) - f.breakpoints.begin() - 1;
  return f.angles[static_cast<std::size_t>(piece)] + 2.0 * pi * laps;
}

// The integral of f_t(s) + rotation, and of its square, computed apart from
// the library: f_t is constant between consecutive cuts of the union of the
// breakpoints of Theta_Q and of Theta_P(. + t), so its value at the middle of
// each such interval is exact.
struct Integrals {
  double of_f = 0.0;
  double of_square = 0.0;
};

Integrals integrals_by_midpoints(const Polygon_2d& P, const Polygon_2d& Q, double shift, double rotation) {
  const Turning_function fP = turning_function(P);
  const Turning_function fQ = turning_function(Q);
  std::vector<double> cuts = {0.0, 1.0};
  for (double a : fP.breakpoints) cuts.push_back(a - shift - std::floor(a - shift));
  cuts.insert(cuts.end(), fQ.breakpoints.begin(), fQ.breakpoints.end());
  std::sort(cuts.begin(), cuts.end());
  Integrals integrals;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double width = cuts[k + 1] - cuts[k];
    const double middle = 0.5 * (cuts[k] + cuts[k + 1]);
    const double f = theta(fP, middle + shift) - theta(fQ, middle) + rotation;
    integrals.of_f += width * f;
    integrals.of_square += width * f * f;
  }
  return integrals;
}

double objective_by_midpoints(const Polygon_2d& P, const Polygon_2d& Q, double shift, double rotation) {
  return std::sqrt(integrals_by_midpoints(P, Q, shift, rotation).of_square);
}

// The objective at a shift with its best rotation, minus the mean of f_t.
double best_objective_by_midpoints(const Polygon_2d& P, const Polygon_2d& Q, double shift) {
  const Integrals integrals = integrals_by_midpoints(P, Q, shift, 0.0);
  return std::sqrt(std::max(0.0, integrals.of_square - integrals.of_f * integrals.of_f));
}

const Polygon_2d unit_square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// A nonconvex polygon with integer coordinates, so that integer moves, scaling
// by 2 and quarter turns are exact.
const Polygon_2d integer_polygon = {{0, 0}, {7, 1}, {5, 4}, {9, 8}, {2, 6}, {3, 3}};

}  // namespace

// ---------------------------------------------------------------------------
// turning_function

TEST(TurningFunction, UnitSquare) {
  const Turning_function f = turning_function(unit_square);
  EXPECT_EQ(f.breakpoints, (std::vector<double>{0.0, 0.25, 0.5, 0.75}));
  ASSERT_EQ(f.angles.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(f.angles[i], static_cast<double>(i) * pi / 2.0, 1e-15);
}

TEST(TurningFunction, ClockwiseIsReadBackwardsFromVertexZero) {
  const Polygon_2d clockwise = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  const Turning_function f = turning_function(clockwise);
  const Turning_function g = turning_function(unit_square);
  EXPECT_EQ(f.breakpoints, g.breakpoints);
  EXPECT_EQ(f.angles, g.angles);
}

TEST(TurningFunction, ReflexVertexTurnsNegatively) {
  const Turning_function f = turning_function(integer_polygon);
  ASSERT_EQ(f.angles.size(), 6u);
  // The vertex (5, 4) is reflex: the tangent turns clockwise there.
  EXPECT_LT(f.angles[2], f.angles[1]);
  // A simple counterclockwise polygon turns by 2 pi in total. The turn at
  // vertex 0, from edge (-3, -3) to edge (7, 1), has cross product 18 and dot
  // product -24.
  EXPECT_NEAR(f.angles.back() + std::atan2(18.0, -24.0), f.angles.front() + 2.0 * pi, 1e-12);
}

TEST(TurningFunction, CollinearVertexAddsAZeroTurn) {
  const Turning_function f = turning_function({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_EQ(f.breakpoints, (std::vector<double>{0.0, 0.125, 0.25, 0.5, 0.75}));
  EXPECT_EQ(f.angles[1], f.angles[0]);
}

TEST(TurningFunction, EdgeBelowTheResolutionLeavesNoPiece) {
  const Turning_function f = turning_function({{0, 0}, {1, 0}, {1, 1e-17}, {1, 1}, {0, 1}});
  EXPECT_EQ(f.breakpoints, (std::vector<double>{0.0, 0.25, 0.5, 0.75}));
  EXPECT_NEAR(f.angles[1], pi / 2.0, 1e-15);
}

// Measured scaled to a size near 1, a polygon has its turning function at
// any scale, also where its edges or its area overflow or underflow doubles.
TEST(TurningFunction, AnyScaleGivesTheSameFunction) {
  const Polygon_2d triangle{{-1, 0}, {1, 0}, {0, 1}};
  const Turning_function f = turning_function(triangle);
  for (const double scale : {0x1p-1070, 0x1p-600, 0x1p600, 0x1p1023}) {
    Polygon_2d scaled;
    for (const Point_2d& p : triangle) scaled.push_back({p.x * scale, p.y * scale});
    const Turning_function g = turning_function(scaled);
    EXPECT_EQ(g.breakpoints, f.breakpoints) << scale;
    EXPECT_EQ(g.angles, f.angles) << scale;
  }
  EXPECT_NO_THROW(turning_function({{-1e308, 0}, {1e308, 0}, {0, 1}}));
}

TEST(TurningFunction, RefusesWhatHasNoTurningFunction) {
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  auto vertex_of_error = [](const Polygon_2d& polygon) {
    try {
      turning_function(polygon);
    } catch (const Invalid_input& e) {
      return e.vertex();
    }
    ADD_FAILURE() << "no Invalid_input thrown";
    return std::size_t(0);
  };
  EXPECT_EQ(vertex_of_error({{0, 0}, {1, 0}}), Invalid_input::npos);
  EXPECT_EQ(vertex_of_error({{0, 0}, {1, 0}, {nan, 1}}), 2u);
  EXPECT_EQ(vertex_of_error({{0, 0}, {1, inf}, {0, 1}}), 1u);
  EXPECT_EQ(vertex_of_error({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), 1u);
  EXPECT_EQ(vertex_of_error({{0, 0}, {1, 0}, {0, 1}, {0, 0}}), 3u);
  EXPECT_EQ(vertex_of_error({{0, 0}, {1, 1}, {3, 3}}), Invalid_input::npos);
  EXPECT_EQ(vertex_of_error({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), Invalid_input::npos);
  EXPECT_THROW(turning_function({{0, 0}, {1, 0}}), Invalid_input);
}

// ---------------------------------------------------------------------------
// The distance: known values

TEST(TurningDistance, UnitSquareAgainstEquilateralTriangle) {
  // Put both starts at a vertex and drop the constant angles, which the free
  // rotation absorbs:
  //   Theta_S(s) = (pi/2) floor(4 s),   Theta_T(s) = (2 pi/3) floor(3 s).
  // All their breakpoints are multiples of 1/12, so is every critical shift
  // a_i - b_j, and f is constant on each twelfth [k/12, (k+1)/12):
  //   f_k = (pi/2) floor(k/3) - (2 pi/3) floor(k/4) = (pi/6) c_k with
  //   c = 0, 0, 0, 3, -1, -1, 2, 2, -2, 1, 1, 1   (k = 0..11).
  // So mean(f) = (pi/6) * 6/12 and mean(f^2) = (pi/6)^2 * 26/12, and
  //   F(0) = mean(f^2) - mean(f)^2 = (pi/6)^2 (26/12 - 1/4) = (pi/6)^2 * 23/12.
  // Moving the start of the square by a quarter or of the triangle by a third
  // changes nothing, so F(t) has period gcd(1/4, 1/3) = 1/12: F is the same at
  // all critical shifts, and the minimum, at one of them, is F(0):
  //   distance = (pi/6) sqrt(23/12) = 0.72488...
  const Polygon_2d triangle = {{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2.0}};
  const double expected = pi / 6.0 * std::sqrt(23.0 / 12.0);
  EXPECT_NEAR(turning_function_distance(unit_square, triangle), expected, 1e-12);
  EXPECT_NEAR(turning_function_distance(triangle, unit_square), expected, 1e-12);
  EXPECT_NEAR(polyblend::testing::turning_function_distance_brute_force(unit_square, triangle).distance, expected,
              1e-12);
}

TEST(TurningDistance, ZeroForExactlySimilarCopies) {
  const Polygon_2d& P = integer_polygon;
  EXPECT_LE(turning_function_distance(P, P), exact_tolerance);
  EXPECT_LE(turning_function_distance(P, scaled_and_moved(P, 2.0, {-17.0, 5.0})), exact_tolerance);
  EXPECT_LE(turning_function_distance(P, scaled_and_moved(P, 0.5, {1e6, 3.0})), exact_tolerance);
  EXPECT_LE(turning_function_distance(P, quarter_turned(P)), exact_tolerance);
  EXPECT_LE(turning_function_distance(P, quarter_turned(quarter_turned(P))), exact_tolerance);
  EXPECT_LE(turning_function_distance(P, reversed_from_vertex_zero(P)), exact_tolerance);
  EXPECT_LE(turning_function_distance(P, quarter_turned(reversed_from_vertex_zero(P))), exact_tolerance);
}

TEST(TurningDistance, ZeroForSimilarCopies) {
  std::mt19937 random(11);
  for (int round = 0; round < 50; ++round) {
    const Polygon_2d P = counterclockwise(random_star_polygon(random));
    const std::size_t start = static_cast<std::size_t>(random() % P.size());
    const Polygon_2d copies[] = {
        rotated(P, 2.0 * pi * uniform(random)),
        scaled_and_moved(P, 0.1 + 10.0 * uniform(random), {100.0 * uniform(random), -50.0 * uniform(random)}),
        restarted(P, start),
        reversed(P),
        reversed(restarted(scaled_and_moved(rotated(P, 1.0), 3.7, {123.4, -56.7}), start)),
    };
    for (const Polygon_2d& copy : copies) {
      EXPECT_LE(turning_function_distance(P, copy), similar_tolerance) << "round " << round;
      EXPECT_LE(turning_function_distance(copy, P), similar_tolerance) << "round " << round;
    }
  }
}

TEST(TurningDistance, CollinearVerticesChangeNothing) {
  std::mt19937 random(12);
  for (int round = 0; round < 20; ++round) {
    const Polygon_2d P = counterclockwise(random_star_polygon(random));
    Polygon_2d refined;
    for (std::size_t v = 0; v < P.size(); ++v) {
      const Point_2d& p = P[v];
      const Point_2d& q = P[(v + 1) % P.size()];
      refined.push_back(p);
      refined.push_back({0.5 * (p.x + q.x), 0.5 * (p.y + q.y)});
    }
    EXPECT_LE(turning_function_distance(P, refined), similar_tolerance) << "round " << round;
  }
}

// ---------------------------------------------------------------------------
// The distance: properties on random polygons

TEST(TurningDistance, FastMatchesBruteForce) {
  std::mt19937 random(1);
  for (int round = 0; round < 400; ++round) {
    const Polygon_2d P = random_star_polygon(random);
    const Polygon_2d Q = random_star_polygon(random);
    const Turning_distance_result fast = turning_function_distance_details(P, Q);
    const Turning_distance_result slow = polyblend::testing::turning_function_distance_brute_force(P, Q);
    EXPECT_GE(fast.distance, 0.0);
    EXPECT_NEAR(fast.distance, slow.distance, 1e-9) << "round " << round;
  }
}

TEST(TurningDistance, FastMatchesBruteForceForNearlySimilarShapes) {
  // Small distances are a small difference of large integrals: the sweep must
  // still rank nearby shifts correctly.
  std::mt19937 random(10);
  for (int round = 0; round < 100; ++round) {
    const Polygon_2d P = random_star_polygon(random, 3, 60);
    Polygon_2d Q = P;
    for (Point_2d& q : Q) q = {q.x + 1e-9 * (uniform(random) - 0.5), q.y + 1e-9 * (uniform(random) - 0.5)};
    const double fast = turning_function_distance(P, Q);
    const double slow = polyblend::testing::turning_function_distance_brute_force(P, Q).distance;
    EXPECT_LT(fast, 1e-3) << "round " << round;
    EXPECT_NEAR(fast, slow, 1e-9) << "round " << round;
  }
}

TEST(TurningDistance, FastMatchesBruteForceOverManyBlocksOfEvents) {
  // Tens of thousands of critical shifts, which the sweep sorts in several
  // blocks. When the breakpoints of both polygons crowd, so do the shifts, and
  // the largest pair overflows blocks, which the sweep must then split.
  struct Round {
    std::size_t m, n;
    bool crowd;
  };
  std::mt19937 random(2);
  for (const Round& round :
       {Round{160, 130, false}, Round{150, 140, false}, Round{160, 130, true}, Round{300, 280, true}}) {
    const auto make = [&](std::size_t size) {
      return round.crowd ? crowded_star_polygon(size, random) : star_polygon(size, random);
    };
    const Polygon_2d P = make(round.m);
    const Polygon_2d Q = make(round.n);
    const Turning_distance_result fast = turning_function_distance_details(P, Q);
    const Turning_distance_result slow = polyblend::testing::turning_function_distance_brute_force(P, Q);
    EXPECT_NEAR(fast.distance, slow.distance, 1e-9) << round.m << " x " << round.n;
    EXPECT_NEAR(turning_function_distance(Q, P), slow.distance, 1e-9) << round.m << " x " << round.n;
  }
}

TEST(TurningDistance, Symmetric) {
  std::mt19937 random(3);
  for (int round = 0; round < 200; ++round) {
    const Polygon_2d P = random_star_polygon(random);
    const Polygon_2d Q = random_star_polygon(random);
    EXPECT_NEAR(turning_function_distance(P, Q), turning_function_distance(Q, P), 1e-9) << "round " << round;
  }
}

TEST(TurningDistance, TriangleInequality) {
  std::mt19937 random(4);
  for (int round = 0; round < 100; ++round) {
    const Polygon_2d P = random_star_polygon(random);
    const Polygon_2d Q = random_star_polygon(random);
    const Polygon_2d R = random_star_polygon(random);
    EXPECT_LE(turning_function_distance(P, R), turning_function_distance(P, Q) + turning_function_distance(Q, R) + 1e-9)
        << "round " << round;
  }
}

TEST(TurningDistance, ShiftAndRotationReproduceTheDistance) {
  std::mt19937 random(5);
  for (int round = 0; round < 100; ++round) {
    const Polygon_2d P = random_star_polygon(random);
    const Polygon_2d Q = random_star_polygon(random);
    const Turning_distance_result r = turning_function_distance_details(P, Q);
    EXPECT_GE(r.shift, 0.0);
    EXPECT_LT(r.shift, 1.0);
    EXPECT_NEAR(turning_function_distance_at(P, Q, r.shift, r.rotation), r.distance, 1e-12);
    EXPECT_NEAR(objective_by_midpoints(P, Q, r.shift, r.rotation), r.distance, 1e-12);
    // Nearby shifts and rotations are no better.
    for (double step : {-1e-3, 1e-3}) {
      EXPECT_GE(turning_function_distance_at(P, Q, r.shift + step, r.rotation), r.distance - 1e-12);
      EXPECT_GE(turning_function_distance_at(P, Q, r.shift, r.rotation + step), r.distance - 1e-12);
    }
  }
}

TEST(TurningDistance, NoShiftBeatsTheMinimum) {
  std::mt19937 random(6);
  for (int round = 0; round < 50; ++round) {
    const Polygon_2d P = random_star_polygon(random);
    const Polygon_2d Q = random_star_polygon(random);
    const double distance = turning_function_distance(P, Q);
    for (int sample = 0; sample < 200; ++sample)
      EXPECT_GE(best_objective_by_midpoints(P, Q, uniform(random)), distance - 1e-12) << "round " << round;
  }
}

TEST(TurningDistance, ShiftAndRotationMoveP) {
  // Restarting P at the point `shift` of its perimeter and rotating it by
  // `rotation` gives a polygon that matches Q with no further shift, and with
  // no further rotation up to whole turns (Theta starts in (-pi, pi]).
  std::mt19937 random(7);
  for (int round = 0; round < 100; ++round) {
    const Polygon_2d P = counterclockwise(random_star_polygon(random));
    const Polygon_2d Q = random_star_polygon(random);
    const Turning_distance_result r = turning_function_distance_details(P, Q);
    const Polygon_2d moved = rotated(restarted_at_fraction(P, r.shift), r.rotation);
    double best = std::numeric_limits<double>::infinity();
    for (int turns = -3; turns <= 3; ++turns)
      best = std::min(best, turning_function_distance_at(moved, Q, 0.0, 2.0 * pi * turns));
    EXPECT_NEAR(best, r.distance, 1e-9) << "round " << round;
  }
}

// ---------------------------------------------------------------------------
// turning_function_distance_at, the generic overload, errors

TEST(TurningDistanceAt, MatchesTheIntegralAtAnyShift) {
  std::mt19937 random(8);
  for (int round = 0; round < 50; ++round) {
    const Polygon_2d P = random_star_polygon(random);
    const Polygon_2d Q = random_star_polygon(random);
    const double shift = 4.0 * uniform(random) - 2.0;
    const double rotation = 20.0 * uniform(random) - 10.0;
    EXPECT_NEAR(turning_function_distance_at(P, Q, shift, rotation), objective_by_midpoints(P, Q, shift, rotation),
                1e-12);
    // A whole lap of the shift is a whole turn of the rotation.
    EXPECT_NEAR(turning_function_distance_at(P, Q, shift + 1.0, rotation - 2.0 * pi),
                turning_function_distance_at(P, Q, shift, rotation), 1e-12);
  }
}

TEST(TurningDistanceAt, RefusesNonFiniteParameters) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(turning_function_distance_at(unit_square, unit_square, inf, 0.0), Invalid_input);
  EXPECT_THROW(turning_function_distance_at(unit_square, unit_square, 0.0, std::nan("")), Invalid_input);
}

// On turning functions, at a shift in [0, 1): the objective minimised over
// the rotation, so the distance at the best shift and never below it
// elsewhere (the upper bound that d_max's search uses).
TEST(TurningDistanceAt, OnTurningFunctionsBoundsTheDistanceFromAbove) {
  std::mt19937 random(9);
  for (int round = 0; round < 30; ++round) {
    const Polygon_2d P = random_star_polygon(random);
    const Polygon_2d Q = random_star_polygon(random);
    const Turning_function fP = turning_function(P), fQ = turning_function(Q);
    const Turning_distance_result r = turning_function_distance_details(P, Q);
    EXPECT_NEAR(turning_function_distance_at(fP, fQ, r.shift), r.distance, 1e-12);
    for (int sample = 0; sample < 50; ++sample) {
      const double shift = uniform(random);
      EXPECT_GE(turning_function_distance_at(fP, fQ, shift), r.distance - 1e-12);
      EXPECT_NEAR(turning_function_distance_at(fP, fQ, shift), best_objective_by_midpoints(P, Q, shift), 1e-9);
    }
  }
  const Turning_function square = turning_function(unit_square);
  EXPECT_THROW(turning_function_distance_at(square, square, 1.0), Invalid_input);
  EXPECT_THROW(turning_function_distance_at(square, square, -0.25), Invalid_input);
  EXPECT_THROW(turning_function_distance_at(square, square, std::nan("")), Invalid_input);
}

TEST(TurningDistance, AcceptsAnyPointRange) {
  struct Point {
    float u, v;
  };
  const std::list<Point> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::list<Point> rectangle = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  auto to_point_2d = [](const Point& p) { return Point_2d{p.u, p.v}; };
  const Polygon_2d rectangle_2d = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_EQ(turning_function_distance(square, rectangle, to_point_2d),
            turning_function_distance(unit_square, rectangle_2d));
  EXPECT_GT(turning_function_distance(square, rectangle, to_point_2d), 0.1);
}

TEST(TurningDistance, ErrorsNameTheShape) {
  const Polygon_2d degenerate = {{0, 0}, {1, 0}, {2, 0}};
  try {
    turning_function_distance(unit_square, degenerate);
    ADD_FAILURE() << "no Invalid_input thrown";
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.shape(), 1u);
  }
  try {
    polyblend::testing::turning_function_distance_brute_force(degenerate, unit_square);
    ADD_FAILURE() << "no Invalid_input thrown";
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.shape(), 0u);
  }
}

// Over 2^16 critical shifts the distance sweeps only the intervals of shifts
// that a grid, evaluated by FFT, could not rule out; the full sweep over all
// of them is the reference. Smooth outlines, rough ones, random stars, nearly
// similar copies and crowded breakpoints, of 260 to 1,500 vertices.
TEST(TurningDistance, GridPrunedSweepMatchesTheFullSweep) {
  std::mt19937 random(18);
  struct Pair {
    Polygon_2d P, Q;
    const char* kind;
  };
  std::vector<Pair> pairs;
  for (std::size_t n : {300, 700, 1500}) {
    for (double roughness : {0.05, 0.3, 0.8})
      pairs.push_back({smooth_outline(n, roughness, random), smooth_outline(n - 40, roughness, random), "smooth"});
    pairs.push_back({star_polygon(n, random), star_polygon(n + 17, random), "star"});
  }
  for (int k = 0; k < 3; ++k) {
    const Polygon_2d P = smooth_outline(600, 0.3, random);
    Polygon_2d Q = P;
    for (Point_2d& q : Q) q = {q.x + 1e-7 * (uniform(random) - 0.5), q.y + 1e-7 * (uniform(random) - 0.5)};
    pairs.push_back({P, Q, "nearly similar"});
  }
  pairs.push_back({crowded_star_polygon(400, random), crowded_star_polygon(300, random), "crowded"});
  std::size_t pruned = 0;
  for (const Pair& pair : pairs) {
    const Turning_distance_result fast = turning_function_distance_details(pair.P, pair.Q);
    const Turning_distance_result full = polyblend::testing::turning_function_distance_full_sweep(pair.P, pair.Q);
    const std::string name =
        std::string(pair.kind) + " " + std::to_string(pair.P.size()) + " x " + std::to_string(pair.Q.size());
    EXPECT_NEAR(fast.distance, full.distance, 1e-9) << name;
    EXPECT_NEAR(turning_function_distance(pair.Q, pair.P), full.distance, 1e-9) << name;
    EXPECT_NEAR(turning_function_distance_at(pair.P, pair.Q, fast.shift, fast.rotation), fast.distance, 1e-9) << name;
    const double share = polyblend::testing::turning_function_share_swept(pair.P, pair.Q);
    pruned += share < 0.01;
    if (std::string(pair.kind) == "smooth") EXPECT_LT(share, 0.01) << name;
  }
  std::printf("[ info     ] %zu of %zu pairs swept under 1%% of the shifts\n", pruned, pairs.size());
}

// Below 2^16 critical shifts every shift is swept.
TEST(TurningDistance, SmallPairsSweepEveryShift) {
  std::mt19937 random(19);
  EXPECT_EQ(polyblend::testing::turning_function_share_swept(smooth_outline(200, 0.3, random),
                                                             smooth_outline(300, 0.3, random)),
            1.0);
}
