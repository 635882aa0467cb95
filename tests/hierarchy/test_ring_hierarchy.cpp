// Compatible hierarchies of shapes with holes and parts: every level of
// every shape stays a valid shape of the same rings, the verifier catches
// rings that come to meet, hierarchy JSON version 2 keeps the rings, and
// the blend places every ring.
#include "test_support.h"

#include <polyblend/base/Shape_2d.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/shape_file.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

using namespace polyblend;
using namespace polyblend_test;
using Hierarchy = Compatible_hierarchy_2<Epick_hierarchy_traits>;
using Rings = std::vector<std::vector<Epick::Point_2>>;

namespace {

constexpr std::size_t outer = Shape_2d::outer;

// One random valid shape of the given ring sizes and nesting: parts are
// star-shaped polygons on a grid (random_polygon), spread apart along x;
// holes are small random polygons dropped near their part's centre until
// all fit.
Shape_2d random_shape(CGAL::Random& random, const std::vector<std::size_t>& sizes,
                      const std::vector<std::size_t>& part_of) {
  for (;;) {
    Shape_2d s{{}, part_of};
    for (std::size_t j = 0; j < sizes.size(); ++j) {
      const double centre_x = 250.0 * static_cast<double>(part_of[j] == outer ? j : part_of[j]);
      if (part_of[j] == outer) {
        s.rings.emplace_back();
        for (const auto& p : random_polygon<Epick>(sizes[j], random, 1000))
          s.rings.back().push_back({centre_x - 100 + 0.2 * p.x(), 0.2 * p.y() - 100});
      } else {
        s.rings.push_back(random_ring(sizes[j], random, random.get_double(0.03, 0.08),
                                      {centre_x + random.get_double(-20, 20), random.get_double(-20, 20)}));
      }
    }
    if (check_valid(s)) return s;
  }
}

// n corresponding random shapes of `parts` parts with `holes` holes each.
std::vector<Shape_2d> random_shapes(CGAL::Random& random, std::size_t n, int parts, int holes) {
  std::vector<std::size_t> sizes, part_of;
  for (int p = 0; p < parts; ++p) {
    const std::size_t part = sizes.size();
    sizes.push_back(10 + random.get_int(0, 20));
    part_of.push_back(outer);
    for (int h = 0; h < holes; ++h) {
      sizes.push_back(3 + random.get_int(0, 6));
      part_of.push_back(part);
    }
  }
  std::vector<Shape_2d> shapes;
  for (std::size_t s = 0; s < n; ++s) shapes.push_back(random_shape(random, sizes, part_of));
  return shapes;
}

Hierarchy build(const std::vector<Shape_2d>& shapes, const Compatible_hierarchy_options& options = {}) {
  return Hierarchy(kernel_rings(shapes), shapes.front().part_of, options);
}

// The hierarchy of the first random shapes (as random_shapes) on which
// the construction finishes.
Hierarchy buildable(CGAL::Random& random, std::size_t n, int parts, int holes) {
  for (int attempt = 0;; ++attempt) {
    try {
      return build(random_shapes(random, n, parts, holes));
    } catch (const Construction_error&) {
      if (attempt == 20) throw;
    }
  }
}

Shape_2d shape_at(const Hierarchy& h, std::size_t s, int level) {
  Shape_2d shape{{}, h.topology().rings().part_of};
  for (const auto& ring : h.rings(s, level)) {
    shape.rings.emplace_back();
    for (const auto& p : ring) shape.rings.back().push_back({p.x(), p.y()});
  }
  return shape;
}

CGAL::Orientation orientation_of(const Polygon_2d& ring) {
  const auto k = to_kernel<Epick>(ring);
  return CGAL::orientation_2(k.begin(), k.end(), Epick());
}

}  // namespace

