// The exact removal and insertion tests, on hand-made cases and against
// CGAL's is_simple as the reference.
#include "test_support.h"

#include <polyblend/internal/Exact_state.h>

#include <gtest/gtest.h>

using namespace polyblend;
using polyblend::internal::Exact_state;
using polyblend::internal::no_vertex;
using polyblend_test::Epick;
using Point = Epick::Point_2;
using State = Exact_state<Epick_hierarchy_traits>;

namespace {

State state_of(std::vector<Point> polygon) {
  const std::size_t n = polygon.size();
  return State({std::move(polygon)}, {n}, Epick_hierarchy_traits());
}

// The reference: removing v keeps the polygon simple with its orientation.
bool removal_keeps_simple(const std::vector<Point>& polygon, std::size_t v) {
  std::vector<Point> rest = polygon;
  rest.erase(rest.begin() + v);
  return CGAL::is_simple_2(rest.begin(), rest.end(), Epick()) &&
         CGAL::orientation_2(rest.begin(), rest.end(), Epick()) ==
             CGAL::orientation_2(polygon.begin(), polygon.end(), Epick());
}

}  // namespace

TEST(Removal_test, ConvexCornerOfASquareIsRemovable) {
  State s = state_of({Point(0, 0), Point(2, 0), Point(2, 2), Point(0, 2)});
  for (Vertex_id v = 0; v < 4; ++v) EXPECT_EQ(s.removal_blocker(0, v), no_vertex) << v;
}

TEST(Removal_test, ReflexVertexFillsAnEmptyNotch) {
  // A square with a notch at (2, 1): filling it is a valid removal.
  State s = state_of({Point(0, 0), Point(4, 0), Point(4, 4), Point(2, 3), Point(0, 4)});
  EXPECT_EQ(s.removal_blocker(0, 3), no_vertex);
}

TEST(Removal_test, ConvexVertexBlockedByAVertexInItsEar) {
  // The reflex vertex 3 lies in the ear (4, 0, 1) of vertex 0.
  State s = state_of({Point(0, 0), Point(4, 0), Point(4, 4), Point(2, 1), Point(0, 4)});
  EXPECT_EQ(s.removal_blocker(0, 0), 3u);
  EXPECT_EQ(s.removal_blocker(0, 3), no_vertex);
}

TEST(Removal_test, CollinearVertexIsAlwaysRemovable) {
  State s = state_of({Point(0, 0), Point(1, 0), Point(2, 0), Point(2, 2), Point(0, 2)});
  EXPECT_EQ(s.removal_blocker(0, 1), no_vertex);
}

TEST(Removal_test, VertexOnTheNewEdgeBlocks) {
  // Removing 1 would make the edge (0, 2) pass through vertex 3 exactly.
  State s = state_of({Point(0, 0), Point(2, -2), Point(4, 0), Point(2, 0), Point(2, 3)});
  EXPECT_EQ(s.removal_blocker(0, 1), 3u);
}

TEST(Removal_test, VertexOnATriangleSideBlocks) {
  // Vertex 3 lies on the side (4, 1) of the ear of vertex 0 and on the side
  // (0, 2) of the ear of vertex 1: the triangle is closed.
  State s = state_of({Point(0, 0), Point(4, 0), Point(4, 4), Point(2, 2), Point(0, 4)});
  EXPECT_EQ(s.removal_blocker(0, 0), 3u);
  EXPECT_EQ(s.removal_blocker(0, 1), 3u);
  EXPECT_EQ(s.removal_blocker(0, 2), no_vertex);
}

TEST(Insertion_test, PointOnTheOpenEdgeIsValid) {
  State s = state_of({Point(0, 0), Point(4, 0), Point(4, 4), Point(0, 4)});
  EXPECT_TRUE(s.insertion_valid(0, 0, Point(1, 0)));
  EXPECT_FALSE(s.insertion_valid(0, 0, Point(4, 0)));  // an endpoint is not on the open edge
  EXPECT_FALSE(s.insertion_valid(0, 0, Point(5, 0)));  // collinear but outside
}

TEST(Insertion_test, OffEdgePointWithAnEmptyTriangleIsValid) {
  State s = state_of({Point(0, 0), Point(4, 0), Point(4, 4), Point(0, 4)});
  EXPECT_TRUE(s.insertion_valid(0, 0, Point(2, 1)));
  EXPECT_TRUE(s.insertion_valid(0, 0, Point(2, -1)));
}

