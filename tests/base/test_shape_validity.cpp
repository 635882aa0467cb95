// check_valid of shapes with holes and parts: hand-made cases for each rule,
// CGAL's validation of polygons with holes on random ones, and an all-pairs
// reference of CGAL predicates on random shapes of several parts.
#include "test_support.h"

#include <polyblend/base/Shape_2d.h>

#include <CGAL/Boolean_set_operations_2/Gps_polygon_validation.h>
#include <CGAL/Gps_segment_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <gtest/gtest.h>

#include <algorithm>

using namespace polyblend;
using namespace polyblend_test;

namespace {

constexpr std::size_t outer = Shape_2d::outer;

Polygon_2d box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

Polygon_2d reversed(Polygon_2d p) {
  std::reverse(p.begin(), p.end());
  return p;
}

// A square of side 10 with the given holes.
Shape_2d square_with(std::vector<Polygon_2d> holes) {
  Shape_2d s = Shape_2d::of_polygon(box(0, 0, 10, 10));
  for (Polygon_2d& h : holes) {
    s.rings.push_back(std::move(h));
    s.part_of.push_back(0);
  }
  return s;
}

}  // namespace

TEST(Shape_validity, AcceptsHolesInsideTheirPartsInEitherOrientation) {
  EXPECT_TRUE(check_valid(Shape_2d::of_polygon(box(0, 0, 1, 1))));
  EXPECT_TRUE(check_valid(square_with({box(1, 1, 3, 3), reversed(box(5, 5, 9, 9))})));
  Shape_2d two = square_with({box(1, 1, 3, 3)});
  two.rings.push_back(box(20, 0, 30, 10));
  two.part_of.push_back(outer);
  two.rings.push_back(box(21, 1, 22, 2));
  two.part_of.push_back(2);
  EXPECT_TRUE(check_valid(two)) << check_valid(two).reason;
  EXPECT_EQ(two.part_count(), 2u);
  EXPECT_EQ(two.hole_count(), 2u);
}

TEST(Shape_validity, RefusesRingsThatMeetEvenAtOnePoint) {
  const Shape_report crossing = check_valid(square_with({box(8, 1, 12, 3)}));
  ASSERT_FALSE(crossing);
  EXPECT_EQ(crossing.ring, 0u);
  EXPECT_EQ(crossing.other_ring, 1u);
  EXPECT_EQ(crossing.reason,
            "ring 0 (outer) and ring 1 (a hole of ring 0) meet: edge 1 (1-2) of the one and edge 0 (0-1) of the other");
  // A hole whose corner touches the outer ring, and two holes that share a corner.
  EXPECT_FALSE(check_valid(square_with({{{1, 1}, {10, 5}, {1, 3}}})));
  EXPECT_FALSE(check_valid(square_with({box(1, 1, 3, 3), box(3, 3, 5, 5)})));
  EXPECT_FALSE(check_valid(square_with({box(1, 1, 3, 3), box(1, 1, 3, 3)})));  // the same hole twice
  const Shape_report self = check_valid(square_with({{{1, 1}, {3, 3}, {3, 1}, {1, 3}}}));
  ASSERT_FALSE(self);
  EXPECT_EQ(self.ring, 1u);
  EXPECT_EQ(self.reason, "ring 1 (a hole of ring 0) is not simple: edge 0 (0-1) and edge 2 (2-3) meet");
}

TEST(Shape_validity, RefusesHolesOutsideTheirPartOrInsideAnotherRing) {
  const Shape_report outside = check_valid(square_with({box(11, 1, 12, 2)}));
  ASSERT_FALSE(outside);
  EXPECT_EQ(outside.reason, "ring 1 (a hole of ring 0) lies outside its outer ring");
  const Shape_report nested = check_valid(square_with({box(1, 1, 8, 8), box(2, 2, 3, 3)}));
  ASSERT_FALSE(nested);
  EXPECT_EQ(nested.ring, 2u);
  EXPECT_EQ(nested.other_ring, 1u);
  EXPECT_EQ(nested.reason, "ring 2 (a hole of ring 0) lies inside ring 1 (a hole of ring 0), not only in its own part");
  Shape_2d island = square_with({box(1, 1, 8, 8)});
  island.rings.push_back(box(2, 2, 3, 3));
  island.part_of.push_back(outer);
  const Shape_report lake = check_valid(island);
  ASSERT_FALSE(lake);
  EXPECT_EQ(lake.ring, 2u);
  EXPECT_NE(lake.reason.find("an island in a lake, is not supported"), std::string::npos) << lake.reason;
}

