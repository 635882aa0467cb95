// Bad input is refused with a message that says what, where and why: the
// .poly reader (file and line) and the shape validation (shape and vertex).
#include "test_support.h"

#include <polyblend/base/Error.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/svg_path.h>
#include <polyblend/io/text_file.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <type_traits>

using namespace polyblend;
using namespace polyblend_test;
using namespace std::string_literals;
using Point = Epick::Point_2;
using Hierarchy = Compatible_hierarchy_2<Epick_hierarchy_traits>;

namespace {

std::string read_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_poly(in, "s.poly");
  } catch (const File_error& e) {
    return e.what();
  }
  return "";
}

Invalid_input construction_error(const std::vector<std::vector<Point>>& shapes) {
  try {
    Hierarchy h(shapes);
  } catch (const Invalid_input& e) {
    return e;
  }
  return Invalid_input(Invalid_input::npos, Invalid_input::npos, "accepted");
}

const std::vector<Point> square{Point(0, 0), Point(1, 0), Point(1, 1), Point(0, 1)};

}  // namespace

TEST(Poly_reader, ReadsWhatItWrites) {
  const Polygon_2d p{{0.1, -2.5e-300}, {1e300, 3}, {-0.0, 1.0 / 3}};
  std::stringstream text;
  write_poly(text, p);
  EXPECT_EQ(read_poly(text, "memory"), p);
}

// Words are split at every character that a stream in the "C" locale takes
// for space: tabs, carriage returns (CRLF files), vertical tabs, form feeds,
// runs of them and space at either end of a line; a line of space only is
// empty, and the line numbers still count it.
TEST(Poly_reader, AnySpaceSeparatesWords) {
  const Polygon_2d expected{{0, 0}, {1, 0.5}, {-2, 3}};
  std::istringstream text(" 3\r\n0\t0\r\n\v\f \t\r\n1 \t 0.5\r\n-2\f3\v\r\n");
  EXPECT_EQ(read_poly(text, "memory"), expected);
  EXPECT_EQ(read_error("3\r\n0\t0\r\n \t\r\n1\tx\r\n0 1\r\n"), "s.poly:4: expected a number for vertex 1, found 'x'");
}

TEST(Poly_reader, ErrorsNameTheFileTheLineAndTheExpectation) {
  EXPECT_EQ(read_error(""), "s.poly:1: expected the vertex count, found an empty file");
  EXPECT_EQ(read_error("3\n0 0\n1 0\n"), "s.poly:4: the file declares 3 vertices but ends after 2");
  EXPECT_EQ(read_error("100000\n0 0\n"), "s.poly:3: the file declares 100000 vertices but ends after 1");
  EXPECT_EQ(read_error("1000000000\n0 0\n"),
            "s.poly:1: the file declares 1000000000 vertices, more than the 100000 that polyblend reads of a shape");
  EXPECT_EQ(read_error("-3\n"), "s.poly:1: expected the vertex count (a non-negative integer), found '-3'");
  EXPECT_EQ(read_error("3\n0 0\n1 x\n0 1\n"), "s.poly:3: expected a number for vertex 1, found 'x'");
  EXPECT_EQ(read_error("3\n0 0\n+-1 0\n0 1\n"), "s.poly:3: expected a number for vertex 1, found '+-1'");
  EXPECT_EQ(read_error("3\n0 0\n1 nan\n0 1\n"), "s.poly:3: vertex 1 has a non-finite coordinate 'nan'");
  EXPECT_EQ(read_error("3\n0 0\ninf 0\n0 1\n"), "s.poly:3: vertex 1 has a non-finite coordinate 'inf'");
  EXPECT_EQ(read_error("3\n0 0\n1 0\n0 1\n7\n"), "s.poly:5: unexpected data '7' after the 3 declared vertices");
  // The std::string literal keeps the NUL; its length is that of the text.
  EXPECT_EQ(read_error("3\n0 0\x00\x01\n"s), "s.poly:2: binary data (a NUL byte)");
  EXPECT_EQ(read_error("99999999999999999999\n"), "s.poly:1: the vertex count '99999999999999999999' is too large");
}

namespace {
Shape_2d poly_shape(const std::string& text) {
  std::istringstream in(text);
  return read_poly_shape(in, "s.poly");
}
std::string poly_shape_error(const std::string& text) {
  return file_refusal([&] { poly_shape(text); });
}
}  // namespace

