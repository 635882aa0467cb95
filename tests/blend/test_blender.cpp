// Tests of Numeric_hierarchy, the triangle blend, Blender and linear_blend on
// hierarchies written by hand or by a simple removal pattern.
#include "allocation_counter.h"
#include "test_geometry.h"

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/numbers.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include "blend/blend_triangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

namespace {

using namespace polyblend;
using namespace polyblend_test;

// ---- geometry helpers -------------------------------------------------------

Point_2d rotated(const Point_2d& p, double angle) { return polyblend_test::rotated(p, {0, 0}, angle); }

// The polygon scaled, then rotated about the origin, then shifted.
Polygon_2d transformed(const Polygon_2d& polygon, double angle, double scale, const Point_2d& shift) {
  Polygon_2d out;
  for (const Point_2d& p : polygon) {
    const Point_2d r = rotated({scale * p.x, scale * p.y}, angle);
    out.push_back({r.x + shift.x, r.y + shift.y});
  }
  return out;
}

double diameter(const Polygon_2d& polygon) {
  double d = 0;
  for (const Point_2d& a : polygon)
    for (const Point_2d& b : polygon) d = std::max(d, distance(a, b));
  return d;
}

bool all_finite(const Polygon_2d& polygon) {
  return std::all_of(polygon.begin(), polygon.end(),
                     [](const Point_2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); });
}

double direction(const Point_2d& from, const Point_2d& to) { return std::atan2(to.y - from.y, to.x - from.x); }

// ---- shapes (all CCW) -------------------------------------------------------

// A wavy star: no two vertices collinear with a third by accident.
Polygon_2d star(std::size_t n) {
  Polygon_2d out;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n;
    const double r = 1 + 0.3 * std::sin(3 * a) + 0.15 * std::cos(7 * a + 1);
    out.push_back({r * std::cos(a) + 0.2, r * std::sin(a) - 0.1});
  }
  return out;
}

// n points evenly along the boundary of a 2 x 1 rectangle: long collinear runs.
Polygon_2d sampled_rectangle(std::size_t n) {
  Polygon_2d out;
  const double perimeter = 6;
  for (std::size_t i = 0; i < n; ++i) {
    double s = perimeter * i / n;
    if (s < 2)
      out.push_back({s, 0});
    else if ((s -= 2) < 1)
      out.push_back({2, s});
    else if ((s -= 1) < 2)
      out.push_back({2 - s, 1});
    else
      out.push_back({0, 1 - (s - 2)});
  }
  return out;
}

Polygon_2d ellipse(std::size_t n) {
  Polygon_2d out;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n + 0.3;
    out.push_back({3 * std::cos(a) - 5, 0.7 * std::sin(a) + 4});
  }
  return out;
}

Polygon_2d mirrored(const Polygon_2d& polygon) {
  Polygon_2d out;
  for (const Point_2d& p : polygon) out.push_back({-p.x, p.y});
  return out;
}

// ---- hierarchies --------------------------------------------------------------

// Level by level, remove every other alive vertex (never two adjacent ones);
// with `insert`, first insert a vertex before the last alive one, so that
// inserted vertices take part in later levels.
std::vector<Hierarchy_event> alternating_events(std::size_t n, bool insert) {
  std::vector<Hierarchy_event> events;
  std::vector<Vertex_id> alive;
  for (std::size_t i = 0; i < n; ++i) alive.push_back(static_cast<Vertex_id>(i));
  Vertex_id next_id = static_cast<Vertex_id>(n);
  for (int level = 1; alive.size() > 3; ++level) {
    if (insert && alive.size() > 4) {
      events.push_back(Hierarchy_event::insertion(next_id, alive[alive.size() - 2], alive.back(), level));
      alive.insert(alive.end() - 1, next_id++);
    }
    std::vector<Vertex_id> kept;
    std::size_t remaining = alive.size();
    for (std::size_t i = 0; i < alive.size(); ++i) {
      if (i % 2 == 1 && i + 1 < alive.size() && remaining > 3) {
        events.push_back(Hierarchy_event::removal(alive[i], level));
        --remaining;
      } else {
        kept.push_back(alive[i]);
      }
    }
    alive = kept;
  }
  return events;
}