// Every level of every shape, checked on its own by check_valid, with every
// ring's orientation kept; the verifier agrees, and every ring ends at its
// root triangle, placed by the rule of doc/hierarchy.md. Removals and corner
// cuts cannot always shrink a part around its holes (doc/hierarchy.md,
// Rings): such a construction must end in a Construction_error naming the
// rings left, never in a hierarchy that is not valid.
TEST(Ring_hierarchy, EveryLevelOfRandomShapesWithHolesAndPartsIsValid) {
  CGAL::Random random(41);
  std::size_t built = 0, levels_checked = 0;
  for (int round = 0; round < 24; ++round) {
    const std::vector<Shape_2d> shapes = random_shapes(random, 1 + round % 3, 1 + round % 2, round % 4);
    Compatible_hierarchy_options options;
    options.schedule = round % 5 == 0 ? Removal_schedule::greedy : Removal_schedule::rounds;
    std::optional<Hierarchy> built_hierarchy;
    try {
      built_hierarchy.emplace(build(shapes, options));
    } catch (const Construction_error& e) {
      EXPECT_NE(std::string(e.what()).find("rings above their root triangle: ring"), std::string::npos) << e.what();
      continue;
    }
    const Hierarchy& h = *built_hierarchy;
    ++built;
    const Hierarchy_topology& t = h.topology();
    ASSERT_EQ(t.rings().count(), shapes.front().rings.size());
    const Verification_result verdict = verify_hierarchy(h);
    ASSERT_TRUE(verdict) << "round " << round << ": " << verdict.message();
    EXPECT_EQ(verdict.levels_checked_independently, t.level_count() + 1);
    for (std::size_t s = 0; s < shapes.size(); ++s)
      for (int level = 0; level <= t.level_count(); ++level, ++levels_checked) {
        const Shape_2d at = shape_at(h, s, level);
        const Shape_report report = check_valid(at);
        ASSERT_TRUE(report) << "round " << round << ", shape " << s << ", level " << level << ": " << report.reason;
        for (std::size_t j = 0; j < at.rings.size(); ++j)
          ASSERT_EQ(orientation_of(at.rings[j]), orientation_of(shapes[s].rings[j])) << "round " << round;
      }
    for (const std::vector<Vertex_id>& ring : t.rings_at_level(t.level_count())) EXPECT_EQ(ring.size(), 3u);
    for (std::size_t j = 0; j < t.rings().count(); ++j) {
      const Hierarchy_triangle& root = t.triangles()[t.ring_root(j)];
      EXPECT_EQ(root.level, t.level_count());
      const std::size_t placing = t.rings().placing_ring(j);
      EXPECT_EQ(root.parent, placing == outer ? Hierarchy_triangle::no_parent : t.ring_root(placing));
    }
  }
  EXPECT_GE(built, 16u);
  EXPECT_GT(levels_checked, 300u);
}

// Parts that come to enclose a hole's vertex in every corner: a square
// around a centred square hole (from the start), and a ring of 16 vertices
// around a hole of 16, an "O" (once the part is down to a few corners).
// Removals alone cannot shrink such a part, and cutting its own corners
// can go on until the cap (the "O" did); cutting the hole's blocking
// corners first shrinks the hole inside itself until a corner of the part
// is free.
TEST(Ring_hierarchy, PartsWhoseCornersAllEncloseAHoleAreBuilt) {
  const auto circle = [](double r, std::size_t n, double cx, double cy, double turn, bool clockwise) {
    Polygon_2d ring;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = (clockwise ? -1.0 : 1.0) * 2 * CGAL_PI * double(i) / double(n) + turn;
      ring.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return ring;
  };
  const std::vector<std::vector<Shape_2d>> sets = {
      {{{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{3, 3}, {3, 7}, {7, 7}, {7, 3}}}, {outer, 0}},
       {{{{0, 0}, {12, 0}, {12, 9}, {0, 9}}, {{4, 2}, {4, 6}, {8, 6}, {8, 2}}}, {outer, 0}}},
      {{{circle(10, 16, 0, 0, 0, false), circle(6, 16, 0, 0, 0, true)}, {outer, 0}},
       {{circle(10, 16, 0, 0, 0.1, false), circle(6, 16, 0.5, 0, 0, true)}, {outer, 0}}}};
  for (const Shape_2d& shape : sets[0]) {
    // No corner of the square can go: its triangle holds a vertex of the hole.
    const Polygon_2d& part = shape.rings[0];
    for (std::size_t v = 0; v < part.size(); ++v) {
      const auto k =
          to_kernel<Epick>({part[(v + part.size() - 1) % part.size()], part[v], part[(v + 1) % part.size()]});
      const CGAL::Triangle_2<Epick> corner(k[0], k[1], k[2]);
      bool encloses = false;
      for (const Point_2d& p : shape.rings[1]) encloses |= !corner.has_on_unbounded_side({p.x, p.y});
      ASSERT_TRUE(encloses) << "corner " << v;
    }
  }
  for (const std::vector<Shape_2d>& shapes : sets) {
    for (const Shape_2d& shape : shapes) ASSERT_TRUE(check_valid(shape));
    const Hierarchy h = build(shapes);
    EXPECT_GT(h.statistics().forced_refinements, 0u);
    const Verification_result verdict = verify_hierarchy(h);
    EXPECT_TRUE(verdict) << verdict.message();
  }
}