TEST(Poly_reader, ReadsAndWritesShapesOfRings) {
  const std::string text = "rings 3\n4 outer\n0 0\n9 0\n9 9\n0 9\n3 hole 0\n2 2\n4 2\n2 4\n3 outer\n20 0\n21 0\n20 1\n";
  const Shape_2d s = poly_shape(text);
  EXPECT_EQ(s.part_of, (std::vector<std::size_t>{Shape_2d::outer, 0, Shape_2d::outer}));
  EXPECT_EQ(s.rings[1], (Polygon_2d{{2, 2}, {4, 2}, {2, 4}}));
  EXPECT_TRUE(check_valid(s)) << check_valid(s).reason;
  std::ostringstream out;
  write_poly(out, s);
  EXPECT_EQ(out.str(), text);
  // One outer ring is a plain polygon both ways.
  const Shape_2d one = poly_shape("3\n0 0\n1 0\n0 1\n");
  EXPECT_EQ(one.part_of, (std::vector<std::size_t>{Shape_2d::outer}));
  std::ostringstream plain;
  write_poly(plain, one);
  EXPECT_EQ(plain.str(), "3\n0 0\n1 0\n0 1\n");
  std::istringstream rings(text);
  try {
    read_poly(rings, "s.poly");
    ADD_FAILURE() << "a shape of rings read as one outline";
  } catch (const File_error& e) {
    EXPECT_NE(std::string(e.what()).find("s.poly:1: the file holds a shape of several rings, not one outline"),
              std::string::npos)
        << e.what();
  }
}

TEST(Poly_reader, RingErrorsNameTheRingTheLineAndTheExpectation) {
  EXPECT_EQ(poly_shape_error("rings\n"), "s.poly:2: expected the ring count after 'rings', found the end");
  EXPECT_EQ(poly_shape_error("rings 0\n"), "s.poly:1: the ring count must be from 1 to 33333, found 0");
  EXPECT_EQ(poly_shape_error("rings 2\n3 outer\n0 0\n1 0\n0 1\n"),
            "s.poly:6: the file declares 2 rings but ends after 1");
  EXPECT_EQ(poly_shape_error("rings 1\n3\n0 0\n1 0\n0 1\n"),
            "s.poly:3: ring 0: expected 'outer' or 'hole K' after its vertex count, found '0'");
  EXPECT_EQ(poly_shape_error("rings 1\n3\n"),
            "s.poly:3: ring 0: expected 'outer' or 'hole K' after its vertex count, found the end");
  EXPECT_EQ(poly_shape_error("rings 1\n3 hole x\n"),
            "s.poly:2: expected ring 0's outer ring (a non-negative integer), found 'x'");
  EXPECT_EQ(poly_shape_error("rings 1\n3 outer\n0 0\n1 y\n"),
            "s.poly:4: expected a number for ring 0, vertex 1, found 'y'");
  EXPECT_EQ(poly_shape_error("rings 2\n3 outer\n0 0\n1 0\n0 1\n3 hole 0\n0 0\n"),
            "s.poly:8: ring 1 declares 3 vertices but ends after 1");
  EXPECT_EQ(poly_shape_error("rings 2\n60000 outer\n"), "s.poly:3: ring 0 declares 60000 vertices but ends after 0");
  EXPECT_EQ(poly_shape_error("rings 1\n3 outer\n0 0\n1 0\n0 1\n5\n"),
            "s.poly:6: unexpected data '5' after the 1 declared rings");
  std::string two = "rings 2\n60000 outer\n";
  for (int i = 0; i < 60000; ++i) two += "0 0\n";
  two += "50000 hole 0\n";
  EXPECT_EQ(
      poly_shape_error(two),
      "s.poly:60003: the file declares 60000 + 50000 vertices, more than the 100000 that polyblend reads of a shape");
}

TEST(Poly_reader, MissingFileIsNamed) {
  try {
    read_poly("no/such/file.poly");
    FAIL();
  } catch (const File_error& e) {
    EXPECT_EQ(std::string(e.what()), "no/such/file.poly: cannot open the file for reading");
  }
}