// Appends to every shape the points of the inserted vertices: the midpoints
// of their neighbours at insertion.
std::vector<Polygon_2d> with_inserted_points(std::vector<Polygon_2d> shapes,
                                             const std::vector<Hierarchy_event>& events) {
  for (const Hierarchy_event& e : events)
    if (e.kind == Hierarchy_event::Kind::insert)
      for (Polygon_2d& shape : shapes) {
        const Point_2d a = shape[e.after], b = shape[e.before];
        shape.push_back({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
      }
  return shapes;
}

Numeric_hierarchy alternating_hierarchy(const std::vector<Polygon_2d>& shapes, bool insert = true) {
  const std::vector<Hierarchy_event> events = alternating_events(shapes.front().size(), insert);
  return Numeric_hierarchy(derive_topology(shapes.front().size(), events), with_inserted_points(shapes, events));
}

// A pentagon, written by hand: vertex 5 is inserted on edge (0, 1); level 1
// removes 1 and 3, which share the base vertex 2; level 2 removes 5; the root
// is (0, 2, 4). Triangles: 0 = (5, 1, 2) L1 parent 2; 1 = (2, 3, 4) L1 parent
// root; 2 = (0, 5, 2) L2 parent root; 3 = root, detail 0, base 4 -> 2, L3.
std::vector<Hierarchy_event> pentagon_events() {
  return {Hierarchy_event::insertion(5, 0, 1, 1), Hierarchy_event::removal(1, 1), Hierarchy_event::removal(3, 1),
          Hierarchy_event::removal(5, 2)};
}

std::vector<Polygon_2d> pentagon_shapes() {
  Polygon_2d regular, bent;
  for (int i = 0; i < 5; ++i) regular.push_back({std::cos(2 * pi * i / 5), std::sin(2 * pi * i / 5)});
  bent = {{2, 0.5}, {1.2, 1.9}, {-0.5, 1.3}, {-1.4, -0.2}, {0.6, -1.5}};
  return with_inserted_points({regular, bent}, pentagon_events());
}

Numeric_hierarchy pentagon_hierarchy() {
  return Numeric_hierarchy(derive_topology(5, pentagon_events()), pentagon_shapes());
}

// The shapes of `h` restricted to the input vertices.
Polygon_2d input_points(const Numeric_hierarchy& h, std::size_t s) {
  const Polygon_2d& p = h.points(s);
  return Polygon_2d(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(h.input_vertex_count()));
}

std::vector<double> unit_weights(std::size_t n, std::size_t s) {
  std::vector<double> w(n, 0.0);
  w[s] = 1.0;
  return w;
}

// ---- Numeric_hierarchy --------------------------------------------------------

TEST(NumericHierarchy, StoresTrianglesRootFirstThenLevelsDescending) {
  const Numeric_hierarchy h = pentagon_hierarchy();
  EXPECT_EQ(h.reconstruction_order(), (std::vector<std::size_t>{3, 2, 1, 0}));
  for (std::size_t k = 0; k < h.triangle_count(); ++k) EXPECT_EQ(h.slot(h.reconstruction_order()[k]), k);

  const Numeric_hierarchy big = alternating_hierarchy({star(57)});
  const std::vector<Hierarchy_triangle>& triangles = big.topology().triangles();
  const std::vector<std::size_t>& order = big.reconstruction_order();
  EXPECT_EQ(order.front(), big.topology().root());
  for (std::size_t k = 1; k < order.size(); ++k) {
    EXPECT_GE(triangles[order[k - 1]].level, triangles[order[k]].level);
    EXPECT_LT(big.slot(triangles[order[k]].parent), k) << "a parent comes before its child";
  }
}

TEST(NumericHierarchy, MeasuresEveryTriangleInEveryShape) {
  const Numeric_hierarchy h = pentagon_hierarchy();
  const std::vector<Hierarchy_triangle>& triangles = h.topology().triangles();
  for (std::size_t s = 0; s < h.shape_count(); ++s)
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const Polygon_2d& p = h.points(s);
      const Hierarchy_triangle& tri = triangles[t];
      const Point_2d u = p[tri.base[0]], v = p[tri.detail], w = p[tri.base[1]];
      EXPECT_NEAR(h.base_length(t, s), distance(u, w), 1e-14);
      EXPECT_NEAR(h.leg_p(t, s), distance(u, v), 1e-14);
      EXPECT_NEAR(h.leg_q(t, s), distance(w, v), 1e-14);
      EXPECT_EQ(h.apex_left(t, s), (w.x - u.x) * (v.y - u.y) - (w.y - u.y) * (v.x - u.x) >= 0);
      double reference = 0;
      if (tri.parent != Hierarchy_triangle::no_parent) {
        const Hierarchy_triangle& parent = triangles[tri.parent];
        reference = direction(p[parent.base[0]], p[parent.base[1]]);
      }
      // Equal modulo 2 pi; the range check below settles the representative
      // (triangle 1's base is its parent's reversed: exactly pi).
      EXPECT_NEAR(std::remainder(h.relative_angle(t, s) - (direction(u, w) - reference), 2 * pi), 0.0, 1e-14)
          << "triangle " << t << " shape " << s;
      EXPECT_GT(h.relative_angle(t, s), -pi);
      EXPECT_LE(h.relative_angle(t, s), pi);
    }
  EXPECT_NEAR(h.root_base_midpoint(1).x, 0.5 * (h.points(1)[4].x + h.points(1)[2].x), 1e-15);
  EXPECT_NEAR(h.root_base_midpoint(1).y, 0.5 * (h.points(1)[4].y + h.points(1)[2].y), 1e-15);
}

TEST(NumericHierarchy, CollinearApexCountsAsLeft) {
  const Polygon_2d collinear_square = {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Hierarchy_event> events = {Hierarchy_event::removal(1, 1), Hierarchy_event::removal(3, 1)};
  const Numeric_hierarchy h(derive_topology(5, events), {collinear_square});
  EXPECT_TRUE(h.apex_left(0, 0));
  EXPECT_EQ(h.leg_p(0, 0) + h.leg_q(0, 0), h.base_length(0, 0));
}

TEST(NumericHierarchy, RefusesMismatchedOrNonFinitePoints) {
  const Hierarchy_topology topology = derive_topology(5, pentagon_events());
  const auto make = [&](std::vector<Polygon_2d> points) { return Numeric_hierarchy(topology, std::move(points)); };
  const std::vector<Polygon_2d> shapes = pentagon_shapes();
  EXPECT_THROW(make({}), Invalid_input);

  std::vector<Polygon_2d> short_shape = shapes;
  short_shape[1].pop_back();  // the inserted vertex is missing
  try {
    make(short_shape);
    ADD_FAILURE() << "a shape without its inserted vertex was accepted";
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.shape(), 1u);
    EXPECT_NE(e.reason().find("6 vertices"), std::string::npos) << e.what();
  }

  std::vector<Polygon_2d> nan_shape = shapes;
  nan_shape[0][3].y = std::numeric_limits<double>::quiet_NaN();
  try {
    make(nan_shape);
    ADD_FAILURE() << "a NaN coordinate was accepted";
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.shape(), 0u);
    EXPECT_EQ(e.vertex(), 3u);
  }
  std::vector<Polygon_2d> infinite_shape = shapes;
  infinite_shape[1][5].x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(make(infinite_shape), Invalid_input);
}

TEST(NumericHierarchy, RefusesAnInconsistentTopology) {
  const Hierarchy_topology good = derive_topology(5, pentagon_events());
  std::vector<Hierarchy_triangle> triangles = good.triangles();
  triangles[0].parent = 1;  // a parent at the same level
  const Hierarchy_topology bad(5, 6, good.events(), triangles);
  EXPECT_THROW(Numeric_hierarchy(bad, pentagon_shapes()), Invalid_input);
  triangles = good.triangles();
  triangles[1].detail = 9;
  EXPECT_THROW(Numeric_hierarchy(Hierarchy_topology(5, 6, good.events(), triangles), pentagon_shapes()), Invalid_input);
  EXPECT_THROW(Numeric_hierarchy(Hierarchy_topology(5, 6, good.events(), {}), pentagon_shapes()), Invalid_input);
}