// A hierarchy of a square with a hole near one corner removes the corner
// across the square first. Moving the hole into that corner's triangle,
// still inside the square, keeps level 0 valid, and the replay then finds
// the removal that would swallow the hole's vertex.
TEST(Ring_hierarchy, VerifyCatchesARemovalThatWouldMeetAnotherRing) {
  const std::vector<Polygon_2d> square = {{{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
  const Polygon_2d hole = {{6, 7}, {7, 8}, {6, 8}};
  const std::vector<Shape_2d> shapes = {{{square[0], hole}, {outer, 0}}};
  const Hierarchy h = build(shapes);
  ASSERT_TRUE(verify_hierarchy(h));
  const Hierarchy_event& removal = h.topology().events().front();
  ASSERT_EQ(removal.kind, Hierarchy_event::Kind::remove);
  ASSERT_LT(removal.vertex, 4u);
  const Point_2d corner = square[0][removal.vertex];
  // The hole moved to a tenth of the way from the corner to the centre.
  const Point_2d towards{corner.x + 0.1 * (5 - corner.x), corner.y + 0.1 * (5 - corner.y)};
  Rings points = h.all_points();
  for (std::size_t i = 0; i < 3; ++i)
    points[0][4 + i] = Epick::Point_2(towards.x + 0.1 * (hole[i].x - 5), towards.y + 0.1 * (hole[i].y - 5));
  const Verification_result verdict = verify_hierarchy(h.topology(), points);
  ASSERT_FALSE(verdict);
  EXPECT_EQ(verdict.event, 0u);
  EXPECT_NE(verdict.reason.find("lies in the closed triangle"), std::string::npos) << verdict.reason;
}

// Level 0 of a stored hierarchy is checked as a whole shape: a hole that
// touches its part, or two holes that share a point, are refused there.
TEST(Ring_hierarchy, VerifyRefusesALevelZeroWhoseRingsMeet) {
  CGAL::Random random(43);
  const Hierarchy h = buildable(random, 2, 1, 2);
  ASSERT_TRUE(verify_hierarchy(h));
  const Hierarchy_rings& rings = h.topology().rings();
  for (std::size_t target : {std::size_t(0), rings.first_vertex(2)}) {
    Rings points = h.all_points();
    points[1][rings.first_vertex(1)] = points[1][target];  // hole 1's first vertex onto the part or onto hole 2
    const Verification_result verdict = verify_hierarchy(h.topology(), points);
    ASSERT_FALSE(verdict);
    EXPECT_EQ(verdict.shape, 1u);
    EXPECT_EQ(verdict.reason.rfind("level 0 is invalid", 0), 0u) << verdict.reason;
  }
}

TEST(Ring_hierarchy, RefusesShapesWhoseRingsDoNotCorrespond) {
  CGAL::Random random(47);
  const std::vector<Shape_2d> shapes = random_shapes(random, 2, 2, 1);
  const auto message = [&](std::vector<Shape_2d> changed) {
    try {
      build(changed);
    } catch (const Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::vector<Shape_2d> fewer = shapes;
  fewer[1].rings.pop_back();
  fewer[1].part_of.pop_back();
  EXPECT_EQ(message(fewer), "shape 1: has 3 rings but the nesting names 4");
  std::vector<Shape_2d> smaller = shapes;
  smaller[1].rings[1].pop_back();
  EXPECT_NE(message(smaller).find("ring 1 has"), std::string::npos) << message(smaller);
  // Shape 1's hole of part 0 named as a hole of part 2: it lies outside that part.
  std::vector<Shape_2d> moved = shapes;
  for (Shape_2d& s : moved) s.part_of[1] = 2;
  EXPECT_NE(message(moved).find("lies outside its outer ring"), std::string::npos) << message(moved);
  // A hole of a hole.
  std::vector<Shape_2d> nested = shapes;
  for (Shape_2d& s : nested) s.part_of[3] = 1;
  EXPECT_NE(message(nested).find("which is not an outer ring"), std::string::npos) << message(nested);
}

TEST(Ring_hierarchy, RefusesCoordinatesThatAreNotDoubles) {
  using Exact = Compatible_hierarchy_2<Epeck_hierarchy_traits>;
  using P = Epeck::Point_2;
  const std::vector<std::vector<std::vector<P>>> shapes = {
      {{P(0, 0), P(10, 0), P(10, 10), P(0, 10)}, {P(4, 4), P(6, 4), P(Epeck::FT(1) / 3 + 5, 6)}}};
  try {
    Exact h(shapes, {outer, 0});
    FAIL() << "accepted";
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.vertex(), 6u);
    EXPECT_NE(e.reason().find("not a double"), std::string::npos) << e.what();
  }
}

// Version 2 keeps the rings and reads back as the same hierarchy; a
// polygon's file stays version 1.
TEST(Ring_hierarchy, JsonVersion2KeepsTheRings) {
  CGAL::Random random(53);
  const Hierarchy h = buildable(random, 2, 2, 1);
  std::ostringstream text;
  write_hierarchy_json(text, to_document(h));
  EXPECT_NE(text.str().find("\"version\": 2"), std::string::npos);
  EXPECT_NE(text.str().find("\"rings\": ["), std::string::npos);
  std::istringstream in(text.str());
  const Hierarchy_document doc = read_hierarchy_json(in, "rings.json");
  EXPECT_TRUE(doc.topology.rings() == h.topology().rings());
  EXPECT_EQ(doc.topology.triangles(), h.topology().triangles());
  EXPECT_EQ(doc.topology.root(), h.topology().root());
  EXPECT_TRUE(verify_hierarchy<Epick_hierarchy_traits>(doc.topology, points_of<Epick_hierarchy_traits>(doc)));

  const Hierarchy polygon(random_set<Epick>(2, 12, random));
  std::ostringstream one;
  write_hierarchy_json(one, to_document(polygon));
  EXPECT_NE(one.str().find("\"version\": 1"), std::string::npos);
  EXPECT_EQ(one.str().find("\"rings\""), std::string::npos);
}

TEST(Ring_hierarchy, JsonRefusesRingsThatDoNotAddUp) {
  CGAL::Random random(59);
  const Hierarchy h = buildable(random, 1, 1, 1);
  std::ostringstream text;
  write_hierarchy_json(text, to_document(h));
  const std::string good = text.str();
  const auto refusal = [](std::string changed) {
    std::istringstream in(changed);
    try {
      read_hierarchy_json(in, "rings.json");
    } catch (const File_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::size_t size = good.find("\"size\":", good.find("\"rings\""));
  std::string changed = good;
  changed.insert(size + 7, "1");  // ring 0 becomes ten times larger and more
  EXPECT_NE(refusal(changed).find("rings"), std::string::npos) << refusal(changed);
  std::string hole_kind = good;
  const std::size_t part = hole_kind.find("\"part\":0");
  ASSERT_NE(part, std::string::npos);
  hole_kind.replace(part, 8, "\"part\":1");
  EXPECT_NE(refusal(hole_kind).find("not outer"), std::string::npos) << refusal(hole_kind);
}

// Shape s moved by a rotation about the origin, a scale and a shift.
Shape_2d moved(const Shape_2d& shape, double angle, double scale, Point_2d shift) {
  Shape_2d out = shape;
  const double c = std::cos(angle), sn = std::sin(angle);
  for (Polygon_2d& ring : out.rings)
    for (Point_2d& p : ring) p = {shift.x + scale * (c * p.x - sn * p.y), shift.y + scale * (sn * p.x + c * p.y)};
  return out;
}

double largest_gap(const Polygon_2d& a, const Polygon_2d& b) {
  double gap = 0;
  for (std::size_t i = 0; i < a.size(); ++i) gap = std::max(gap, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  return gap;
}

double diagonal(const Polygon_2d& points) {
  double lo_x = points[0].x, hi_x = lo_x, lo_y = points[0].y, hi_y = lo_y;
  for (const Point_2d& p : points)
    lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  return std::hypot(hi_x - lo_x, hi_y - lo_y);
}

// The blend of a shape with holes and parts and its copy turned, scaled and
// shifted is the shape at the blended scale, wherever the placement puts
// it: every ring's root is placed in its parent root's frame, so the holes
// and the other parts keep their places relative to the first part.
TEST(Ring_blend, SimilarCopiesBlendIntoTheSimilarShapeInBetween) {
  CGAL::Random random(71);
  for (int round = 0; round < 16; ++round) {
    const std::vector<Shape_2d> one = random_shapes(random, 1, 1 + round % 2, 1 + round % 3);
    const Shape_2d copy = moved(one[0], 0.2 + 0.3 * round, 1.0 + 0.25 * round, {40.0 * round, -25.0});
    std::optional<Hierarchy> h;
    try {
      h.emplace(build({one[0], copy}));
    } catch (const Construction_error&) {
      continue;  // as in EveryLevelOfRandomShapesWithHolesAndPartsIsValid
    }
    Blender blender(make_numeric_hierarchy(*h));
    const Polygon_2d shape = joined_points(one[0]);
    for (double t : {0.0, 0.3, 0.5, 1.0}) {
      const Polygon_2d out = blender.blend({1 - t, t});
      const double scale = 1.0 + t * 0.25 * round;
      const Polygon_2d expected = joined_points(moved(one[0], 0.0, scale, {0, 0}));
      const Rigid_motion m = rigid_fit(expected, out);
      Polygon_2d placed;
      for (const Point_2d& p : expected) placed.push_back(m(p));
      EXPECT_LE(largest_gap(placed, out), 1e-9 * diagonal(shape) * scale) << "round " << round << ", t = " << t;
      const Shape_report report = check_valid(shape_of(h->topology().rings(), out));
      EXPECT_TRUE(report) << "round " << round << ", t = " << t << ": " << report.reason;
    }
  }
}

// The blend of shapes that differ by small changes to each vertex: every
// frame is a valid shape with its holes in their parts, and a sole weight
// gives that shape exactly.
TEST(Ring_blend, BlendsOfCloseShapesAreValidShapes) {
  CGAL::Random random(73);
  std::size_t blended = 0;
  for (int round = 0; round < 8; ++round) {
    const Shape_2d base = random_shapes(random, 1, 1 + round % 2, 1 + round % 3)[0];
    std::vector<Shape_2d> shapes = {base};
    for (int s = 0; s < 2; ++s) {
      Shape_2d changed = base;
      do {
        changed = base;
        for (Polygon_2d& ring : changed.rings)
          for (Point_2d& p : ring) p = {p.x + random.get_double(-0.3, 0.3), p.y + random.get_double(-0.3, 0.3)};
      } while (!check_valid(changed));
      shapes.push_back(changed);
    }
    std::optional<Hierarchy> h;
    try {
      h.emplace(build(shapes));
    } catch (const Construction_error&) {
      continue;
    }
    const Numeric_hierarchy numeric = make_numeric_hierarchy(*h);
    Blender blender(numeric);
    for (const std::vector<double>& w : {std::vector<double>{1, 1, 1}, {0.6, 0.3, 0.1}, {0.1, 0.1, 0.8}}) {
      const Shape_report report = check_valid(shape_of(h->topology().rings(), blender.blend(w)));
      EXPECT_TRUE(report) << "round " << round << ": " << report.reason;
    }
    for (std::size_t s = 0; s < 3; ++s) {
      std::vector<double> sole(3, 0.0);
      sole[s] = 1.0;
      EXPECT_EQ(blender.blend(sole), joined_points(shapes[s]));
    }
    ++blended;
  }
  EXPECT_GE(blended, 5u);
}

TEST(Ring_blend, RepairAndRelaxationOfRingsAreRefused) {
  CGAL::Random random(61);
  const Numeric_hierarchy h = make_numeric_hierarchy(buildable(random, 2, 1, 1));
  for (bool repair : {true, false}) {
    Blender_options options;
    options.repair = repair;
    options.relaxation_steps = repair ? 0 : 4;
    try {
      Blender blender(h, options);
      FAIL() << "accepted";
    } catch (const Invalid_input& e) {
      EXPECT_NE(std::string(e.what()).find("not supported yet"), std::string::npos) << e.what();
    }
  }
}

// Glyphs with counters and dots in four fonts (tests/data/glyph-rings),
// corresponded ring by ring to 200 vertices: a set's hierarchy either
// builds, verifies and blends into valid shapes with the glyph's rings at
// every weight tried, or ends in a Construction_error naming the rings left
// (doc/hierarchy.md, Rings: a part with two holes can stay blocked, as B's).
TEST(Ring_glyphs, GlyphSetsBuildVerifyAndBlendIntoValidShapes) {
  const std::vector<std::string> fonts = {"dejavusans", "dejavuserif", "liberationsans", "liberationserif"};
  std::size_t built = 0;
  for (const std::string letter : {"O", "A", "B", "D", "P", "8", "4", "small-e", "small-i"}) {
    std::vector<Shape_2d> read;
    for (const std::string& font : fonts)
      read.push_back(read_shape(data_dir() + "/glyph-rings/glyph-" + font + "-" + letter + ".poly"));
    const std::vector<Shape_2d> shapes = corresponding_shapes(read, 200);
    std::optional<Hierarchy> h;
    try {
      h.emplace(build(shapes));
    } catch (const Construction_error& e) {
      EXPECT_NE(std::string(e.what()).find("rings above their root triangle: ring"), std::string::npos) << e.what();
      continue;
    }
    ++built;
    const Verification_result verdict = verify_hierarchy(*h);
    ASSERT_TRUE(verdict) << letter << ": " << verdict.message();
    Blender blender(make_numeric_hierarchy(*h));
    for (const std::vector<double>& w : {std::vector<double>{1, 1, 1, 1}, {0.7, 0.1, 0.1, 0.1}, {0, 0.5, 0, 0.5}}) {
      const Shape_2d out = shape_of(h->topology().rings(), blender.blend(w));
      const Shape_report report = check_valid(out);
      EXPECT_TRUE(report) << letter << ": " << report.reason;
      EXPECT_EQ(out.hole_count(), read[0].hole_count()) << letter;
    }
  }
  EXPECT_GE(built, 8u);
}

// Groups of vertices spread over every ring: one group per ring's input
// vertices. Every ring's root carries the groups of its vertices (depth 0),
// and every triangle is reached by every group through the link graph,
// which joins each ring's root to the root that places it.
TEST(Ring_blend, WeightGroupsReachEveryRing) {
  CGAL::Random random(79);
  for (int round = 0; round < 3; ++round) {
    const Hierarchy h = buildable(random, 2, 1 + round % 2, 1 + round);
    const Hierarchy_topology& t = h.topology();
    const Hierarchy_rings& rings = t.rings();
    std::vector<Vertex_group> groups;
    for (std::size_t j = 0; j < rings.count(); ++j) {
      const auto first = static_cast<Vertex_id>(rings.first_vertex(j));
      groups.push_back({{{first, static_cast<Vertex_id>(first + rings.sizes[j] - 1)}}, false});
    }
    const Weight_field field(t, groups, 4.0);
    const auto ring_of = [&](Vertex_id v) {
      std::size_t j = 0;
      while (v >= rings.first_vertex(j) + rings.sizes[j]) ++j;
      return j;
    };
    for (std::size_t j = 0; j < rings.count(); ++j) {
      const Hierarchy_triangle& root = t.triangles()[t.ring_root(j)];
      for (Vertex_id v : {root.detail, root.base[0], root.base[1]})
        if (v < rings.vertex_count()) EXPECT_EQ(field.depth(ring_of(v), t.ring_root(j)), 0u);
    }
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (std::size_t k = 0; k < t.triangles().size(); ++k)
        EXPECT_LT(field.depth(g, k), t.triangles().size()) << "group " << g << ", triangle " << k;
  }
}