// A file is replaced whole: written beside it, then renamed over it, with
// the modes a new file gets and nothing left behind, also when it fails.
TEST(Text_file, IsReplacedWholeAndLeavesNothingBehind) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("polyblend_text_file_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "a.txt").string();
  write_text_file(file, std::string(100000, 'x'));
  write_text_file(file, "short\n");
  std::ifstream in(file, std::ios::binary);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), "short\n");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(static_cast<mode_t>(fs::status(file).permissions()) & 0777, 0666 & ~mask);
  EXPECT_THROW(write_text_file((dir / "no" / "b.txt").string(), "x"), File_error);
  fs::create_directories(dir / "c.txt");  // a folder where the file would go
  EXPECT_THROW(write_text_file((dir / "c.txt").string(), "x"), File_error);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2u);  // a.txt and the folder c.txt: no partial file
  write_text_file("/dev/null", "a device is written to directly");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  fs::remove_all(dir);
}

TEST(Validation, FewerThanThreeVertices) {
  const Invalid_input e = construction_error({{Point(0, 0), Point(1, 0)}});
  EXPECT_EQ(e.shape(), 0u);
  EXPECT_EQ(e.reason(), "has 2 vertices; a polygon needs at least 3");
}

TEST(Validation, DifferentVertexCounts) {
  const Invalid_input e = construction_error({square, {Point(0, 0), Point(1, 0), Point(0, 1)}});
  EXPECT_EQ(e.shape(), 1u);
  EXPECT_NE(e.reason().find("same count"), std::string::npos);
}

TEST(Validation, NonFiniteCoordinates) {
  auto bad = square;
  bad[2] = Point(std::numeric_limits<double>::quiet_NaN(), 1);
  Invalid_input e = construction_error({square, bad});
  EXPECT_EQ(e.shape(), 1u);
  EXPECT_EQ(e.vertex(), 2u);
  EXPECT_EQ(e.reason(), "has a non-finite coordinate");
  bad[2] = Point(std::numeric_limits<double>::infinity(), 1);
  EXPECT_EQ(construction_error({bad}).vertex(), 2u);
}

TEST(Validation, RepeatedVertices) {
  const std::vector<Point> pinched{Point(0, 0), Point(2, 0), Point(1, 1), Point(2, 2), Point(0, 2), Point(1, 1)};
  const Invalid_input e = construction_error({pinched});
  EXPECT_EQ(e.vertex(), 5u);
  EXPECT_EQ(e.reason(), "repeats vertex 2");
}

TEST(Validation, NonSimplePolygons) {
  const std::vector<Point> bowtie{Point(0, 0), Point(1, 1), Point(1, 0), Point(0, 1)};
  EXPECT_NE(construction_error({square, bowtie}).reason().find("not a simple polygon"), std::string::npos);
  // Touching itself at a vertex: vertex 4 lies on the edge (0, 1).
  const std::vector<Point> touching{Point(0, 0), Point(4, 0), Point(4, 4), Point(2, 4), Point(2, 0), Point(0, 4)};
  EXPECT_NE(construction_error({touching}).reason().find("not a simple polygon"), std::string::npos);
}

TEST(Validation, ZeroArea) {
  const Invalid_input e = construction_error({{Point(0, 0), Point(1, 1), Point(2, 2), Point(3, 3)}});
  EXPECT_EQ(e.reason(), "has zero area: all its vertices are collinear");
}

TEST(Validation, NoShapes) { EXPECT_EQ(construction_error({}).reason(), "no shapes given"); }

TEST(Validation, ClockwiseAndCounterClockwiseAreBothAccepted) {
  std::vector<Point> cw(square.rbegin(), square.rend());
  EXPECT_NO_THROW(Hierarchy({square, cw}));
}