TEST(Shape_validity, RefusesABrokenStructure) {
  EXPECT_EQ(check_valid(Shape_2d{}).reason, "a shape needs at least one ring");
  Shape_2d s = square_with({box(1, 1, 3, 3), box(5, 5, 6, 6)});
  s.part_of[2] = 1;  // a hole of a hole
  EXPECT_EQ(check_valid(s).reason, "ring 2 is a hole of ring 1, which is not an outer ring");
  s.part_of[2] = 7;
  EXPECT_FALSE(check_valid(s));
  s.part_of.pop_back();
  EXPECT_EQ(check_valid(s).reason, "part_of has 2 entries for 3 rings");
  Shape_2d thin = square_with({{{1, 1}, {2, 2}}});
  EXPECT_EQ(check_valid(thin).reason, "ring 1 (a hole of ring 0) needs at least 3 vertices, it has 2");
  Shape_2d nan = square_with({{{1, 1}, {2, 1}, {1, std::nan("")}}});
  EXPECT_EQ(check_valid(nan).reason, "ring 1 (a hole of ring 0): vertex 2 has a non-finite coordinate");
}

namespace {

using Gps_traits = CGAL::Gps_segment_traits_2<Epeck>;

CGAL::Polygon_2<Epeck> oriented(const Polygon_2d& ring, CGAL::Orientation orientation) {
  CGAL::Polygon_2<Epeck> p;
  for (const Point_2d& q : ring) p.push_back(Epeck::Point_2(q.x, q.y));
  if (p.orientation() != orientation) p.reverse_orientation();
  return p;
}

// Rings that are not simple have no orientation to give them (CGAL's
// orientation requires a simple polygon), and make the shape invalid.
bool cgal_valid(const Shape_2d& s) {
  for (const Polygon_2d& ring : s.rings) {
    const auto k = to_kernel<Epick>(ring);
    if (!CGAL::is_simple_2(k.begin(), k.end(), Epick())) return false;
  }
  std::vector<CGAL::Polygon_2<Epeck>> holes;
  for (std::size_t j = 1; j < s.rings.size(); ++j) holes.push_back(oriented(s.rings[j], CGAL::CLOCKWISE));
  const CGAL::Polygon_with_holes_2<Epeck> pwh(oriented(s.rings[0], CGAL::COUNTERCLOCKWISE), holes.begin(), holes.end());
  Gps_traits traits;
  return CGAL::is_valid_polygon_with_holes(pwh, traits);
}

// Every rule of check_valid by CGAL's predicates, pair by pair.
bool all_pairs_valid(const Shape_2d& s) {
  std::vector<std::pair<std::size_t, Epick::Segment_2>> edges;
  for (std::size_t j = 0; j < s.rings.size(); ++j) {
    const auto ring = to_kernel<Epick>(s.rings[j]);
    if (!CGAL::is_simple_2(ring.begin(), ring.end(), Epick())) return false;
    for (std::size_t i = 0; i < ring.size(); ++i) edges.push_back({j, {ring[i], ring[(i + 1) % ring.size()]}});
  }
  for (std::size_t a = 0; a < edges.size(); ++a)
    for (std::size_t b = a + 1; b < edges.size(); ++b)
      if (edges[a].first != edges[b].first && CGAL::do_intersect(edges[a].second, edges[b].second)) return false;
  for (std::size_t j = 0; j < s.rings.size(); ++j) {
    const Epick::Point_2 q(s.rings[j][0].x, s.rings[j][0].y);
    for (std::size_t k = 0; k < s.rings.size(); ++k) {
      if (k == j) continue;
      const auto ring = to_kernel<Epick>(s.rings[k]);
      const bool inside = CGAL::bounded_side_2(ring.begin(), ring.end(), q, Epick()) == CGAL::ON_BOUNDED_SIDE;
      if (inside != (k == s.part_of[j])) return false;
    }
  }
  return true;
}

}  // namespace

// Random holes dropped into a random outer ring: inside, across it, outside,
// in one another; check_valid decides as CGAL's validation does.
TEST(Shape_validity, AgreesWithCgalOnRandomPolygonsWithHoles) {
  CGAL::Random random(23);
  int valid = 0, invalid = 0;
  for (int round = 0; round < 300; ++round) {
    Shape_2d s = Shape_2d::of_polygon(random_ring(10 + round % 30, random, 1.0, {0, 0}));
    for (int h = 1 + round % 3; h > 0; --h) {
      s.rings.push_back(random_ring(3 + round % 6, random, random.get_double(0.02, 0.2),
                                    {random.get_double(-50, 50), random.get_double(-50, 50)}));
      s.part_of.push_back(0);
    }
    const bool ours = static_cast<bool>(check_valid(s));
    ASSERT_EQ(ours, cgal_valid(s)) << "round " << round << ": " << check_valid(s).reason;
    (ours ? valid : invalid) += 1;
  }
  EXPECT_GT(valid, 40) << invalid;
  EXPECT_GT(invalid, 40) << valid;
}

