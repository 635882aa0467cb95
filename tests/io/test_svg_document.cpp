// SVG documents: which shapes count as drawn, transforms and shape elements
// against the path data they stand for, choosing an outline by id or
// number, and refusals that list what there is to choose from.
#include "test_support.h"

#include <polyblend/io/poly.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/io/svg_document.h>
#include <polyblend/io/svg_path.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

using namespace polyblend;

namespace {

const std::string icons = POLYBLEND_TEST_DATA_DIR "/svg/";

// The document with the shapes given, in SVG's own coordinates.
std::string document(const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">\n" + body + "\n</svg>\n";
}

Svg_file_options unflipped() {
  Svg_file_options options;
  options.flip_y = false;
  return options;
}

Polygon_2d read(const std::string& text, Svg_file_options options = unflipped()) {
  std::istringstream in(text);
  return read_svg_document(in, "d.svg", options);
}

Polygon_2d with_id(const std::string& text, const std::string& id) {
  Svg_file_options options = unflipped();
  options.id = id;
  return read(text, options);
}

std::string refusal(const std::string& text, Svg_file_options options = unflipped()) {
  try {
    read(text, options);
  } catch (const File_error& e) {
    return e.what();
  }
  return "accepted";
}

Polygon_2d path(const std::string& d) {
  Svg_path_options options;
  options.flip_y = false;
  return read_svg_path(d, options);
}

double largest_gap(const Polygon_2d& a, const Polygon_2d& b) {
  if (a.size() != b.size()) return INFINITY;
  double gap = 0;
  for (std::size_t i = 0; i < a.size(); ++i) gap = std::max(gap, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  return gap;
}

}  // namespace

// --- What counts as drawn -------------------------------------------------

TEST(Svg_document, TheInvisibleFrameOfIconSetsIsNotTheShape) {
  // The frame path comes first and is larger; only the heart is filled.
  const Polygon_2d heart = read_svg_file(icons + "material-style-heart.svg");
  Svg_path_options flipped;
  EXPECT_EQ(heart, read_svg_path("M12 20.5 4.2 12.9C2.1 10.8 2.3 7.2 4.7 5.5c1.9-1.4 4.6-1.1 6.2.7L12 7.4l1.1-1.2c1."
                                 "6-1.8 4.3-2.1 6.2-.7 2.4 1.7 2.6 5.3.5 7.4z",
                                 flipped));
  const Polygon_2d tabler = read_svg_file(icons + "tabler-style-heart-filled.svg");
  EXPECT_GT(tabler.size(), 20u);
  for (const Point_2d& p : tabler) EXPECT_TRUE(p.x > 1 && p.x < 23 && p.y < -1 && p.y > -23) << p.x << " " << p.y;
}

TEST(Svg_document, ShapesThatAreNotFilledDoNotCount) {
  const std::string square = "<path d=\"M0 0 H50 V50 H0 Z\"/>";
  for (const std::string& hidden :
       {"<path fill=\"none\" d=\"M0 0 H90 V90 Z\"/>", "<path fill=\"transparent\" d=\"M0 0 H90 V90 Z\"/>",
        "<path style=\"fill: none\" d=\"M0 0 H90 V90 Z\"/>", "<path fill-opacity=\"0\" d=\"M0 0 H90 V90 Z\"/>",
        "<path visibility=\"hidden\" d=\"M0 0 H90 V90 Z\"/>", "<g display=\"none\"><path d=\"M0 0 H90 V90 Z\"/></g>",
        "<g opacity=\"0\"><path d=\"M0 0 H90 V90 Z\"/></g>", "<g style=\"opacity:0%\"><path d=\"M0 0 H90 V90 Z\"/></g>",
        "<defs><path id=\"template\" d=\"M0 0 H90 V90 Z\"/></defs>",
        "<clipPath><rect width=\"90\" height=\"90\"/></clipPath>", "<path d=\"M0 0 H90 Z\"/>", "<path d=\"\"/>",
        "<line x1=\"0\" y1=\"0\" x2=\"90\" y2=\"90\"/>", "<rect width=\"0\" height=\"5\"/>", "<circle r=\"0\"/>",
        "<title>a square</title><desc>and nothing else</desc>", "<metadata><path d=\"M0 0 H90 V90 Z\"/></metadata>",
        "<editor:path xmlns:editor=\"urn:editor\" d=\"M0 0 H90 V90 Z\"/>"}) {
    EXPECT_EQ(read(document(hidden + square)), path("M0 0 H50 V50 H0 Z")) << hidden;
    EXPECT_EQ(read(document(square + hidden)), path("M0 0 H50 V50 H0 Z")) << hidden;
  }
}

TEST(Svg_document, FillIsInheritedAndCanBeTurnedBackOn) {
  const std::string text = document(
      "<g fill=\"none\"><path d=\"M0 0 H90 V90 Z\"/><g><path fill=\"red\" d=\"M0 0 H50 V50 Z\"/></g></g>"
      "<g visibility=\"hidden\"><path visibility=\"visible\" d=\"M0 0 H10 V10 Z\"/></g>");
  EXPECT_NE(refusal(text).find("2 outlines are filled"), std::string::npos) << refusal(text);
  EXPECT_EQ(read(document("<g fill=\"none\"><path d=\"M0 0 H90 V90 Z\"/><path fill=\"inherit\" d=\"M1 1 H9 V9 Z\"/>"
                          "<path fill=\"#000\" d=\"M0 0 H50 V50 Z\"/></g>")),
            path("M0 0 H50 V50 Z"));
}

TEST(Svg_document, StyleSheetsDecideByOrderAndSpecificity) {
  const std::string shapes =
      "<path class=\"frame a\" d=\"M0 0 H90 V90 Z\"/><path id=\"kept\" class=\"frame\" d=\"M0 0 H50 V50 Z\"/>";
  // .frame hides both, #kept (more specific) shows one again; the style
  // attribute beats every rule, and a presentation attribute loses to all.
  EXPECT_EQ(read(document("<style>/* frames */ .frame { fill: none } #kept{fill:black}</style>" + shapes)),
            path("M0 0 H50 V50 Z"));
  EXPECT_EQ(read(document("<style>#kept{fill:black} .frame{fill:none}</style>" + shapes)), path("M0 0 H50 V50 Z"));
  EXPECT_EQ(read(document("<style><![CDATA[path.a, * { fill: none !important; }]]></style>"
                          "<path fill=\"red\" d=\"M0 0 H90 V90 Z\"/><path style=\"fill:red\" d=\"M0 0 H50 V50 Z\"/>")),
            path("M0 0 H50 V50 Z"));
  EXPECT_EQ(read(document("<style>.frame{stroke:none} g path { stroke: red }</style><path d=\"M0 0 H50 V50 Z\"/>")),
            path("M0 0 H50 V50 Z"));  // rules that set no drawing property are ignored, whatever their selector
}

TEST(Svg_document, StyleSheetsItCannotFollowAreRefused) {
  EXPECT_NE(refusal(document("<style>g > path { fill: none }</style><path d=\"M0 0 H50 V50 Z\"/>"))
                .find("d.svg:2: <style>: the selector \"g > path\" sets fill, and polyblend follows element, class, "
                      "id and * selectors only"),
            std::string::npos);
  EXPECT_NE(refusal(document("<style>@media print { path { display: none } }</style><path d=\"M0 0 H50 V50 Z\"/>"))
                .find("the at-rule \"@media print\" may set display"),
            std::string::npos);
}

// --- Transforms and shape elements -----------------------------------------

TEST(Svg_document, TransformsOfTheShapeAndItsAncestorsCompose) {
  const std::string d = "M1 2 L11 2 L11 6 L1 6 Z";
  const Polygon_2d own = path(d);
  auto mapped = [&](double a, double b, double c, double dd, double e, double f) {
    Polygon_2d out;
    for (const Point_2d& p : own) out.push_back({a * p.x + c * p.y + e, b * p.x + dd * p.y + f});
    return out;
  };
  EXPECT_EQ(
      read(document("<g transform=\"translate(10 5)\"><g transform=\"scale(2)\"><path d=\"" + d + "\"/></g></g>")),
      mapped(2, 0, 0, 2, 10, 5));
  EXPECT_EQ(read(document("<path transform=\"translate(10,5) scale(2)\" d=\"" + d + "\"/>")),
            mapped(2, 0, 0, 2, 10, 5));
  EXPECT_EQ(read(document("<path transform=\"matrix(1 2 3 4 5 6)\" d=\"" + d + "\"/>")), mapped(1, 2, 3, 4, 5, 6));
  EXPECT_EQ(read(document("<svg x=\"7\" y=\"-3\"><path d=\"" + d + "\"/></svg>")), mapped(1, 0, 0, 1, 7, -3));
  // rotate(a cx cy) is translate(cx cy) rotate(a) translate(-cx -cy).
  std::mt19937 random(17);
  std::uniform_real_distribution<double> number(-50, 50);
  for (int trial = 0; trial < 100; ++trial) {
    const double angle = number(random), cx = number(random), cy = number(random), skew = number(random) / 2;
    const double r = angle * std::acos(-1.0) / 180, s = std::tan(skew * std::acos(-1.0) / 180);
    const double c = std::cos(r), n = std::sin(r);
    const std::string rotate = "rotate(" + format_double(angle) + " " + format_double(cx) + " " + format_double(cy) +
                               ") skewX(" + format_double(skew) + ")";
    const Polygon_2d expected = [&] {
      Polygon_2d out;
      for (const Point_2d& p : own) {
        const double x = p.x + s * p.y - cx, y = p.y - cy;
        out.push_back({c * x - n * y + cx, n * x + c * y + cy});
      }
      return out;
    }();
    EXPECT_LT(largest_gap(read(document("<path transform=\"" + rotate + "\" d=\"" + d + "\"/>")), expected), 1e-12)
        << rotate;
  }
}

TEST(Svg_document, ShapeElementsAreThePathsTheyStandFor) {
  EXPECT_EQ(read(document("<rect x=\"1\" y=\"2\" width=\"10\" height=\"4\"/>")), path("M1 2 H11 V6 H1 Z"));
  EXPECT_EQ(read(document("<rect x=\"1px\" y=\"2\" width=\"10\" height=\"4\" rx=\"1\"/>")),
            path("M2 2 H10 A1 1 0 0 1 11 3 V5 A1 1 0 0 1 10 6 H2 A1 1 0 0 1 1 5 V3 A1 1 0 0 1 2 2 Z"));
  EXPECT_EQ(read(document("<rect width=\"10\" height=\"4\" ry=\"9\"/>")),  // rx = ry, both clamped
            path("M5 0 H5 A5 2 0 0 1 10 2 V2 A5 2 0 0 1 5 4 H5 A5 2 0 0 1 0 2 V2 A5 2 0 0 1 5 0 Z"));
  EXPECT_EQ(read(document("<circle cx=\"50\" cy=\"40\" r=\"10\"/>")),
            path("M60 40 A10 10 0 0 1 40 40 A10 10 0 0 1 60 40 Z"));
  EXPECT_EQ(read(document("<ellipse cx=\"50\" cy=\"40\" rx=\"10\" ry=\"5\"/>")),
            path("M60 40 A10 5 0 0 1 40 40 A10 5 0 0 1 60 40 Z"));
  EXPECT_EQ(read(document("<polygon points=\"0,0 10,0 10,10\"/>")), path("M0 0 L10 0 L10 10 Z"));
  EXPECT_EQ(read(document("<polyline points=\"0 0, 10 0 10 10\"/>")), path("M0 0 L10 0 L10 10 Z"));
}

TEST(Svg_document, ToleranceIsInTheUnitsOfTheDocument) {
  // A circle of radius 1 scaled by 100: every chord must stay within 0.01
  // of the circle of radius 100, as if it had been drawn at that size.
  Svg_file_options options = unflipped();
  options.tolerance = 0.01;
  const Polygon_2d scaled = read(document("<circle transform=\"scale(100)\" r=\"1\"/>"), options);
  const Polygon_2d drawn = read(document("<circle r=\"100\"/>"), options);
  EXPECT_EQ(scaled.size(), drawn.size());
  for (std::size_t i = 0; i < scaled.size(); ++i) {
    const Point_2d &a = scaled[i], &b = scaled[(i + 1) % scaled.size()];
    EXPECT_GT(std::hypot((a.x + b.x) / 2, (a.y + b.y) / 2), 100 - 0.01 * (1 + 1e-9));
  }
}

TEST(Svg_document, FlipsAfterTheTransforms) {
  Svg_file_options options;
  EXPECT_EQ(read(document("<g transform=\"translate(0 10)\"><polygon points=\"0,0 10,0 10,10\"/></g>"), options),
            (Polygon_2d{{0, -10}, {10, -10}, {10, -20}}));
}

TEST(Svg_document, AUseDrawsWhatItRefersToWhereItIs) {
  const std::string triangle = "<path id=\"t\" d=\"M0 0 L10 0 L10 10 Z\"/>";
  const Polygon_2d moved = path("M5 1 L15 1 L15 11 Z");
  EXPECT_EQ(read(document("<defs>" + triangle + "</defs><use href=\"#t\" x=\"5\" y=\"1\"/>")), moved);
  EXPECT_EQ(read(document("<defs>" + triangle +
                          "</defs><use xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
                          "xlink:href=\"#t\" transform=\"translate(5 1)\"/>")),
            moved);
  // A symbol without a viewBox is drawn in the use's coordinates; the use's
  // fill, not the template's surroundings, is inherited.
  EXPECT_EQ(read(document("<defs fill=\"none\"><symbol id=\"s\">" + triangle +
                          "</symbol></defs><use href=\"#s\" x=\"5\" y=\"1\"/>")),
            moved);
  EXPECT_NE(
      refusal(document("<defs>" + triangle + "</defs><use href=\"#t\" fill=\"none\"/>")).find("no outline is filled"),
      std::string::npos);
  // Drawn twice (as itself and through the use), the outline is two.
  EXPECT_NE(refusal(document(triangle + "<use href=\"#t\" x=\"20\"/>")).find("2 outlines are filled"),
            std::string::npos);
}

TEST(Svg_document, UsesThatCannotBeDrawnAreRefused) {
  EXPECT_EQ(refusal(document("<use href=\"#nothing\"/>")), "d.svg:2: <use> refers to #nothing, which no element has");
  EXPECT_EQ(refusal(document("<use href=\"other.svg#a\"/>")),
            "d.svg:2: <use> refers to \"other.svg#a\", not to an element of this document (#id)");
  EXPECT_EQ(refusal(document("<g id=\"a\"><path d=\"M0 0 H5 V5 Z\"/><use href=\"#a\"/></g>")),
            "d.svg:2: <use> refers to #a, which contains it");
  EXPECT_EQ(refusal(document("<symbol id=\"s\" viewBox=\"0 0 1 1\"><path d=\"M0 0 H5 V5 Z\"/></symbol>"
                             "<use href=\"#s\"/>")),
            "d.svg:2: <use> of a <symbol> with a viewBox, which polyblend does not map");
  // Ten uses of the level below at each level: 10^6 drawings of a path pass
  // the vertex cap, 10^7 of an empty group the cap on visited elements.
  auto expansion = [](const std::string& bottom, int levels) {
    std::string nested = "<defs><g id=\"g0\">" + bottom + "</g>";
    for (int level = 1; level <= levels; ++level) {
      nested += "<g id=\"g" + std::to_string(level) + "\">";
      for (int k = 0; k < 10; ++k) nested += "<use href=\"#g" + std::to_string(level - 1) + "\"/>";
      nested += "</g>";
    }
    return document(nested + "</defs><use href=\"#g" + std::to_string(levels) + "\"/>");
  };
  EXPECT_NE(refusal(expansion("<path d=\"M0 0 H5 V5 Z\"/>", 6)).find("the most polyblend reads of a shape"),
            std::string::npos);
  EXPECT_EQ(refusal(expansion("", 7)),
            "d.svg: the document draws more than 1000000 elements, counting each <use> of one");
}

// --- Choosing an outline ---------------------------------------------------

TEST(Svg_document, SeveralFilledOutlinesAreRefusedWithTheirNumbers) {
  const std::string message =
      refusal(document("<path id=\"ring\" d=\"M0 0 H10 V10 H0 Z M2 2 H8 V8 H2 Z\"/>\n"
                       "<circle cx=\"50\" cy=\"50\" r=\"3\" fill=\"none\"/>\n"
                       "<rect x=\"20\" width=\"5\" height=\"5\"/>"));
  EXPECT_EQ(message,
            "d.svg: 3 outlines are filled, and an outline is one of them (read the file as a shape with holes and "
            "parts, as polyblend check does); choose one as d.svg#N or d.svg#id:\n"
            "  #0 <path id=\"ring\"> on line 2, subpath 1 of 2: 4 vertices, area 100\n"
            "  #1 <path id=\"ring\"> on line 2, subpath 2 of 2: 4 vertices, area 36\n"
            "  #3 <rect> on line 4: 4 vertices, area 25");
}

TEST(Svg_document, AnOutlineIsChosenByIdOrByNumber) {
  const std::string text = document(
      "<path id=\"ring\" d=\"M0 0 H10 V10 H0 Z M2 2 H8 V8 H2 Z\"/>"
      "<g id=\"group\"><circle id=\"dot\" cx=\"50\" cy=\"50\" r=\"3\" fill=\"none\"/></g>"
      "<rect id=\"box\" x=\"20\" width=\"5\" height=\"5\"/>");
  EXPECT_EQ(with_id(text, "box"), path("M20 0 H25 V5 H20 Z"));
  EXPECT_EQ(with_id(text, "dot"), with_id(text, "group"));  // chosen, so read though not filled
  Svg_file_options options = unflipped();
  options.outline = 1;
  EXPECT_EQ(read(text, options), path("M2 2 H8 V8 H2 Z"));
  EXPECT_NE(refusal(text,
                    [] {
                      Svg_file_options o = unflipped();
                      o.id = "ring";
                      return o;
                    }())
                .find("the element \"ring\" has 2 outlines, and polyblend reads one outline per shape; choose one as "
                      "d.svg#N:\n  #0 <path id=\"ring\">"),
            std::string::npos);
  EXPECT_EQ(refusal(text,
                    [] {
                      Svg_file_options o = unflipped();
                      o.id = "nothing";
                      return o;
                    }()),
            "d.svg: no element has the id \"nothing\"");
  options.outline = 4;
  EXPECT_NE(refusal(text, options).find("d.svg: there is no outline #4; the outlines are:\n  #0"), std::string::npos);
  options.id = "box";
  EXPECT_THROW(read(text, options), Invalid_input);
}

TEST(Svg_document, IconsThatAreNotOneFilledOutlineAreRefusedClearly) {
  auto file_refusal = [](const std::string& name) {
    try {
      read_shape_file(name);
    } catch (const File_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string outline = icons + "tabler-style-heart-outline.svg";
  EXPECT_EQ(file_refusal(outline), outline + ": no outline is filled (strokes are not outlines); choose one as " +
                                       outline + "#N or " + outline + "#id:\n" +
                                       "  #0 <path> on line 13: 4 vertices, area 576 (not drawn: fill none)\n"
                                       "  #1 <path> on line 14: 39 vertices, area 190.233 (not drawn: fill none)");
  const std::string person = icons + "material-style-person.svg";
  EXPECT_NE(file_refusal(person).find(person + ": 2 outlines are filled"), std::string::npos);
  EXPECT_NE(file_refusal(person + "#person").find("the element \"person\" has 2 outlines"), std::string::npos);
  EXPECT_EQ(file_refusal(person + "#7").rfind(person + ": there is no outline #7", 0), 0u);
  EXPECT_EQ(file_refusal(person + "#12345678901"), person + ": there is no outline #12345678901");
  // The head and the body, each by its number.
  const Polygon_2d head = read_shape_file(person + "#1"), body = read_shape_file(person + "#2");
  EXPECT_LT(head.size() + body.size(), 100u);
  for (const Point_2d& p : head) EXPECT_LT(p.y, -3.9);  // above y = 12 in SVG's coordinates
  for (const Point_2d& p : body) EXPECT_GT(p.y, -20.1);
  const std::string user = icons + "tabler-style-user-filled.svg";
  EXPECT_NE(file_refusal(user).find("2 outlines are filled"), std::string::npos);
  EXPECT_EQ(read_shape_file(user + "#1").size(), 46u);
  const std::string text = document("<text x=\"0\" y=\"10\">label</text><path d=\"M0 0 H50 V50 Z\"/>");
  EXPECT_EQ(refusal(text),
            "d.svg:2: <text> is drawn, and polyblend reads outlines only; choose one as d.svg#N or "
            "d.svg#id:\n  #0 <path> on line 2: 3 vertices, area 1250");
}

TEST(Svg_document, ARotatedGroupIsRotated) {
  // The arrow points right in its path data; the group turns it a quarter
  // turn to point down the page, which is down after the flip too.
  const Polygon_2d arrow = read_shape_file(icons + "material-style-rotated.svg");
  double lowest = INFINITY;
  for (const Point_2d& p : arrow) lowest = std::min(lowest, p.y);
  EXPECT_NEAR(lowest, -20, 1e-9);  // the tip, (20, 12) turned about (12, 12) to (12, 20), flipped
}

TEST(Shape_file_name, SplitsAnSvgFragmentOnly) {
  EXPECT_EQ(split_shape_file_name("icons/a.svg#heart").file, "icons/a.svg");
  EXPECT_EQ(split_shape_file_name("icons/a.svg#heart").fragment, "heart");
  EXPECT_EQ(split_shape_file_name("a.svg#2").fragment, "2");
  EXPECT_EQ(split_shape_file_name("a#b.poly").file, "a#b.poly");
  EXPECT_EQ(split_shape_file_name("dir.svg#x/a.poly").file, "dir.svg#x/a.poly");
  EXPECT_EQ(split_shape_file_name("a.svg").fragment, "");
}

// --- Refusals of what is not an SVG polyblend can read ---------------------

TEST(Svg_document, MalformedDocumentsNameTheLineAndTheReason) {
  EXPECT_EQ(refusal("<svg>\n<path d=\"M0 0\">\n</svg>"), "d.svg:3: not well-formed XML: Start-end tags mismatch");
  EXPECT_EQ(refusal("<html/>"), "d.svg:1: the root element is <html>, not <svg>");
  EXPECT_EQ(refusal(document("<path d=\"M 0 0 L 10\"/>")),
            "d.svg:2: character 11 of the path data: expected a number, found the end of the path data");
  EXPECT_EQ(refusal(document("<g transform=\"rotate(1 2)\"><path d=\"M0 0 H5 V5 Z\"/></g>")),
            "d.svg:2: transform \"rotate(1 2)\": rotate with 2 arguments at character 1");
  EXPECT_EQ(refusal(document("<g transform=\"translate(+-1)\"/>")),
            "d.svg:2: transform \"translate(+-1)\": expected a number at character 11");
  EXPECT_EQ(refusal(document("<g transform=\"spin(1)\"/>")),
            "d.svg:2: transform \"spin(1)\": unknown transform function 'spin' at character 1");
  EXPECT_EQ(refusal(document("<rect width=\"5mm\" height=\"5\"/>")),
            "d.svg:2: width \"5mm\": the unit 'mm', where polyblend maps px only at character 2");
  EXPECT_EQ(refusal(document("<polygon points=\"0 0 1 1 2\"/>")),
            "d.svg:2: points \"0 0 1 1 2\": an x without its y at character 10");
  EXPECT_EQ(refusal(document("<svg viewBox=\"0 0 1 1\"><path d=\"M0 0 H5 V5 Z\"/></svg>")),
            "d.svg:2: a nested <svg> with a viewBox, which polyblend does not map");
  EXPECT_EQ(refusal(document("<path transform=\"scale(1e300)\" d=\"M0 0 H1e10 V1e10 Z\"/>")),
            "d.svg:2: the transform takes the shape beyond the range of doubles");
  EXPECT_EQ(refusal(document("<rect width=\"5\" height=\"1e999\"/>")),
            "d.svg:2: height \"1e999\": a number beyond the range of doubles at character 1");
  EXPECT_EQ(refusal(document("")), "d.svg: no shape (path, polygon, polyline, rect, circle, ellipse) has an outline");
  std::string deep;
  for (int k = 0; k < 300; ++k) deep = "<g>" + deep + "</g>";
  EXPECT_EQ(refusal(document(deep)), "d.svg: elements nested more than 256 deep");
  EXPECT_THROW(read_svg_file("/nonexistent/polyblend.svg"), File_error);
  Svg_file_options negative;
  negative.tolerance = -1;
  EXPECT_THROW(read(document("<path d=\"M0 0 H5 V5 Z\"/>"), negative), Invalid_input);
}

namespace {

Shape_2d read_as_shape(const std::string& text, Svg_file_options options = unflipped()) {
  std::istringstream in(text);
  return read_svg_shape_document(in, "d.svg", options);
}

std::string shape_refusal(const std::string& text) {
  return polyblend_test::file_refusal([&] { read_as_shape(text); });
}

}  // namespace

// The fill rule decides which subpaths of a compound path are holes: under
// evenodd every other nesting, under nonzero the subpaths inside which the
// winding number is 0; separate elements are parts.
TEST(Svg_shape, TheFillRuleDecidesTheHoles) {
  const std::string square = "M0 0 H10 V10 H0 Z", inner = "M3 3 H7 V7 H3 Z", reversed = "M3 3 V7 H7 V3 Z";
  for (const std::string& text :
       {document("<path fill-rule=\"evenodd\" d=\"" + square + inner + "\"/>"),
        document("<path d=\"" + square + reversed + "\"/>"),
        document("<style>.o { fill-rule: evenodd }</style><g class=\"o\"><path d=\"" + square + inner + "\"/></g>")}) {
    const Shape_2d shape = read_as_shape(text);
    EXPECT_EQ(shape.part_of, (std::vector<std::size_t>{Shape_2d::outer, 0})) << text;
    ASSERT_EQ(shape.rings.size(), 2u);
    EXPECT_EQ(shape.rings[0].size(), 4u);
    EXPECT_TRUE(check_valid(shape)) << text;
  }
  // A part inside a hole inside a part (evenodd): two parts and a hole, which
  // check_valid then refuses as an island in a lake.
  const Shape_2d island =
      read_as_shape(document("<path fill-rule=\"evenodd\" d=\"" + square + inner + "M4 4 H6 V6 H4 Z\"/>"));
  EXPECT_EQ(island.part_of, (std::vector<std::size_t>{Shape_2d::outer, 0, Shape_2d::outer}));
  EXPECT_FALSE(check_valid(island));
  const Shape_2d parts =
      read_as_shape(document("<rect width=\"4\" height=\"4\"/><circle cx=\"10\" cy=\"2\" r=\"1\"/>"));
  EXPECT_EQ(parts.part_of, (std::vector<std::size_t>{Shape_2d::outer, Shape_2d::outer}));
  // One filled outline is a polygon, as read_svg_document reads it.
  EXPECT_EQ(read_as_shape(document("<path d=\"" + square + "\"/>")).rings,
            std::vector<Polygon_2d>{read(document("<path d=\"" + square + "\"/>"))});
}

TEST(Svg_shape, OverlappingFillsAreRefused) {
  EXPECT_EQ(shape_refusal(document("<path d=\"M0 0 H10 V10 H0 Z M3 3 H7 V7 H3 Z\"/>")),
            "d.svg: outline #1 lies inside outline #0 and turns the same way: under fill-rule nonzero the fill covers "
            "both its sides, so it bounds no hole (turn it the other way, or use fill-rule evenodd):\n"
            "  #0 <path> on line 2, subpath 1 of 2: 4 vertices, area 100\n"
            "  #1 <path> on line 2, subpath 2 of 2: 4 vertices, area 16");
  EXPECT_NE(shape_refusal(document("<rect width=\"10\" height=\"10\"/><circle cx=\"5\" cy=\"5\" r=\"2\"/>"))
                .find("outline #1 lies inside the fill of outline #0, another element's: their fills overlap"),
            std::string::npos);
}