// ---- the triangle blend alone ---------------------------------------------------

// The per-shape columns of one triangle measured in several shapes.
struct Columns {
  std::vector<double> at_apex, at_start, at_end, angle;
  std::vector<unsigned char> left;
  explicit Columns(const std::vector<std::array<Point_2d, 3>>& triangles) {
    for (const std::array<Point_2d, 3>& t : triangles) {
      const internal::Triangle_measure m = internal::measure_triangle(t[0], t[1], t[2]);
      at_apex.push_back(m.at_apex);
      at_start.push_back(m.at_start);
      at_end.push_back(m.at_end);
      angle.push_back(m.base_angle);
      left.push_back(m.apex_left ? 1 : 0);
    }
  }
};

using Blended_triangle = internal::Blended<double>;

// The paper's blend of the triangles of `n` shapes with the normalised
// weights `w`, one triangle at a time, as the Blender's lanes blend two.
Blended_triangle blend_triangle(std::size_t n, const double* w, const Columns& c) {
  const auto sample = [&](std::size_t s) {
    return internal::Shape_sample<double, bool>{w[s],          c.left[s] != 0, c.at_apex[s],
                                                c.at_start[s], c.at_end[s],    c.angle[s]};
  };
  return internal::blend_samples(n, sample, c.angle[internal::heaviest_shape(n, w)]);
}

TEST(TriangleBlend, OneShapeGivesItsOwnTriangleEvenWhenFlat) {
  // u, v, w with base u -> w from (-1, 0) to (1, 0); apexes from clearly
  // inside to 1e-13 off the line, on it, and beyond an end of the base.
  const std::vector<Point_2d> apexes = {{0.3, 0.8}, {-0.2, 1e-13}, {0.5, 0.0}, {1.7, 1e-12}, {-3, -2}, {0.25, -1e-9}};
  for (const Point_2d& v : apexes) {
    const Columns c({{{{-1, 0}, v, {1, 0}}}});
    const double one = 1.0;
    const Blended_triangle b = blend_triangle(1, &one, c);
    EXPECT_NEAR(b.shape.base, 2.0, 1e-15);
    EXPECT_NEAR(b.shape.apex.x, v.x, 4e-16 * (1 + std::abs(v.x))) << v.x << " " << v.y;
    EXPECT_NEAR(b.shape.apex.y, v.y, 4e-16 * (1 + std::abs(v.y)) + 1e-3 * std::abs(v.y)) << v.x << " " << v.y;
    EXPECT_EQ(b.angle, 0.0);
  }
}

TEST(TriangleBlend, MirroredApexPassesThroughTheBaseLine) {
  // The same triangle with its apex left (above) and right (below) of the base.
  const Columns c({{{{-1, 0}, {0.4, 1.5}, {1, 0}}}, {{{-1, 0}, {0.4, -1.5}, {1, 0}}}});
  double previous_y = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    const double w[2] = {1 - t, t};
    const Blended_triangle b = blend_triangle(2, w, c);
    EXPECT_LT(b.shape.apex.y, previous_y) << "t = " << t;
    EXPECT_NEAR(b.shape.apex.y, 1.5 * (1 - 2 * t), 1e-14);
    EXPECT_NEAR(b.shape.apex.x, 0.4, 1e-14) << "the apex moves straight through the base line";
    EXPECT_NEAR(b.shape.base, 2.0, 1e-14);
    previous_y = b.shape.apex.y;
  }
  const double half[2] = {0.5, 0.5};
  EXPECT_NEAR(blend_triangle(2, half, c).shape.apex.y, 0.0, 1e-15);
}

TEST(TriangleBlend, EdgeLengthsAreAveragedWithinASideGroup) {
  const Columns c({{{{-1, 0}, {0, 1}, {1, 0}}}, {{{-2, 0}, {1, 3}, {2, 0}}}});
  const double w[2] = {0.25, 0.75};
  const Blended_triangle b = blend_triangle(2, w, c);
  const double base = 0.25 * 2 + 0.75 * 4;
  const double p = 0.25 * std::sqrt(2.0) + 0.75 * std::hypot(3.0, 3.0);
  const double q = 0.25 * std::sqrt(2.0) + 0.75 * std::hypot(1.0, 3.0);
  EXPECT_NEAR(b.shape.base, base, 1e-14);
  EXPECT_NEAR(std::hypot(b.shape.apex.x + base / 2, b.shape.apex.y), p, 1e-14);
  EXPECT_NEAR(std::hypot(b.shape.apex.x - base / 2, b.shape.apex.y), q, 1e-14);
  EXPECT_GT(b.shape.apex.y, 0);
}

TEST(TriangleBlend, AnglesNearPiDoNotCancel) {
  // Base directions -pi + 0.01 and pi - 0.01: nearly the same direction.
  const Columns c({{{{0.5, 0.005}, {0, 1}, {-0.5, -0.005}}}, {{{0.5, -0.005}, {0, -1}, {-0.5, 0.005}}}});
  const double w[2] = {0.5, 0.5};
  const double angle = blend_triangle(2, w, c).angle;
  EXPECT_NEAR(std::abs(angle), pi, 1e-12) << "the naive mean would be 0";
  const double w2[2] = {0.25, 0.75};  // ref = shape 1, at pi - 0.01
  EXPECT_NEAR(blend_triangle(2, w2, c).angle, c.angle[1] + 0.25 * (c.angle[0] - c.angle[1] + 2 * pi), 1e-12);
}

// ---- Blender ----------------------------------------------------------------------

