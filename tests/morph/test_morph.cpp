// The front door: blend_shapes, Morph and Spec_morph against the engines
// they stand in front of, over any point type.
#include "test_support.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/correspondence/resample.h>
#include <polyblend/handover.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/morph.h>

#include <CGAL/Polygon_2.h>
#include <gtest/gtest.h>

#include <array>
#include <utility>

using namespace polyblend;
using namespace polyblend_test;

namespace {

// The engines' blend of the same shapes, step by step.
Polygon_2d engine_blend(const std::vector<Polygon_2d>& shapes, const std::vector<double>& weights) {
  return blend(make_numeric_hierarchy(Compatible_hierarchy_2<>(kernel_points(shapes))), weights);
}

std::vector<Polygon_2d> corpus_shapes(const std::string& set) { return read_shape_files(set_files(set)); }

struct Plain_point {
  float x, y;
};

}  // namespace

TEST(Front_door, BlendShapesTakesAnyPointTypeAndIsTheEnginesBlend) {
  const std::vector<Polygon_2d> shapes = corpus_shapes("paper-bird-donkey-n200");
  const std::vector<double> weights{0.3, 0.7};
  const Polygon_2d expected = engine_blend(shapes, weights);
  EXPECT_EQ(blend_shapes(shapes, weights), expected);
  std::vector<CGAL::Polygon_2<Epick>> cgal;
  std::vector<std::vector<std::array<double, 2>>> arrays;
  std::vector<std::vector<std::pair<double, double>>> pairs;
  for (const Polygon_2d& shape : shapes) {
    cgal.emplace_back(), arrays.emplace_back(), pairs.emplace_back();
    for (const Point_2d& p : shape)
      cgal.back().push_back(Epick::Point_2(p.x, p.y)), arrays.back().push_back({p.x, p.y}),
          pairs.back().push_back({p.x, p.y});
  }
  EXPECT_EQ(blend_shapes(cgal, weights), expected);
  EXPECT_EQ(blend_shapes(arrays, weights), expected);
  EXPECT_EQ(blend_shapes(pairs, weights), expected);
  // Exact points are rounded to doubles; these are doubles already.
  std::vector<std::vector<Epeck::Point_2>> exact;
  for (const Polygon_2d& shape : shapes) {
    exact.emplace_back();
    for (const Point_2d& p : shape) exact.back().emplace_back(p.x, p.y);
  }
  EXPECT_EQ(blend_shapes(exact, weights), expected);
  // An accessor of one's own: a point type of floats, scaled on the way in.
  const std::vector<std::vector<Plain_point>> floats{{{0, 0}, {4, 0}, {4, 3}, {0, 3}},
                                                     {{0, 0}, {2, 0}, {2, 5}, {0, 5}}};
  const Polygon_2d doubled = blend_shapes(floats, {1, 0}, [](const Plain_point& p) {
    return Point_2d{2.0 * p.x, 2.0 * p.y};
  });
  EXPECT_NEAR(doubled[2].x, 8, 1e-12);
  EXPECT_NEAR(doubled[2].y, 6, 1e-12);
  EXPECT_EQ(blend_shapes(floats, {1, 1}), blend_shapes(floats, {1, 1}, Point_accessor()));
}

TEST(Front_door, MorphGoesThroughItsShapesInOrder) {
  const std::vector<Polygon_2d> shapes = corpus_shapes("paper-dog-duck-turkey-n250");
  Morph morph(shapes);
  EXPECT_FALSE(morph.corresponded());
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const Polygon_2d& frame = morph.at(static_cast<double>(s) / (shapes.size() - 1));
    for (std::size_t i = 0; i < frame.size(); ++i) {
      EXPECT_NEAR(frame[i].x, shapes[s][i].x, 1e-9) << "shape " << s << ", vertex " << i;
      EXPECT_NEAR(frame[i].y, shapes[s][i].y, 1e-9) << "shape " << s << ", vertex " << i;
    }
  }
  const Polygon_2d between = morph.at(0.3);
  EXPECT_EQ(between, morph.blend(morph_weights_at(3, 0.3)));
  EXPECT_EQ(morph_weights_at(3, 0.25), (std::vector<double>{0.5, 0.5, 0.0}));
  EXPECT_EQ(morph_weights_at(3, 1.0), (std::vector<double>{0.0, 0.0, 1.0}));
  EXPECT_THROW(morph.at(1.5), Invalid_input);
  EXPECT_THROW(morph.blend({1, 1}), Invalid_input);  // two weights for three shapes
}

TEST(Front_door, MorphOwnsWhatItUsesAndMoves) {
  const std::vector<Polygon_2d> shapes = corpus_shapes("paper-bird-donkey-n200");
  const Polygon_2d expected = engine_blend(shapes, {0.5, 0.5});
  std::vector<Morph> morphs;
  for (int k = 0; k < 9; ++k) morphs.emplace_back(shapes);  // the vector moves them as it grows
  for (Morph& m : morphs) EXPECT_EQ(m.blend({0.5, 0.5}), expected);
  Morph moved = std::move(morphs.back());
  EXPECT_EQ(moved.blend({0.5, 0.5}), expected);
}

TEST(Front_door, OutlinesOfDifferentVertexCountsAreCorresponded) {
  const std::vector<Polygon_2d> outlines{read_shape_file(data_dir() + "/../../examples/shapes/star.wkt"),
                                         read_shape_file(data_dir() + "/../../examples/shapes/heart.svg")};
  ASSERT_NE(outlines[0].size(), outlines[1].size());
  Morph morph(outlines);
  EXPECT_TRUE(morph.corresponded());
  const std::size_t n = std::max(outlines[0].size(), outlines[1].size());
  for (const Polygon_2d& shape : morph.shapes()) EXPECT_EQ(shape.size(), n);
  EXPECT_EQ(morph.shapes(), corresponding_outlines(outlines, n));
  for (double t : {0.0, 1.0}) EXPECT_TRUE(check_simple(morph.at(t))) << "t = " << t;
  // Halfway a small loop forms at the heart's cusp; the repair mends it.
  Morph_options repairing;
  repairing.blend.repair = true;
  Morph repaired(outlines, repairing);
  for (double t = 0; t <= 1; t += 0.125) EXPECT_TRUE(check_simple(repaired.at(t))) << "t = " << t;
}

TEST(Front_door, BadShapesAreRefusedNamingTheShape) {
  const std::vector<Polygon_2d> bowtie{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 0}, {1, 1}, {1, 0}, {0, 1}}};
  try {
    Morph morph(bowtie);
    FAIL() << "a self-intersecting shape was taken";
  } catch (const Invalid_input& e) {
    EXPECT_EQ(e.shape(), 1u);
  }
}

TEST(Front_door, SpecMorphIsTheSpecsBlendAndMoves) {
  const std::string spec = data_dir() + "/../../examples/specs/dog-to-duck-via-turkey.json";
  Spec_morph reference(spec);
  const Polygon_2d at_half = reference.frame(0.5);
  Spec_morph moved = std::move(reference);
  EXPECT_EQ(moved.frame(0.5), at_half);
  EXPECT_EQ(moved.shapes().size(), moved.spec().shapes.size());
  // Its first frame is its first keyframe's weights, which weigh the first shape only.
  const Polygon_2d& first = moved.frame(0.0);
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_NEAR(first[i].x, moved.shapes()[0][i].x, 1e-9);
}