namespace {

double cgal_number(const std::string& token) {
  const std::size_t slash = token.find('/');
  return slash == std::string::npos ? std::stod(token)
                                    : std::stod(token.substr(0, slash)) / std::stod(token.substr(slash + 1));
}

// CGAL's test files: "k" contours, each "n" then n points; the .dat files of
// the Polygon package put CGAL's expected is_simple verdict before the count;
// the .txt file has one contour without a contour count; the collinear-points
// file holds bare points. Returns the first (outer) contour.
std::vector<Point> cgal_outer_contour(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  std::size_t at = 0, count = 0;
  if (path.find("collinear_points") != std::string::npos) {
    count = tokens.size() / 2;  // bare points
  } else if (path.find(".txt") != std::string::npos) {
    count = std::stoul(tokens[at++]);  // one contour, no contour count
  } else {
    at = 1;  // the contour count (or the Polygon package's flag)
    count = std::stoul(tokens[at++]);
  }
  std::vector<Point> out;
  for (std::size_t i = 0; i < count; ++i, at += 2)
    out.emplace_back(cgal_number(tokens[at]), cgal_number(tokens[at + 1]));
  return out;
}

std::string outcome(const std::vector<Point>& polygon) {
  try {
    const Hierarchy h({polygon});
    return verify_hierarchy(h) ? "valid" : "INVALID HIERARCHY";
  } catch (const Invalid_input& e) {
    return e.reason();
  }
}

}  // namespace

// CGAL's degenerate test polygons, a named regression corpus: each is either
// refused for the reason it deserves or builds a hierarchy that verifies.
TEST(Validation, CgalTestPolygons) {
  const std::string dir = data_dir() + "/cgal/";
  const std::string skeleton = "Straight_skeleton_2/test/Straight_skeleton_2/data/";
  const std::string simplification = "Polyline_simplification_2/test/Polyline_simplification_2/data/";
  const std::string polygon = "Polygon/test/Polygon/data/";
  const std::vector<std::pair<std::string, std::string>> expected{
      {skeleton + "AlmostClosed.poly", "valid"},
      {skeleton + "consecutive_coincident_vertices_1.poly", "repeats vertex 0"},
      {skeleton + "consecutive_coincident_vertices_3.poly", "repeats vertex"},
      {skeleton + "degenerate3.poly", "valid"},
      {skeleton + "double_edge_1.poly", "valid"},
      {skeleton + "hole.poly", "valid"},
      {skeleton + "near_degenerate_0.poly", "valid"},
      {skeleton + "nearly_collinear.poly", "valid"},
      {simplification + "hole.poly", "valid"},
      {simplification + "p3.txt", "has 2 vertices; a polygon needs at least 3"},
      {simplification + "single_reflex.polygons.cgal", "valid"},
      {polygon + "simple6.dat", "valid"},
      {polygon + "simple10.dat", "is not a simple polygon: two of its edges cross or touch"},
      // Read as doubles, the edge (-3.92, -0.71)-(-1, 0.1) crosses the edge from
      // (-5.196, 0.1) to (1, 0.09999999999999989), which runs just below y = 0.1.
      {polygon + "polygon_cartesian_collinear_points.dat", "is not a simple polygon"},
  };
  for (const auto& [file, verdict] : expected) {
    const std::string got = outcome(cgal_outer_contour(dir + file));
    EXPECT_EQ(got.substr(0, verdict.size()), verdict) << file;
  }
}

// One catch handles every error of the library: each derives from
// polyblend::Error and keeps its own location fields.
TEST(Errors, EveryLibraryErrorIsAPolyblendError) {
  const auto message_of = [](const auto& call) -> std::string {
    try {
      call();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  const std::vector<Point> square{Point(0, 0), Point(1, 0), Point(1, 1), Point(0, 1)};
  const std::vector<Point> bowtie{Point(0, 0), Point(1, 1), Point(1, 0), Point(0, 1)};
  EXPECT_EQ(message_of([&] { Hierarchy h({square, bowtie}); }).rfind("shape 1", 0), 0u);
  EXPECT_NE(message_of([] {
              std::istringstream in("4\n0 0\n");
              read_poly(in, "s.poly");
            }).find("s.poly"),
            std::string::npos);
  const std::vector<Hierarchy_event> adjacent{Hierarchy_event::removal(1, 1), Hierarchy_event::removal(2, 1)};
  EXPECT_EQ(message_of([&] { derive_topology(5, adjacent); }).rfind("event 1", 0), 0u);
  EXPECT_NE(message_of([] { read_svg_path("M0 0 L1 0 L0 1 Z", Svg_path_options{-1.0}); }), "");
  static_assert(std::is_base_of_v<Error, Invalid_input> && std::is_base_of_v<Error, Construction_error> &&
                std::is_base_of_v<Error, File_error> && std::is_base_of_v<Error, Topology_error>);
}