TEST(Blender, UnitWeightsReproduceEachShape) {
  const std::size_t n = 60;
  const std::vector<Polygon_2d> shapes = {star(n), sampled_rectangle(n), ellipse(n)};
  for (bool insert : {false, true}) {
    const Numeric_hierarchy h = alternating_hierarchy(shapes, insert);
    Blender blender(h);
    for (std::size_t s = 0; s < shapes.size(); ++s)
      for (bool scaling : {false, true}) {
        const Polygon_2d& out = blender.blend(unit_weights(3, s), scaling);
        EXPECT_LE(max_distance(out, shapes[s]), 1e-9 * diameter(shapes[s]))
            << "shape " << s << (insert ? " with" : " without") << " insertions, scaling " << scaling;
      }
    // Weights are normalised: (0, 7, 0) is shape 1.
    EXPECT_LE(max_distance(blender.blend({0, 7, 0}), shapes[1]), 1e-9 * diameter(shapes[1]));
  }
  const Numeric_hierarchy pentagon = pentagon_hierarchy();
  for (std::size_t s = 0; s < 2; ++s) {
    const Polygon_2d expected = input_points(pentagon, s);
    EXPECT_LE(max_distance(blend(pentagon, unit_weights(2, s)), expected), 1e-12);
  }
}

// A Blender keeps its own copy of the hierarchy, which shares the data: one
// set up from a temporary, and Blenders kept with their hierarchies in a
// vector that grows (and moves them), blend as one from a lasting hierarchy.
TEST(Blender, OwnsWhatItBlends) {
  const std::vector<Polygon_2d> shapes = {star(40), ellipse(40)};
  const Numeric_hierarchy h = alternating_hierarchy(shapes, true);
  const std::vector<double> weights{0.3, 0.7};
  const Polygon_2d expected = Blender(h).blend(weights);
  Blender from_temporary(alternating_hierarchy(shapes, true));
  EXPECT_EQ(from_temporary.blend(weights), expected);
  struct Kept {
    Numeric_hierarchy hierarchy;
    Blender blender;
  };
  std::vector<Kept> kept;
  for (int i = 0; i < 17; ++i) kept.push_back({h, Blender(h)});
  for (Kept& k : kept) {
    EXPECT_EQ(k.blender.blend(weights), expected);
    EXPECT_EQ(k.blender.hierarchy().triangle_count(), h.triangle_count());
  }
  Blender moved = std::move(kept.front().blender);
  EXPECT_EQ(moved.blend(weights), expected);
}

TEST(Blender, EveryLevelOfAUnitWeightBlendIsThatShapesLevel) {
  const Numeric_hierarchy h = alternating_hierarchy({star(40), ellipse(40)});
  Blender blender(h);
  const Triangle_weights w = Triangle_weights::uniform(h, {0, 1});
  const double tolerance = 1e-9 * diameter(h.points(1));
  for (int level = 0; level <= h.level_count(); ++level) {
    const Level_polygon lp = blender.blend_level(w, level);
    EXPECT_EQ(lp.level, level);
    ASSERT_EQ(lp.ids, h.topology().polygon_at_level(level));
    for (std::size_t i = 0; i < lp.ids.size(); ++i)
      EXPECT_LE(distance(lp.points[i], h.points(1)[lp.ids[i]]), tolerance)
          << "level " << level << " vertex " << lp.ids[i];
  }
  EXPECT_EQ(blender.blend_level(w, h.level_count()).ids.size(), 3u);
  const Level_polygon finest = blender.blend_level(w, 0);
  EXPECT_EQ(finest.points, blender.blend(w));
  EXPECT_THROW(blender.blend_level(w, -1), Invalid_input);
  EXPECT_THROW(blender.blend_level(w, h.level_count() + 1), Invalid_input);
}

// The reconstruction rules one by one on the hand-written pentagon, through the trace.
TEST(Blender, ReconstructionFollowsThePlacementRules) {
  const Numeric_hierarchy h = pentagon_hierarchy();
  // The paper's placement leaves the output where the reconstruction put it.
  Blender_options paper_placement;
  paper_placement.placement = Placement::paper;
  Blender blender(h, paper_placement);
  const Triangle_weights w = Triangle_weights::uniform(h, {0.5, 0.5}, 0.5);
  const Level_polygon level1 = blender.blend_level(w, 1);  // positions before level 1 is placed
  Blend_trace trace;
  const Polygon_2d out = blender.blend(w, trace);
  ASSERT_EQ(trace.triangles.size(), 4u);
  const Placed_triangle &root = trace.triangles[0], &t2 = trace.triangles[1], &t1 = trace.triangles[2],
                        &t0 = trace.triangles[3];
  EXPECT_EQ(root.triangle, 3u);
  EXPECT_EQ(t2.triangle, 2u);
  EXPECT_EQ(t1.triangle, 1u);
  EXPECT_EQ(t0.triangle, 0u);

  // The root: base midpoint at the weighted mean of the shapes' root base
  // midpoints, direction the blended angle (ref = shape 0 on the tie).
  const Point_2d m0 = h.root_base_midpoint(0), m1 = h.root_base_midpoint(1);
  EXPECT_NEAR(0.5 * (root.base[0].x + root.base[1].x), 0.5 * (m0.x + m1.x), 1e-15);
  EXPECT_NEAR(0.5 * (root.base[0].y + root.base[1].y), 0.5 * (m0.y + m1.y), 1e-15);
  const auto blended_angle = [&](std::size_t t) {
    const double a0 = h.relative_angle(t, 0), a1 = h.relative_angle(t, 1);
    return a0 + 0.5 * std::remainder(a1 - a0, 2 * pi);
  };
  const auto placed_direction = [](const Placed_triangle& p) { return direction(p.base[0], p.base[1]); };
  EXPECT_NEAR(std::remainder(placed_direction(root) - blended_angle(3), 2 * pi), 0, 1e-14);

  // A child is turned to its parent's placed base direction plus its blended
  // relative angle: t0's parent is t2, t1's and t2's the root.
  EXPECT_NEAR(std::remainder(placed_direction(t0) - placed_direction(t2) - blended_angle(0), 2 * pi), 0, 1e-13);
  EXPECT_NEAR(std::remainder(placed_direction(t1) - placed_direction(root) - blended_angle(1), 2 * pi), 0, 1e-13);
  EXPECT_NEAR(std::remainder(placed_direction(t2) - placed_direction(root) - blended_angle(2), 2 * pi), 0, 1e-13);

  // e is the current edge between the base vertices: for t0 the level 1
  // positions of 5 and 2; alpha = (1 - w_s) + w_s |e| / b.
  const auto at_level1 = [&](Vertex_id v) {
    return level1.points[std::find(level1.ids.begin(), level1.ids.end(), v) - level1.ids.begin()];
  };
  EXPECT_EQ(t0.edge[0], at_level1(5));
  EXPECT_EQ(t0.edge[1], at_level1(2));
  for (const Placed_triangle* p : {&t0, &t1, &t2}) {
    const double e = distance(p->edge[0], p->edge[1]);
    EXPECT_NEAR(p->alpha, 0.5 + 0.5 * e / p->blended_base, 1e-14);
    EXPECT_NEAR(distance(p->base[0], p->base[1]), p->alpha * p->blended_base, 1e-14);
    EXPECT_NEAR(p->base[0].x + p->base[1].x, p->edge[0].x + p->edge[1].x, 1e-14);
    EXPECT_NEAR(p->base[0].y + p->base[1].y, p->edge[0].y + p->edge[1].y, 1e-14);
  }

  // Detail vertices take the apex; vertex 2, a base vertex of both level 1
  // triangles, becomes the mean of its level 1 position and both placements.
  EXPECT_EQ(out[1], t0.apex);
  EXPECT_EQ(out[3], t1.apex);
  const Point_2d p2 = at_level1(2);
  EXPECT_NEAR(out[2].x, (p2.x + t0.base[1].x + t1.base[0].x) / 3, 1e-14);
  EXPECT_NEAR(out[2].y, (p2.y + t0.base[1].y + t1.base[0].y) / 3, 1e-14);
  // Vertex 4 is a base vertex of t1 only.
  const Point_2d p4 = at_level1(4);
  EXPECT_NEAR(out[4].x, 0.5 * (p4.x + t1.base[1].x), 1e-14);
  EXPECT_NEAR(out[4].y, 0.5 * (p4.y + t1.base[1].y), 1e-14);
  // The inserted vertex 5 is gone: the output has the 5 input vertices.
  EXPECT_EQ(out.size(), 5u);
}