// Several parts, each with holes, near one another: check_valid against the
// all-pairs reference.
TEST(Shape_validity, AgreesWithAllPairsOfCgalPredicatesOnShapesOfSeveralParts) {
  CGAL::Random random(31);
  int valid = 0, invalid = 0;
  for (int round = 0; round < 300; ++round) {
    Shape_2d s;
    for (int part = 0; part < 1 + round % 3; ++part) {
      const std::size_t outer_ring = s.rings.size();
      const Point_2d centre{random.get_double(-150, 150), random.get_double(-150, 150)};
      s.rings.push_back(random_ring(8 + round % 20, random, 0.8, centre));
      s.part_of.push_back(outer);
      for (int h = round % 3; h > 0; --h) {
        s.rings.push_back(random_ring(3 + round % 5, random, random.get_double(0.03, 0.2),
                                      {centre.x + random.get_double(-60, 60), centre.y + random.get_double(-60, 60)}));
        s.part_of.push_back(outer_ring);
      }
    }
    const bool ours = static_cast<bool>(check_valid(s));
    ASSERT_EQ(ours, all_pairs_valid(s)) << "round " << round << ": " << check_valid(s).reason;
    (ours ? valid : invalid) += 1;
  }
  EXPECT_GT(valid, 40) << invalid;
  EXPECT_GT(invalid, 40) << valid;
}

namespace {

// The removal test of doc/hierarchy.md across rings: no vertex of any ring
// but u, v and w in the closed triangle (u, v, w), or v strictly between u
// and w on one line. Decided with CGAL's predicates.
bool removal_test_passes(const Shape_2d& s, std::size_t ring, std::size_t v, bool own_ring_only = false) {
  const Polygon_2d& r = s.rings[ring];
  const std::size_t n = r.size(), iu = (v + n - 1) % n, iw = (v + 1) % n;
  const Epick::Point_2 u(r[iu].x, r[iu].y), p(r[v].x, r[v].y), w(r[iw].x, r[iw].y);
  if (CGAL::collinear(u, p, w)) return CGAL::collinear_are_strictly_ordered_along_line(u, p, w);
  const Epick::Triangle_2 triangle(u, p, w);
  for (std::size_t j = 0; j < s.rings.size(); ++j)
    for (std::size_t i = 0; i < s.rings[j].size(); ++i) {
      if ((j == ring && (i == iu || i == v || i == iw)) || (own_ring_only && j != ring)) continue;
      if (!triangle.has_on_unbounded_side(Epick::Point_2(s.rings[j][i].x, s.rings[j][i].y))) return false;
    }
  return true;
}

CGAL::Orientation orientation_of(const Polygon_2d& ring) {
  const auto k = to_kernel<Epick>(ring);
  return CGAL::orientation_2(k.begin(), k.end(), Epick());
}

// A valid random shape: parts spread apart, each with holes inside it.
Shape_2d random_valid_shape(CGAL::Random& random, int parts, int holes_per_part) {
  for (;;) {
    Shape_2d s;
    for (int part = 0; part < parts; ++part) {
      const std::size_t outer_ring = s.rings.size();
      const Point_2d centre{250.0 * part, random.get_double(-20, 20)};
      s.rings.push_back(random_ring(12 + random.get_int(0, 20), random, 1.0, centre));
      s.part_of.push_back(outer);
      for (int h = 0; h < holes_per_part; ++h) {
        s.rings.push_back(random_ring(4 + random.get_int(0, 6), random, random.get_double(0.05, 0.25),
                                      {centre.x + random.get_double(-40, 40), centre.y + random.get_double(-40, 40)}));
        s.part_of.push_back(outer_ring);
      }
    }
    if (check_valid(s)) return s;
  }
}

}  // namespace

// The removal test decides exactly whether taking one vertex out of one
// ring leaves a valid shape of the same nesting and orientations: against
// check_valid and orientations on shapes of several parts, and against
// CGAL's validation of polygons with holes on shapes of one part.
TEST(Shape_validity, RemovalTestAcrossRingsIsExactlyWhatKeepsTheShapeValid) {
  CGAL::Random random(37);
  int passed = 0, failed = 0, blocked_by_other_rings = 0;
  for (int round = 0; round < 60; ++round) {
    const Shape_2d s = random_valid_shape(random, 1 + round % 2, 1 + round % 3);
    for (std::size_t ring = 0; ring < s.rings.size(); ++ring) {
      if (s.rings[ring].size() < 4) continue;
      for (std::size_t v = 0; v < s.rings[ring].size(); ++v) {
        Shape_2d after = s;
        after.rings[ring].erase(after.rings[ring].begin() + static_cast<std::ptrdiff_t>(v));
        const bool kept = check_valid(after) && orientation_of(after.rings[ring]) == orientation_of(s.rings[ring]);
        const bool test = removal_test_passes(s, ring, v);
        ASSERT_EQ(test, kept) << "round " << round << ", ring " << ring << ", vertex " << v << ": "
                              << check_valid(after).reason;
        if (s.part_count() == 1)
          ASSERT_EQ(test, cgal_valid(after) && orientation_of(after.rings[ring]) == orientation_of(s.rings[ring]))
              << "round " << round << ", ring " << ring << ", vertex " << v;
        (test ? passed : failed) += 1;
        blocked_by_other_rings += !test && removal_test_passes(s, ring, v, true);
      }
    }
  }
  EXPECT_GT(passed, 500);
  EXPECT_GT(failed, 200);
  EXPECT_GT(blocked_by_other_rings, 30) << "removals that only another ring's vertex blocks";
}