TEST(Insertion_test, OffEdgePointWithAVertexInItsTriangleIsRefused) {
  State s = state_of({Point(0, 0), Point(4, 0), Point(4, 4), Point(2, 1), Point(0, 4)});
  EXPECT_FALSE(s.insertion_valid(0, 0, Point(2, 2)));
}

TEST(Insertion_test, AnEdgeCuttingTheCornerIsRefused) {
  // The edge (3.5, 1.5)-(0.5, 1.5) crosses the triangle (0, 0) (2, 2) (4, 0)
  // with both endpoints outside it: the vertex test alone would pass.
  State s = state_of({Point(0, 0), Point(4, 0), Point(4, 4), Point(3.5, 1.5), Point(0.5, 1.5), Point(0, 4)});
  EXPECT_FALSE(s.insertion_valid(0, 0, Point(2, 2)));
  EXPECT_TRUE(s.insertion_valid(0, 0, Point(2, 1)));
}

TEST(Insertion_test, AdjacentEdgeEnteringTheTriangleIsRefused) {
  // The edge leaving vertex 1 towards (1, 0.6) runs through the triangle
  // (0, 0) (2, 1) (4, 0) and ends outside it.
  State s = state_of({Point(0, 0), Point(4, 0), Point(1, 0.6), Point(1, 4), Point(0, 4)});
  EXPECT_FALSE(s.insertion_valid(0, 0, Point(2, 1)));
  EXPECT_TRUE(s.insertion_valid(0, 0, Point(2, -1)));
}

TEST(Insertion_test, CommittedAndUndoneInsertionRestoresTheTests) {
  State s = state_of({Point(0, 0), Point(4, 0), Point(4, 4), Point(0, 4)});
  const Vertex_id m = s.insert(0, {Point(2, 0)});
  EXPECT_EQ(m, 4u);
  EXPECT_EQ(s.ring().next(0), m);
  EXPECT_EQ(s.removal_blocker(0, 1), no_vertex);
  s.undo_insert();
  EXPECT_EQ(s.ring().next(0), 1u);
  EXPECT_EQ(s.ring().size(), 4u);
}

// The theorem behind the removal test, checked on random polygons (with
// integer points, so that collinear and touching cases occur): the test
// passes exactly when CGAL finds the polygon without v simple with its
// orientation.
TEST(Removal_test, AgreesWithIsSimpleOnRandomPolygons) {
  CGAL::Random random(7);
  int checked = 0, blocked = 0;
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 4 + round % 20;
    const auto polygon = polyblend_test::random_polygon<Epick>(n, random, round % 2 ? 12 : 0);
    State s = state_of(polygon);
    for (Vertex_id v = 0; v < n; ++v) {
      const bool removable = s.removal_blocker(0, v) == no_vertex;
      ASSERT_EQ(removable, removal_keeps_simple(polygon, v)) << "round " << round << " vertex " << v;
      ++checked;
      blocked += !removable;
    }
  }
  EXPECT_GT(blocked, checked / 20);  // the cases are not all trivial
}

// Likewise for insertions off the edge: valid exactly when the polygon with
// the new point is simple with its orientation.
TEST(Insertion_test, AgreesWithIsSimpleOnRandomPolygons) {
  CGAL::Random random(11);
  int valid = 0, refused = 0;
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 4 + round % 16;
    const auto polygon = polyblend_test::random_polygon<Epick>(n, random, 12);
    State s = state_of(polygon);
    for (int k = 0; k < 20; ++k) {
      const Vertex_id a = static_cast<Vertex_id>(random.get_int(0, static_cast<int>(n)));
      const Point m(random.get_int(0, 13), random.get_int(0, 13));
      std::vector<Point> with = polygon;
      with.insert(with.begin() + a + 1, m);
      const bool reference = std::count(polygon.begin(), polygon.end(), m) == 0 &&
                             CGAL::is_simple_2(with.begin(), with.end(), Epick()) &&
                             CGAL::orientation_2(with.begin(), with.end(), Epick()) ==
                                 CGAL::orientation_2(polygon.begin(), polygon.end(), Epick());
      ASSERT_EQ(s.insertion_valid(0, a, m), reference) << "round " << round << " after " << a;
      (reference ? valid : refused)++;
    }
  }
  EXPECT_GT(valid, 100);
  EXPECT_GT(refused, 100);
}