TEST(Blender, RigidMotionIsReproducedUpToTranslation) {
  const Polygon_2d shape = star(64);
  const double tolerance = 1e-9 * diameter(shape);
  for (int degrees = 10; degrees <= 180; degrees += 10) {
    const double angle = degrees * pi / 180;
    const Polygon_2d moved = transformed(shape, angle, 1.0, {3.5, -2.25});
    const Numeric_hierarchy h = alternating_hierarchy({shape, moved});
    Blender blender(h);
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const Polygon_2d& out = blender.blend({1 - t, t});
      double d = distance_up_to_translation(out, transformed(shape, t * angle, 1.0, {}));
      if (degrees == 180)  // half a turn either way is the same motion
        d = std::min(d, distance_up_to_translation(out, transformed(shape, -t * angle, 1.0, {})));
      EXPECT_LE(d, tolerance) << degrees << " degrees, t = " << t;
    }
  }
}

// The default placement turns the blend by the weighted mean of its best
// rotations onto the inputs and puts its centroid at the linear blend's: a
// rotating shape is placed exactly where the rotation about the centroid
// path puts it, and the paper's placement differs from it by a rigid motion.
TEST(Blender, FitPlacementPutsARotatingShapeOnTheCentroidPath) {
  const Polygon_2d shape = star(64);
  const double tolerance = 1e-9 * diameter(shape);
  Blender_options paper_placement;
  paper_placement.placement = Placement::paper;
  for (int degrees : {30, 100, 170}) {
    const double angle = degrees * pi / 180;
    const Polygon_2d moved = transformed(shape, angle, 1.0, {3.5, -2.25});
    const Numeric_hierarchy h = alternating_hierarchy({shape, moved});
    Blender blender(h), paper(h, paper_placement);
    for (double t : {0.0, 0.3, 0.5, 0.9, 1.0}) {
      const Polygon_2d& out = blender.blend({1 - t, t});
      const Polygon_2d turned = transformed(shape, t * angle, 1.0, {});
      const Point_2d mean = centroid(linear_blend(h, {1 - t, t})), c = centroid(turned);
      Polygon_2d expected;
      for (const Point_2d& p : turned) expected.push_back({p.x - c.x + mean.x, p.y - c.y + mean.y});
      EXPECT_LE(max_distance(out, expected), tolerance) << degrees << " degrees, t = " << t;
      const Polygon_2d& unplaced = paper.blend({1 - t, t});
      const Rigid_motion m = rigid_fit(unplaced, out);
      Polygon_2d moved_back;
      for (const Point_2d& p : unplaced) moved_back.push_back(m(p));
      EXPECT_LE(max_distance(moved_back, out), tolerance) << "a rigid motion apart";
    }
  }
}

// Placement::fit_to_linear puts the blend where it fits the linear blend
// best: no rotation is left between them, and it is the default placement
// moved rigidly.
// Seven turned and moved copies of one shape, more than the placement's
// one pass sums at a time (five): the blend is the shape turned by the
// weighted mean of the turns, its centroid on the linear blend's, whether
// the weights come as one row or repeated for every triangle.
TEST(Blender, FitPlacementOfManyTurnedCopiesTurnsByTheMeanTurn) {
  const Polygon_2d shape = star(64);
  const double tolerance = 1e-9 * diameter(shape);
  const double turns[] = {-0.6, -0.35, 0.0, 0.2, 0.45, 0.7, 1.0};
  std::vector<Polygon_2d> copies;
  for (std::size_t s = 0; s < 7; ++s) copies.push_back(transformed(shape, turns[s], 1.0, {1.5 * s, -0.75 * s * s}));
  const Numeric_hierarchy h = alternating_hierarchy(copies);
  Blender blender(h);
  for (const std::vector<double>& w :
       {std::vector<double>{1, 1, 1, 1, 1, 1, 1}, std::vector<double>{0.1, 0.05, 0.3, 0.05, 0.1, 0.15, 0.25},
        std::vector<double>{0, 0, 0, 0, 0, 0.5, 0.5}}) {
    double sum = 0, turn = 0;
    for (std::size_t s = 0; s < w.size(); ++s) sum += w[s], turn += w[s] * turns[s];
    const Polygon_2d turned = transformed(shape, turn / sum, 1.0, {});
    const Point_2d mean = centroid(linear_blend(h, w)), c = centroid(turned);
    Polygon_2d expected;
    for (const Point_2d& p : turned) expected.push_back({p.x - c.x + mean.x, p.y - c.y + mean.y});
    EXPECT_LE(max_distance(blender.blend(w), expected), tolerance) << "weights " << w[0] << ", " << w[6];
    EXPECT_LE(max_distance(blender.blend(Triangle_weights::uniform(h, w)), expected), tolerance);
  }
}

TEST(Blender, FitToLinearLeavesNoRotationAgainstTheLinearBlend) {
  const Polygon_2d shape = star(48);
  const Numeric_hierarchy h = alternating_hierarchy({shape, transformed(star(48), 0.9, 1.5, {2, 1})});
  Blender_options to_linear;
  to_linear.placement = Placement::fit_to_linear;
  Blender fitted(h, to_linear), inputs(h);
  for (double t : {0.2, 0.5, 0.7}) {
    const Polygon_2d linear = linear_blend(h, {1 - t, t});
    const Polygon_2d& out = fitted.blend({1 - t, t});
    const Rigid_motion m = rigid_fit(out, linear);
    EXPECT_NEAR(m.angle(), 0.0, 1e-12) << "t = " << t;
    EXPECT_LE(distance(m.from, m.to), 1e-12 * diameter(shape)) << "t = " << t;
    const Polygon_2d& other = inputs.blend({1 - t, t});
    const Rigid_motion apart = rigid_fit(other, out);
    Polygon_2d moved;
    for (const Point_2d& p : other) moved.push_back(apart(p));
    EXPECT_LE(max_distance(moved, out), 1e-9 * diameter(shape)) << "t = " << t;
  }
}

// The frame blend averages the base and the apex's coordinates in the base's
// frame: the blend of two triangles is the linear blend of the triangles laid
// in their frames, so it keeps a weighted mean area, and an apex that crosses
// its base line moves straight and continuously (no side groups).
TEST(TriangleBlend, FrameBlendIsLinearInTheBaseFrame) {
  const Point_2d u{-1, 0}, w{1, 0};
  const Point_2d apexes[] = {{0.4, 1.5}, {0.4, -1.5}, {-2.5, 1e-12}, {3.0, 0.25}};
  for (const Point_2d& a : apexes)
    for (const Point_2d& b : apexes) {
      const internal::Triangle_measure ma = internal::measure_triangle(u, a, w);
      // The second triangle turned by 1 radian and twice as large.
      const Polygon_2d moved = transformed({u, b, w}, 1.0, 2.0, {0.5, -3});
      const internal::Triangle_measure mb = internal::measure_triangle(moved[0], moved[1], moved[2]);
      EXPECT_NEAR(ma.apex_x, a.x, 1e-15);
      EXPECT_NEAR(ma.apex_y, a.y, 1e-15);
      EXPECT_NEAR(mb.apex_x, 2 * b.x, 1e-14);
      EXPECT_NEAR(mb.apex_y, 2 * b.y, 1e-14);
      for (double t : {0.0, 0.25, 0.5, 1.0}) {
        const internal::Frame_sample<double> samples[] = {{1 - t, ma.base, ma.apex_x, ma.apex_y, 0.0},
                                                          {t, mb.base, mb.apex_x, mb.apex_y, 1.0}};
        const Blended_triangle out = internal::blend_frame_samples(
            std::size_t{2}, [&](std::size_t s) { return samples[s]; }, 0.0);
        EXPECT_NEAR(out.shape.base, 2 * (1 - t) + 4 * t, 1e-14);
        EXPECT_NEAR(out.shape.apex.x, (1 - t) * a.x + t * 2 * b.x, 1e-14);
        EXPECT_NEAR(out.shape.apex.y, (1 - t) * a.y + t * 2 * b.y, 1e-14);
        EXPECT_NEAR(out.angle, t, 1e-15);
      }
    }
}

TEST(ShapeMeasures, RigidFitRecoversARigidMotionAndMeasuresTurning) {
  const Polygon_2d shape = star(40);
  for (double angle : {0.0, 0.7, -2.9, pi}) {
    const Polygon_2d moved = transformed(shape, angle, 1.0, {5, -3});
    const Rigid_motion m = rigid_fit(shape, moved);
    EXPECT_NEAR(std::remainder(m.angle() - angle, 2 * pi), 0.0, 1e-12);
    for (std::size_t i = 0; i < shape.size(); ++i) EXPECT_LE(distance(m(shape[i]), moved[i]), 1e-12);
  }
  const Polygon_2d square = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_NEAR(absolute_turning(square), 2 * pi, 1e-15);
  EXPECT_GT(absolute_turning(shape), 2 * pi + 1);  // a star turns back and forth
  EXPECT_DOUBLE_EQ(bounding_box_diagonal(square), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(signed_area(square), 2.0);
  EXPECT_THROW(rigid_fit(square, shape), Invalid_input);
}

TEST(Blender, LinearBlendShrinksARotatingShapeTheHierarchicalOneDoesNot) {
  const Polygon_2d shape = star(64);
  const double area = signed_area(shape);
  for (int degrees = 10; degrees <= 180; degrees += 10) {
    const double angle = degrees * pi / 180;
    const Numeric_hierarchy h = alternating_hierarchy({shape, transformed(shape, angle, 1.0, {3.5, -2.25})});
    const double linear = signed_area(linear_blend(h, {0.5, 0.5})) / area;
    const double hierarchical = signed_area(blend(h, {0.5, 0.5})) / area;
    // (A + R A) / 2 is A scaled by cos(angle / 2): its area by cos^2.
    EXPECT_NEAR(linear, std::pow(std::cos(angle / 2), 2), 1e-9) << degrees << " degrees";
    EXPECT_LT(linear, 0.995) << degrees << " degrees";
    EXPECT_NEAR(hierarchical, 1.0, 1e-9) << degrees << " degrees";
    if (degrees == 90)
      std::printf(
          "[ info     ] rotation by 90 degrees, t = 0.5: linear blend keeps %.1f%% of the area, "
          "hierarchical %.1f%%\n",
          100 * linear, 100 * hierarchical);
  }
}

TEST(Blender, ScaledCopyBlendsToTheIntermediateScale) {
  const Polygon_2d shape = star(48);
  // The copy is scaled by 2 and also turned by 40 degrees and moved, so the
  // blend at (0.5, 0.5) is the shape scaled by 1.5 and turned by 20 degrees.
  const Numeric_hierarchy h = alternating_hierarchy({shape, transformed(shape, 40 * pi / 180, 2.0, {7, 1})});
  const Polygon_2d expected = transformed(shape, 20 * pi / 180, 1.5, {});
  for (bool scaling : {false, true})
    EXPECT_LE(distance_up_to_translation(blend(h, {0.5, 0.5}, scaling), expected), 1e-9 * diameter(expected))
        << "scaling " << scaling;
}

// Two shapes whose edges differ, so that current edges and blended bases differ.
Numeric_hierarchy unlike_pair() {
  const Polygon_2d a = star(50);
  Polygon_2d b = ellipse(50);
  for (Point_2d& p : b) p.x *= 1.0 + 0.2 * std::sin(3 * p.y);
  return alternating_hierarchy({a, b});
}

TEST(Blender, ScalingWeightFitsEachBaseBetweenItsBlendedLengthAndItsEdge) {
  const Numeric_hierarchy h = unlike_pair();
  Blender blender(h);
  for (double ws : {0.0, 0.5, 1.0}) {
    Blend_trace trace;
    blender.blend(Triangle_weights::uniform(h, {0.3, 0.7}, ws), trace);
    ASSERT_EQ(trace.triangles.size(), h.triangle_count());
    std::size_t differing = 0;
    for (std::size_t k = 1; k < trace.triangles.size(); ++k) {
      const Placed_triangle& p = trace.triangles[k];
      const double e = distance(p.edge[0], p.edge[1]), placed = distance(p.base[0], p.base[1]);
      // ws = 1: the length of e; ws = 0: the blended length; between: the mix.
      EXPECT_NEAR(placed, ws * e + (1 - ws) * p.blended_base, 1e-12) << "slot " << k << ", w_s " << ws;
      EXPECT_NEAR(0.5 * (p.base[0].x + p.base[1].x), 0.5 * (p.edge[0].x + p.edge[1].x), 1e-12);
      EXPECT_NEAR(0.5 * (p.base[0].y + p.base[1].y), 0.5 * (p.edge[0].y + p.edge[1].y), 1e-12);
      if (std::abs(e - p.blended_base) > 0.01 * e) ++differing;
    }
    EXPECT_GT(differing, h.triangle_count() / 4) << "the test needs edges that differ from the blended bases";
  }
}

TEST(Blender, MirroredCorrespondenceGivesFiniteOutput) {
  const Polygon_2d shape = star(45);
  const Polygon_2d mirror = mirrored(shape);  // clockwise
  ASSERT_LT(signed_area(mirror), 0);
  const Numeric_hierarchy h = alternating_hierarchy({shape, mirror});
  Blender blender(h);
  for (int i = 0; i <= 10; ++i) {
    const double t = i / 10.0;
    for (bool scaling : {false, true}) {
      const Polygon_2d& out = blender.blend({1 - t, t}, scaling);
      ASSERT_EQ(out.size(), shape.size());
      EXPECT_TRUE(all_finite(out)) << "t = " << t;
    }
  }
  EXPECT_LE(max_distance(blender.blend({0, 1}), mirror), 1e-9 * diameter(mirror));
  // Halfway every triangle is flat: the blend collapses onto a line through the root.
  EXPECT_NEAR(signed_area(blender.blend({0.5, 0.5})), 0.0, 1e-9);
}

TEST(Blender, ApexOfASingleTriangleCrossesItsBaseLine) {
  // N = 3: the root alone, detail 0, base 2 -> 1; the apex is above the base
  // in the clockwise shape and below it in the counterclockwise one.
  const Numeric_hierarchy h(derive_topology(3, {}), {{{1, 1}, {2, 0}, {0, 0}}, {{1, -1}, {2, 0}, {0, 0}}});
  Blender blender(h);
  for (int i = 0; i <= 10; ++i) {
    const double t = i / 10.0;
    const Polygon_2d& out = blender.blend({1 - t, t});
    EXPECT_NEAR(out[0].x, 1.0, 1e-15);
    EXPECT_NEAR(out[0].y, 1 - 2 * t, 1e-15) << "t = " << t;
    EXPECT_NEAR(distance(out[1], {2, 0}), 0.0, 1e-15);
    EXPECT_NEAR(distance(out[2], {0, 0}), 0.0, 1e-15);
  }
}

TEST(Blender, PerTriangleWeightsAgreeWithUniformWeights) {
  const Numeric_hierarchy h = unlike_pair();
  Blender blender(h);
  const Polygon_2d uniform = blender.blend({0.2, 0.8}, true);
  Triangle_weights w = Triangle_weights::uniform(h, {0.2, 0.8}, 1.0);
  EXPECT_EQ(blender.blend(w), uniform) << "one kernel, the same arithmetic";
  // Rows are normalised: scaling each row changes nothing.
  for (std::size_t t = 0; t < h.triangle_count(); ++t) {
    w.shape[2 * t] *= 1.0 + t;
    w.shape[2 * t + 1] *= 1.0 + t;
  }
  EXPECT_LE(max_distance(blender.blend(w), uniform), 1e-12 * diameter(uniform));
  // Weights that vary across the shape give something else, still finite.
  for (std::size_t t = 0; t < h.triangle_count(); ++t) {
    const bool first = h.topology().triangles()[t].detail < h.input_vertex_count() / 2;
    w.shape[2 * t] = first ? 1.0 : 0.0;
    w.shape[2 * t + 1] = first ? 0.0 : 1.0;
  }
  const Polygon_2d& local = blender.blend(w);
  EXPECT_TRUE(all_finite(local));
  EXPECT_GT(max_distance(local, uniform), 1e-3 * diameter(uniform));
}

#if POLYBLEND_TEST_COUNTS_ALLOCATIONS
TEST(Blender, FrameAllocatesNothing) {
  const Numeric_hierarchy h = alternating_hierarchy({star(200), ellipse(200), sampled_rectangle(200)});
  Blender blender(h);
  const std::vector<double> weights = {0.2, 0.3, 0.5};
  const Triangle_weights per_triangle = Triangle_weights::uniform(h, weights, 0.5);
  Polygon_2d linear(h.input_vertex_count());
  const long before = allocation_count.load();
  blender.blend(weights);
  blender.blend(weights, true);
  blender.blend(per_triangle);
  linear_blend(h, weights, linear);
  EXPECT_EQ(allocation_count.load() - before, 0);
}
#endif

TEST(Blender, RefusesInvalidWeights) {
  const Numeric_hierarchy h = pentagon_hierarchy();
  Blender blender(h);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> refused = {{-0.1, 1.1}, {nan, 1}, {1, inf}, {1}, {1, 1, 1}, {0, 0}, {}};
  Polygon_2d buffer;
  for (const std::vector<double>& w : refused) {
    EXPECT_THROW(blender.blend(w), Invalid_input);
    EXPECT_THROW(blend(h, w, true), Invalid_input);
    EXPECT_THROW(linear_blend(h, w), Invalid_input);
    EXPECT_THROW(linear_blend(h, w, buffer), Invalid_input);
    EXPECT_THROW(Triangle_weights::uniform(h, w), Invalid_input);
  }
  try {
    blender.blend({0.5, -0.5});
    ADD_FAILURE();
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.shape(), 1u);
    EXPECT_NE(e.reason().find("negative"), std::string::npos) << e.what();
  }
  try {
    blender.blend({1, 2, 3});
    ADD_FAILURE();
  } catch (const Invalid_input& e) {
    EXPECT_NE(e.reason().find("expected 2 weights"), std::string::npos) << e.what();
  }
  try {
    blender.blend({0, 0});
    ADD_FAILURE();
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.reason(), "the weights are all zero");
  }

  const Triangle_weights good = Triangle_weights::uniform(h, {1, 1}, 0.5);
  EXPECT_NO_THROW(blender.blend(good));
  for (double ws : {-0.1, 1.5, nan}) {
    Triangle_weights w = good;
    w.scaling[2] = ws;
    EXPECT_THROW(blender.blend(w), Invalid_input) << ws;
  }
  Triangle_weights zero_row = good;
  zero_row.shape[2] = zero_row.shape[3] = 0;
  try {
    blender.blend(zero_row);
    ADD_FAILURE();
  } catch (const Invalid_input& e) {
    EXPECT_NE(e.reason().find("triangle 1"), std::string::npos) << e.what();
  }
  Triangle_weights short_rows = good;
  short_rows.shape.pop_back();
  EXPECT_THROW(blender.blend(short_rows), Invalid_input);
  Triangle_weights short_scaling = good;
  short_scaling.scaling.pop_back();
  EXPECT_THROW(blender.blend(short_scaling), Invalid_input);
}

// ---- linear_blend --------------------------------------------------------------------

TEST(LinearBlend, IsTheWeightedAverageOfTheInputVertices) {
  const Numeric_hierarchy h = alternating_hierarchy({star(30), ellipse(30), sampled_rectangle(30)});
  const std::vector<double> w = {1, 2, 5};  // normalised to 1/8, 2/8, 5/8
  const Polygon_2d out = linear_blend(h, w);
  ASSERT_EQ(out.size(), 30u);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double x = (h.points(0)[i].x + 2 * h.points(1)[i].x + 5 * h.points(2)[i].x) / 8;
    const double y = (h.points(0)[i].y + 2 * h.points(1)[i].y + 5 * h.points(2)[i].y) / 8;
    EXPECT_NEAR(out[i].x, x, 1e-14);
    EXPECT_NEAR(out[i].y, y, 1e-14);
  }
  Polygon_2d buffer(30);
  const Point_2d* data = buffer.data();
  linear_blend(h, w, buffer);
  EXPECT_EQ(buffer, out);
  EXPECT_EQ(buffer.data(), data) << "the caller's buffer is reused";
  EXPECT_EQ(linear_blend(h, unit_weights(3, 2)), input_points(h, 2));
}

// A morph through the shapes starts on the first, ends on the last, passes
// through each at its share of the frames, and moves linearly in between.
TEST(MorphThroughShapes, VisitsEachShapeInOrder) {
  EXPECT_EQ(morph_through_shapes(3, 0, 101), (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(morph_through_shapes(3, 50, 101), (std::vector<double>{0, 1, 0}));
  EXPECT_EQ(morph_through_shapes(3, 100, 101), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(morph_through_shapes(3, 25, 101), (std::vector<double>{0.5, 0.5, 0}));
  EXPECT_EQ(morph_through_shapes(1, 7, 10), (std::vector<double>{1}));
  for (std::size_t k = 0; k < 101; ++k) {
    const std::vector<double> w = morph_through_shapes(4, k, 101);
    double sum = 0;
    for (double x : w) {
      EXPECT_GE(x, 0);
      sum += x;
    }
    EXPECT_NEAR(sum, 1, 1e-15) << "frame " << k;
  }
  EXPECT_THROW(morph_through_shapes(0, 0, 10), Invalid_input);
  EXPECT_THROW(morph_through_shapes(2, 0, 1), Invalid_input);
  EXPECT_THROW(morph_through_shapes(2, 10, 10), Invalid_input);
}

}  // namespace
