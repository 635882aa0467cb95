// The command-line tool: exit codes 0 / 1 / 2 and messages that name the file.
#include <polyblend/base/check_simple.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/poly.h>
#include <polyblend/version.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Outcome {
  int code;
  std::string output;  // stdout and stderr
};

Outcome run(const std::string& arguments) {
  const std::string command = std::string(POLYBLEND_CLI) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::size_t got = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, got);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

const std::string data = POLYBLEND_TEST_DATA_DIR;
const std::string bird = data + "/sets/paper-bird-donkey-n200/mdi-bird.poly";
const std::string donkey = data + "/sets/paper-bird-donkey-n200/mdi-donkey.poly";

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    // The process id too: two builds' suites may run the same test at once.
    dir_ = std::filesystem::temp_directory_path() /
           ("polyblend_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  std::filesystem::path dir_;
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_F(Cli, HierarchyThenVerifySucceeds) {
  const Outcome built = run("hierarchy " + bird + " " + donkey + " -o " + path("h.json") + " --svg " + path("h.svg"));
  ASSERT_EQ(built.code, 0) << built.output;
  EXPECT_TRUE(contains(built.output, "triangles"));
  EXPECT_TRUE(std::filesystem::file_size(path("h.svg")) > 1000);
  const Outcome verified = run("verify " + path("h.json") + " " + bird + " " + donkey);
  EXPECT_EQ(verified.code, 0) << verified.output;
  EXPECT_TRUE(contains(verified.output, "valid"));
}

TEST_F(Cli, ExactKernelHierarchyVerifies) {
  ASSERT_EQ(run("hierarchy --kernel epeck " + bird + " " + donkey + " -o " + path("h.json")).code, 0);
  EXPECT_EQ(run("verify " + path("h.json")).code, 0);
}

TEST_F(Cli, DamagedHierarchyFailsVerificationWithExitOne) {
  ASSERT_EQ(run("hierarchy " + bird + " " + donkey + " -o " + path("h.json")).code, 0);
  std::ifstream in(path("h.json"));
  std::stringstream text;
  text << in.rdbuf();
  std::string json = text.str();
  const std::size_t at = json.find("\"parent\":");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = json.find('}', at);
  json.replace(at, end - at, "\"parent\":0");  // the first triangle's parent: itself
  write("bad.json", json);
  const Outcome r = run("verify " + path("bad.json"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "invalid")) << r.output;
  EXPECT_TRUE(contains(r.output, "triangle 0")) << r.output;
}

TEST_F(Cli, VerifyAgainstOtherShapesFails) {
  ASSERT_EQ(run("hierarchy " + bird + " " + donkey + " -o " + path("h.json")).code, 0);
  const Outcome r = run("verify " + path("h.json") + " " + donkey + " " + bird);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.output, "differs from")) << r.output;
}

TEST_F(Cli, BadInputNamesTheFileWithExitTwo) {
  const std::string square = write("square.poly", "4\n0 0\n1 0\n1 1\n0 1\n");
  const struct {
    std::string file_text;
    std::string expected;
  } cases[] = {
      {"", ":1: expected the vertex count, found an empty file"},
      {"5\n0 0\n1 0\n", ":4: the file declares 5 vertices but ends after 2"},
      {"4\n0 0\n1 1\n1 0\n0 1\n", ": is not a simple polygon"},
      {"4\n0 0\n1 0\n1 0\n0 1\n", ": vertex 2: repeats vertex 1"},
      {"3\n0 0\n1 x\n0 1\n", ":3: expected a number for vertex 1, found 'x'"},
      {"4\n0 0\n1 0\n1 1\n0 1\n2 2\n", ":6: unexpected data '2' after the 4 declared vertices"},
      {"4\n0 0\n1 nan\n1 1\n0 1\n", ":3: vertex 1 has a non-finite coordinate 'nan'"},
      {"4\n0 0\n1 1\n2 2\n3 3\n", ": has zero area: all its vertices are collinear"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const std::string bad = write("bad" + std::to_string(k++) + ".poly", c.file_text);
    const Outcome r = run("hierarchy " + square + " " + bad + " -o " + path("h.json"));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, bad + c.expected)) << r.output;
  }
  const std::string triangle = write("triangle.poly", "3\n0 0\n1 0\n0 1\n");
  const Outcome counts = run("hierarchy " + square + " " + triangle + " -o " + path("h.json"));
  EXPECT_EQ(counts.code, 2);
  // Both files named.
  EXPECT_TRUE(contains(counts.output, triangle + ": has 3 vertices but " + square + " has 4")) << counts.output;
  const std::string segment = write("segment.poly", "2\n0 0\n1 0\n");
  const Outcome two = run("hierarchy " + segment + " -o " + path("h.json"));
  EXPECT_EQ(two.code, 2);
  EXPECT_TRUE(contains(two.output, segment + ": has 2 vertices; a polygon needs at least 3")) << two.output;
}

TEST_F(Cli, UnreadableHierarchyAndUsageErrorsGiveExitTwo) {
  const Outcome garbage = run("verify " + write("g.json", "\x01\x02 not json"));
  EXPECT_EQ(garbage.code, 2);
  EXPECT_TRUE(contains(garbage.output, "g.json: not valid JSON")) << garbage.output;
  EXPECT_EQ(run("verify " + path("missing.json")).code, 2);
  EXPECT_EQ(run("hierarchy " + bird).code, 2);  // no -o
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("hierarchy --kernel nope " + bird + " -o " + path("h.json")).code, 2);
  const Outcome unwritable = run("hierarchy " + bird + " " + donkey + " -o " + path("no/such/dir/h.json"));
  EXPECT_EQ(unwritable.code, 2);
  EXPECT_TRUE(contains(unwritable.output, "cannot open the file for writing")) << unwritable.output;
}

TEST_F(Cli, ARationalHierarchyReadWithTheInexactKernelNamesTheFileAndTheVertex) {
  ASSERT_EQ(run("hierarchy --kernel epeck " + bird + " " + donkey + " -o " + path("h.json")).code, 0);
  const Outcome r = run("verify --kernel epick " + path("h.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "polyblend: error: " + path("h.json") + ": shape 0, vertex ")) << r.output;
  EXPECT_TRUE(contains(r.output, "is not a double; read the file with the exact kernel (epeck)")) << r.output;
  EXPECT_EQ(run("verify " + path("h.json")).code, 0);  // the default kernel for such a file
}

TEST_F(Cli, ProgressShowsOnATerminalUnlessQuiet) {
  if (std::system("command -v script > /dev/null") != 0) GTEST_SKIP() << "no script(1) to give a terminal";
  ASSERT_EQ(run("hierarchy " + bird + " " + donkey + " -o " + path("h.json")).code, 0);
  // script(1) runs the command on a pseudo-terminal and copies what it shows.
  auto on_terminal = [](const std::string& arguments) {
    const std::string command = "script -qec '" + std::string(POLYBLEND_CLI) + " " + arguments + "' /dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    std::string shown;
    char buffer[4096];
    while (std::size_t got = std::fread(buffer, 1, sizeof buffer, pipe)) shown.append(buffer, got);
    pclose(pipe);
    return shown;
  };
  EXPECT_TRUE(contains(on_terminal("verify " + path("h.json")), "verifying ["))
      << on_terminal("verify " + path("h.json"));
  EXPECT_TRUE(contains(on_terminal("distance " + bird + " " + donkey), "measuring ["));
  for (const std::string& quiet : {"-q verify " + path("h.json"), "verify --quiet " + path("h.json")}) {
    const std::string shown = on_terminal(quiet);
    EXPECT_TRUE(contains(shown, "valid")) << shown;
    EXPECT_FALSE(contains(shown, "verifying")) << shown;
  }
  EXPECT_FALSE(contains(run("verify " + path("h.json")).output, "verifying"));  // not a terminal
}

TEST_F(Cli, VersionIsTheLibrarysVersion) {
  const Outcome r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.output, std::string("polyblend ") + POLYBLEND_VERSION_STRING + "\n");
  EXPECT_STREQ(polyblend::version(), POLYBLEND_VERSION_STRING);
}

TEST_F(Cli, HelpExitsZero) {
  const Outcome help = run("hierarchy --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_TRUE(contains(help.output, "--kernel"));
  EXPECT_EQ(run("--help").code, 0);
}

TEST_F(Cli, BlendWritesTheInputVerticesInOrder) {
  for (const char* extension : {".poly", ".wkt", ".svg"}) {
    const Outcome r =
        run("blend " + bird + " " + donkey + " --weights 0.3,0.7 -o " + path(std::string("b") + extension));
    ASSERT_EQ(r.code, 0) << r.output;
  }
  EXPECT_EQ(polyblend::read_poly(path("b.poly")).size(), 200u);
  std::ifstream wkt(path("b.wkt"));
  std::string line;
  std::getline(wkt, line);
  EXPECT_EQ(line.rfind("POLYGON ((", 0), 0u);
  // Weight (1, 0) reproduces the first shape; the file's hierarchy gives the same.
  ASSERT_EQ(run("blend " + bird + " " + donkey + " -w 1,0 -o " + path("one.poly")).code, 0);
  const polyblend::Polygon_2d one = polyblend::read_poly(path("one.poly")), original = polyblend::read_poly(bird);
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_NEAR(one[i].x, original[i].x, 1e-9 * 1000);
  ASSERT_EQ(run("hierarchy " + bird + " " + donkey + " -o " + path("h.json")).code, 0);
  ASSERT_EQ(run("blend --hierarchy " + path("h.json") + " -w 0.3,0.7 -o " + path("c.poly")).code, 0);
  EXPECT_EQ(polyblend::read_poly(path("c.poly")), polyblend::read_poly(path("b.poly")));
}

TEST_F(Cli, BlendRefusesBadWeights) {
  Outcome r = run("blend " + bird + " " + donkey + " -w 1,-1 -o " + path("b.poly"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "negative")) << r.output;
  r = run("blend " + bird + " " + donkey + " -w 1,2,3 -o " + path("b.poly"));
  EXPECT_EQ(r.code, 2);
  r = run("blend " + bird + " " + donkey + " -o " + path("b.txt"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "unknown output format")) << r.output;
}

// --relax N relaxes the blend: the output moves, stays the same for the same
// input, still gives a shape exactly at its own weight; a negative count is refused.
TEST_F(Cli, RelaxMovesTheBlendAndRefusesNegativeSteps) {
  const std::string shapes = bird + " " + donkey;
  ASSERT_EQ(run("blend " + shapes + " -w 0.5,0.5 -o " + path("plain.poly")).code, 0);
  for (const char* name : {"relaxed.poly", "again.poly"}) {
    const Outcome r = run("blend " + shapes + " -w 0.5,0.5 --relax 10 -o " + path(name));
    ASSERT_EQ(r.code, 0) << r.output;
  }
  EXPECT_NE(polyblend::read_poly(path("relaxed.poly")), polyblend::read_poly(path("plain.poly")));
  EXPECT_EQ(polyblend::read_poly(path("relaxed.poly")), polyblend::read_poly(path("again.poly")));
  ASSERT_EQ(run("blend " + shapes + " -w 1,0 --relax 10 -o " + path("one.poly")).code, 0);
  EXPECT_EQ(polyblend::read_poly(path("one.poly")), polyblend::read_poly(bird));
  const Outcome negative = run("blend " + shapes + " --relax -1 -o " + path("bad.poly"));
  EXPECT_EQ(negative.code, 2);
  EXPECT_TRUE(contains(negative.output, "--relax")) << negative.output;
}

TEST_F(Cli, DistanceAndStats) {
  const Outcome same = run("distance " + bird + " " + bird);
  ASSERT_EQ(same.code, 0);
  EXPECT_NEAR(std::stod(same.output), 0.0, 1e-9);
  const Outcome details = run("distance " + bird + " " + donkey + " --details");
  ASSERT_EQ(details.code, 0);
  EXPECT_GT(std::stod(details.output), 0.1);
  EXPECT_TRUE(contains(details.output, "shift ") && contains(details.output, "rotation "));
  const std::string set = data + "/sets/paper-dog-duck-turkey-n250/";
  const Outcome stats = run("stats " + set + "mdi-dog-side.poly " + set + "mdi-duck.poly " + set + "mdi-turkey.poly");
  ASSERT_EQ(stats.code, 0) << stats.output;
  EXPECT_TRUE(contains(stats.output, "mdi-dog-side + mdi-duck + mdi-turkey"));
  EXPECT_TRUE(contains(stats.output, "mdi-duck + mdi-turkey"));
}

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A small well-formedness check of XML: every element closed in order.
bool well_formed_xml(const std::string& text) {
  std::vector<std::string> open;
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    const std::size_t end = text.find('>', at);
    if (end == std::string::npos) return false;
    const std::string tag = text.substr(at + 1, end - at - 1);
    if (tag.empty() || tag[0] == '?' || tag[0] == '!' || tag.back() == '/') continue;
    const std::string name = tag.substr(tag[0] == '/', tag.find_first_of(" \n\t/", 1) - (tag[0] == '/'));
    if (tag[0] != '/') {
      open.push_back(name);
    } else {
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
    }
  }
  return open.empty();
}

const std::string specs = std::string(POLYBLEND_TEST_DATA_DIR) + "/../../examples/specs/";

}  // namespace

TEST_F(Cli, MorphWritesAnAnimatedSvgWithOneValuePerFrame) {
  const Outcome r = run("morph " + specs + "dog-to-duck-via-turkey.json --frames 100 -o " + path("m.svg"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string svg = file_text(path("m.svg"));
  EXPECT_TRUE(well_formed_xml(svg));
  const std::size_t values = svg.find("values=\"");
  ASSERT_NE(values, std::string::npos);
  const std::string list = svg.substr(values, svg.find('"', values + 8) - values);
  EXPECT_EQ(std::count(list.begin(), list.end(), ';') + 1, 100);
  EXPECT_EQ(std::count(list.begin(), list.end(), 'M'), 100);
  EXPECT_EQ(list.find("nan"), std::string::npos);
}

TEST_F(Cli, MorphWritesNumberedPngFramesAndAStrip) {
  ASSERT_EQ(run("morph " + specs + "dog-to-duck-via-turkey.json --frames 5 -o " + path("f%02d.png")).code, 0);
  for (int k = 0; k < 5; ++k) {
    const std::string png = file_text(path("f0" + std::to_string(k) + ".png"));
    EXPECT_EQ(png.substr(1, 3), "PNG") << k;
  }
  ASSERT_EQ(run("morph " + specs + "dog-to-duck-via-turkey.json --strip 6 -o " + path("s.svg")).code, 0);
  EXPECT_TRUE(well_formed_xml(file_text(path("s.svg"))));
  EXPECT_EQ(run("morph " + specs + "dog-to-duck-via-turkey.json -o " + path("m.gif")).code, 2);
}

TEST_F(Cli, BlendWithASpecAndItsPictures) {
  const Outcome r = run("blend --spec " + specs + "turkey-with-duck-head.json -o " + path("swap.poly") +
                        " --groups-svg " + path("g.svg") + " --weights-svg " + path("w.svg"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(polyblend::read_poly(path("swap.poly")).size(), 250u);
  EXPECT_TRUE(well_formed_xml(file_text(path("g.svg"))));
  EXPECT_TRUE(well_formed_xml(file_text(path("w.svg"))));
  // A bad field is named by its JSON path, with exit code 2.
  std::string spec = file_text(specs + "turkey-with-duck-head.json");
  spec.replace(spec.find("\"sigma\": 4"), 10, "\"sigma\": -1");
  for (const char* shape : {"mdi-dog-side", "mdi-duck", "mdi-turkey"}) {
    const std::string from = "../../tests/data/sets/paper-dog-duck-turkey-n250/" + std::string(shape);
    spec.replace(spec.find(from), from.size(), data + "/sets/paper-dog-duck-turkey-n250/" + shape);
  }
  const Outcome bad = run("blend --spec " + write("bad.json", spec) + " -o " + path("x.poly"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.output, "bad.json: sigma")) << bad.output;
}

TEST_F(Cli, CheckTellsSimpleFromNotSimple) {
  Outcome r = run("check " + bird + " " + donkey);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, bird + ": simple"));
  const std::string bowtie = write("bowtie.poly", "4\n0 0\n1 1\n1 0\n0 1\n");
  r = run("check " + bird + " " + bowtie);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(contains(r.output, bowtie + ": not simple: edge 0 (0-1) and edge 2 (2-3) meet")) << r.output;
  r = run("check " + write("junk.poly", "x\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "junk.poly:1:")) << r.output;
}

TEST_F(Cli, CheckDecidesShapesWithHolesAndParts) {
  const std::string donut =
      write("donut.wkt", "POLYGON ((0 0, 9 0, 9 9, 0 9, 0 0), (2 2, 4 2, 4 4, 2 4, 2 2), (5 5, 7 5, 6 7, 5 5))");
  const std::string islands = write("islands.wkt", "MULTIPOLYGON (((0 0, 3 0, 0 3, 0 0)), ((5 0, 8 0, 5 3, 5 0)))");
  Outcome r = run("check " + donut + " " + islands);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, donut + ": valid (1 part, 2 holes)")) << r.output;
  EXPECT_TRUE(contains(r.output, islands + ": valid (2 parts, 0 holes)")) << r.output;
  const std::string touching = write("touching.wkt", "POLYGON ((0 0, 9 0, 9 9, 0 9, 0 0), (2 2, 9 4, 2 4, 2 2))");
  r = run("check " + donut + " " + touching);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, touching + ": not valid: ring 0 (outer) and ring 1 (a hole of ring 0) meet"))
      << r.output;
  const std::string rings = write("donut.poly", "rings 2\n4 outer\n0 0\n9 0\n9 9\n0 9\n3 hole 0\n2 2\n9 2\n2 4\n");
  r = run("check " + rings);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, rings + ": not valid: ring 0 (outer) and ring 1 (a hole of ring 0) meet")) << r.output;
  const std::string dat = write("donut.dat", "4 0 0 9 0 9 9 0 9\n1\n3 2 2 4 2 2 4\n");
  r = run("check " + dat);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, dat + ": valid (1 part, 1 hole)")) << r.output;
  // The commands that take one outline per file say why they refuse one with holes.
  r = run("distance " + dat + " " + dat);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, dat + ": the polygon has 1 hole, so it is not one outline")) << r.output;
  r = run("stats " + donut + " " + donut);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "a hole, so it is not one outline")) << r.output;
}

// A blend of shapes with holes from .wkt, .poly and .dat files is a valid
// shape with its hole, in every output format, the same from a hierarchy
// file; what it does not do yet is refused naming the option.
TEST_F(Cli, BlendOfShapesWithHolesIsAShapeWithAHole) {
  const std::string a = write("a.wkt", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (6 7, 7 8, 6 8, 6 7))");
  const std::string b = write("b.poly", "rings 2\n4 outer\n0 0\n12 0\n12 9\n0 9\n3 hole 0\n8 6\n9 7\n8 7\n");
  const std::string c = write("c.dat", "4 0 0 11 0 11 11 0 11\n1\n3 7 7 8 9 7 9\n");
  const std::string shapes = a + " " + b + " " + c;
  for (const char* method : {"hierarchical", "linear"}) {
    Outcome r = run("blend " + shapes + " -w 0.5,0.3,0.2 --method " + method + " -o " + path("out.wkt"));
    ASSERT_EQ(r.code, 0) << r.output;
    r = run("check " + path("out.wkt"));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "valid (1 part, 1 hole)")) << method << ": " << r.output;
  }
  ASSERT_EQ(run("blend " + shapes + " -o " + path("out.poly")).code, 0);
  std::ifstream poly(path("out.poly"));
  std::string first;
  std::getline(poly, first);
  EXPECT_EQ(first, "rings 2");
  ASSERT_EQ(run("blend " + shapes + " -o " + path("out.svg")).code, 0);
  std::ifstream svg(path("out.svg"));
  const std::string picture((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(contains(picture, "fill-rule=\"evenodd\"")) << picture.substr(0, 300);
  ASSERT_EQ(run("hierarchy " + shapes + " -o " + path("h.json")).code, 0);
  ASSERT_EQ(run("blend --hierarchy " + path("h.json") + " -o " + path("from-file.poly")).code, 0);
  ASSERT_EQ(run("blend --hierarchy " + path("h.json") + " " + shapes + " -o " + path("checked.poly")).code, 0);
  const auto text = [&](const std::string& name) {
    std::ifstream in(path(name));
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(text("from-file.poly"), text("out.poly"));
  EXPECT_EQ(text("checked.poly"), text("out.poly"));
  // An SVG compound path whose fill rule makes its second subpath a hole (y flipped on reading).
  const std::string d = write("d.svg",
                              "<svg xmlns=\"http://www.w3.org/2000/svg\"><path fill-rule=\"evenodd\" "
                              "d=\"M0 0 H11 V-10 H0 Z M6 -7 L7 -8 L6 -8 Z\"/></svg>");
  Outcome r = run("blend " + a + " " + d + " -o " + path("ad.wkt"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(run("check " + path("ad.wkt")).output, "valid (1 part, 1 hole)"));
  r = run("blend " + shapes + " --repair -o " + path("r.wkt"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "--repair: the shapes have 2 rings")) << r.output;
  r = run("blend --hierarchy " + path("h.json") + " " + a + " " + a + " " + a + " -o " + path("r.wkt"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "does not belong to the given shapes: shape 1 differs from " + a)) << r.output;
}

// Shapes with holes of other vertex counts, their rings in another order:
// resample matches the rings by place and writes .poly files of rings that
// blend as they are; blend corresponds them itself and says so.
TEST_F(Cli, ResampleMatchesTheRingsOfShapesWithHoles) {
  const std::string a = write(
      "a.wkt", "MULTIPOLYGON (((0 0, 10 0, 10 10, 0 10, 0 0), (6 7, 7 8, 6 8, 6 7)), ((20 0, 24 0, 22 3, 20 0)))");
  const std::string b = write("b.poly",
                              "rings 3\n4 outer\n21 0\n25 0\n25 4\n21 4\n5 outer\n0 0\n11 0\n11 5\n11 11\n0 11\n"
                              "5 hole 1\n6 7\n8 7\n8 9\n7 9.5\n6 9\n");
  Outcome r = run("resample " + a + " " + b + " -n 40 -o " + path("out"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "resample: 2 shapes of 3 rings, 40 corresponding vertices")) << r.output;
  r = run("check " + path("out/a.poly") + " " + path("out/b.poly"));
  EXPECT_EQ(r.code, 0) << r.output;
  std::ifstream in(path("out/b.poly"));
  std::string line;
  std::vector<std::string> kinds;
  while (std::getline(in, line))
    if (contains(line, "outer") || contains(line, "hole")) kinds.push_back(line.substr(line.find(' ') + 1));
  EXPECT_EQ(kinds, (std::vector<std::string>{"outer", "hole 0", "outer"}));  // in a's order
  r = run("blend " + path("out/a.poly") + " " + path("out/b.poly") + " -o " + path("ab.wkt"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(contains(r.output, "note:")) << r.output;
  r = run("blend " + a + " " + b + " -o " + path("ab2.wkt"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "note: the shapes' rings differ in vertex counts (10, 14 in all)")) << r.output;
  EXPECT_EQ(run("check " + path("ab2.wkt")).code, 0);
}

// Shapes with holes from .wkt, .poly and .dat files: the hierarchy is built,
// written as version 2 and verified, against its input shapes too; shapes
// whose rings differ are refused naming the file and the ring.
TEST_F(Cli, HierarchyOfShapesWithHolesVerifies) {
  const std::string a = write("a.wkt", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (6 7, 7 8, 6 8, 6 7))");
  const std::string b = write("b.poly", "rings 2\n4 outer\n0 0\n12 0\n12 9\n0 9\n3 hole 0\n8 6\n9 7\n8 7\n");
  const std::string c = write("c.dat", "4 0 0 11 0 11 11 0 11\n1\n3 7 7 8 9 7 9\n");
  Outcome r = run("hierarchy " + a + " " + b + " " + c + " -o " + path("h.json") + " --svg " + path("h.svg"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "shapes 3, rings 2, vertices 7")) << r.output;
  std::ifstream in(path("h.json"));
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(contains(json, "\"version\": 2")) << json.substr(0, 200);
  EXPECT_TRUE(contains(json, "{\"kind\":\"hole\",\"first\":4,\"size\":3,\"part\":0}")) << json.substr(0, 400);
  r = run("verify " + path("h.json") + " " + a + " " + b + " " + c);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, ": valid (3 shapes")) << r.output;
  const std::string plain = write("plain.wkt", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
  r = run("verify " + path("h.json") + " " + plain + " " + b + " " + c);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, plain + " has rings that differ from the hierarchy's")) << r.output;
  const std::string bigger = write("d.wkt", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (6 7, 7 8, 6.5 8.5, 6 8, 6 7))");
  r = run("hierarchy " + a + " " + bigger + " -o " + path("h2.json"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, bigger + ": ring 1 has 4 vertices but in " + a +
                                     " it has 3; corresponding rings have one vertex count"))
      << r.output;
  r = run("hierarchy " + a + " " + plain + " -o " + path("h2.json"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, plain + ": has 1 ring but " + a + " has 2 rings")) << r.output;
  const std::string touching = write("t.wkt", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (6 7, 10 8, 6 8, 6 7))");
  r = run("hierarchy " + a + " " + touching + " -o " + path("h2.json"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, touching + ": ring 0 (outer) and ring 1 (a hole of ring 0) meet")) << r.output;
}

TEST_F(Cli, ShapesAreReadByExtension) {
  const std::string wkt = write("square.wkt", "POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))");
  const std::string svg = write("square.svg", "<svg><path d=\"M0 0 H2 V2 H0 Z\"/></svg>");
  const std::string poly = write("square.poly", "4\n0 0\n1 0\n1 1\n0 1\n");
  const std::string dat = write("square.dat", "4 0/1 0/1 3/1 0/1 3/1 3/1 0/1 3/1\n");
  const Outcome r = run("hierarchy " + wkt + " " + svg + " " + poly + " " + dat + " -o " + path("h.json"));
  EXPECT_EQ(r.code, 0) << r.output;
  const Outcome bad = run("check " + write("bad.wkt", "POLYGON ((0 0, 1 x))"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.output, "bad.wkt:1:")) << bad.output;
  EXPECT_EQ(run("check " + write("shape.txt", "4\n")).code, 2);
}

TEST_F(Cli, AnSvgFragmentPicksOneOutline) {
  const std::string person = data + "/svg/material-style-person.svg";
  // As a shape, its two filled outlines are two parts; as one outline, it is ambiguous.
  const Outcome shape = run("check " + person);
  EXPECT_EQ(shape.code, 0) << shape.output;
  EXPECT_TRUE(contains(shape.output, "valid (2 parts, 0 holes)")) << shape.output;
  const Outcome ambiguous = run("distance " + person + " " + person);
  EXPECT_EQ(ambiguous.code, 2);
  EXPECT_TRUE(contains(ambiguous.output, person + ": 2 outlines are filled")) << ambiguous.output;
  EXPECT_TRUE(contains(ambiguous.output, "\n  #2 <path id=\"person\"> on line 1, subpath 2 of 2")) << ambiguous.output;
  EXPECT_EQ(run("check " + person + "#1").code, 0);
  const Outcome missing = run("check " + path("absent.svg") + "#1");
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(contains(missing.output, "File does not exist: " + path("absent.svg"))) << missing.output;
  // Each outline of the one file is its own output, and a spec takes them too.
  const Outcome r = run("resample " + person + "#1 " + person + "#2 -n 40 -o " + path("out"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(polyblend::read_poly(path("out/material-style-person-1.poly")).size(), 40u);
  EXPECT_EQ(polyblend::read_poly(path("out/material-style-person-2.poly")).size(), 40u);
  const std::string boxes = write("boxes.svg",
                                  "<svg><rect id=\"a\" width=\"2\" height=\"2\"/>"
                                  "<rect id=\"b\" x=\"5\" width=\"3\" height=\"1\"/></svg>");
  const std::string spec = write("s.json",
                                 "{\"shapes\": [\"boxes.svg#a\", \"boxes.svg#1\"], \"groups\": "
                                 "[{\"name\": \"all\", \"ranges\": [[0, 3]]}], "
                                 "\"weights\": {\"all\": [0.5, 0.5]}}");
  const Outcome blended = run("blend --spec " + spec + " -o " + path("b.poly"));
  ASSERT_EQ(blended.code, 0) << blended.output;
  EXPECT_EQ(polyblend::read_poly(path("b.poly")).size(), 4u);
  static_cast<void>(boxes);  // named by the spec, beside it
  // An output is never the file of an input, fragment or not.
  const std::string copy = path("copy.svg");
  std::filesystem::copy_file(data + "/svg/material-style-heart.svg", copy);
  const Outcome overwrite = run("blend " + copy + "#1 " + copy + " -o " + copy);
  EXPECT_EQ(overwrite.code, 2);
  EXPECT_TRUE(contains(overwrite.output, "is the input")) << overwrite.output;
}

TEST_F(Cli, BlendCorrespondsShapesOfDifferentVertexCounts) {
  const std::string star =
      write("star.wkt", "POLYGON ((0 3, 1 1, 3 1, 1.5 -0.5, 2 -3, 0 -1.5, -2 -3, -1.5 -0.5, -3 1, -1 1, 0 3))");
  const std::string square = write("square.poly", "4\n-2 -2\n2 -2\n2 2\n-2 2\n");
  const Outcome r = run("blend " + star + " " + square + " -w 0.5,0.5 -o " + path("out.poly"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "the shapes have 10, 4 vertices; blending corresponding outlines of 10")) << r.output;
  std::ifstream in(path("out.poly"));
  std::size_t count = 0;
  in >> count;
  EXPECT_EQ(count, 10u);
  const Outcome same = run("blend " + bird + " " + donkey + " -o " + path("same.poly"));
  EXPECT_EQ(same.code, 0) << same.output;
  EXPECT_FALSE(contains(same.output, "corresponding outlines")) << same.output;
}

TEST_F(Cli, RepairMakesASelfIntersectingBlendSimple) {
  const std::string set = data + "/sets/jet-spider-n300/";
  const std::string shapes = set + "fa-jet-fighter-up.poly " + set + "fa-spider.poly";
  // This blend self-intersects on the hierarchy of the greedy schedule.
  ASSERT_EQ(run("blend " + shapes + " -w 0.5,0.5 --schedule greedy -o " + path("plain.poly")).code, 0);
  EXPECT_EQ(run("check " + path("plain.poly")).code, 1);
  const Outcome repaired =
      run("blend " + shapes + " -w 0.5,0.5 --schedule greedy --repair -o " + path("repaired.poly"));
  ASSERT_EQ(repaired.code, 0) << repaired.output;
  EXPECT_EQ(run("check " + path("repaired.poly")).code, 0);
  const Outcome morph = run("morph " + specs + "dog-to-duck-via-turkey.json --frames 21 --repair -o " + path("m.svg"));
  EXPECT_EQ(morph.code, 0) << morph.output;
  const Outcome linear = run("blend " + shapes + " --method linear --repair -o " + path("l.poly"));
  EXPECT_EQ(linear.code, 2);
  EXPECT_TRUE(contains(linear.output, "hierarchical blends only")) << linear.output;
}

TEST_F(Cli, RepairSaysWhenItTookTheLastResort) {
  const std::string set = data + "/repair/forced-drop/";
  const Outcome r = run("blend " + set + "a.poly " + set +
                        "b.poly -w 0.79048283710144462,0.11343992014881224 --repair "
                        "--schedule greedy -o " +
                        path("forced.poly"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "1 refinement vertices could not be dropped at their levels\n")) << r.output;
  EXPECT_TRUE(contains(r.output, "% toward the heaviest shape to make it simple")) << r.output;
  EXPECT_EQ(run("check " + path("forced.poly")).code, 0);
}

TEST_F(Cli, ResampleWritesCorrespondingSimpleOutlinesOfNVertices) {
  const std::string wkt = write("box.wkt", "POLYGON ((0 0, 40 0, 40 10, 25 10, 20 30, 15 10, 0 10, 0 0))");
  const std::string svg = write("blob.svg", "<svg><path d=\"M0 0 C 10 -5 20 5 30 0 L 30 30 Q 15 40 0 30 Z\"/></svg>");
  const Outcome r = run("resample " + bird + " " + wkt + " " + svg + " -n 64 -o " + path("out"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* stem : {"mdi-bird", "box", "blob"}) {
    const polyblend::Polygon_2d shape = polyblend::read_poly(path("out/" + std::string(stem) + ".poly"));
    EXPECT_EQ(shape.size(), 64u) << stem;
    EXPECT_TRUE(polyblend::check_simple(shape)) << stem << ": " << polyblend::check_simple(shape).reason;
  }
  // The first outline is the reference: it starts at its own vertex 0.
  EXPECT_EQ(polyblend::read_poly(path("out/mdi-bird.poly")).front(), polyblend::read_poly(bird).front());
}

TEST_F(Cli, ResampleAnchorsOfEveryShapeLandOnOneIndex) {
  const std::vector<std::vector<std::size_t>> anchors{{0, 50, 100, 170}, {3, 60, 150, 190}};
  std::string keep;
  for (std::size_t s = 0; s < anchors.size(); ++s) {
    keep += " --keep " + std::to_string(s) + ":";
    for (std::size_t v : anchors[s]) keep += std::to_string(v) + (v == anchors[s].back() ? "" : ",");
  }
  const Outcome r = run("resample " + bird + " " + donkey + " -n 120 -o " + path("out") + keep);
  ASSERT_EQ(r.code, 0) << r.output;
  const polyblend::Polygon_2d inputs[] = {polyblend::read_poly(bird), polyblend::read_poly(donkey)};
  const polyblend::Polygon_2d outputs[] = {polyblend::read_poly(path("out/mdi-bird.poly")),
                                           polyblend::read_poly(path("out/mdi-donkey.poly"))};
  for (std::size_t k = 0; k < anchors[0].size(); ++k) {
    std::vector<std::ptrdiff_t> at;
    for (std::size_t s = 0; s < 2; ++s) {
      const auto found = std::find(outputs[s].begin(), outputs[s].end(), inputs[s][anchors[s][k]]);
      ASSERT_NE(found, outputs[s].end()) << "anchor " << k << " of shape " << s << " is not an output vertex";
      at.push_back(found - outputs[s].begin());
    }
    EXPECT_EQ(at[0], at[1]) << "anchor " << k;
    if (k == 0) EXPECT_EQ(at[0], 0);
  }
}

TEST_F(Cli, ResampleRefusesBadInputWithExitTwoNamingIt) {
  Outcome r = run("resample " + bird + " -n 2 -o " + path("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "-n: a polygon needs at least 3 vertices, not 2")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(path("out")));
  const std::string junk = write("junk.poly", "3\n0 0\n1 oops\n0 1\n");
  r = run("resample " + bird + " " + junk + " -n 50 -o " + path("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, junk + ":3:")) << r.output;
  r = run("resample " + bird + " " + write("shape.txt", "3\n") + " -n 50 -o " + path("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "unknown shape format '.txt'")) << r.output;
  const std::string bowtie = write("bowtie.poly", "4\n0 0\n1 1\n1 0\n0 1\n");
  r = run("resample " + bird + " " + bowtie + " -n 50 -o " + path("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, bowtie + ": the outline is not a simple polygon")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(path("out")));
}

TEST_F(Cli, ResampleRefusesBadAnchorsWithExitTwo) {
  const std::string both = "resample " + bird + " " + donkey + " -n 120 -o " + path("out");
  const struct {
    std::string keep;
    std::string expected;
  } cases[] = {
      {"--keep 0:0,50,x --keep 1:1,2,3",
       "--keep: '0:0,50,x': expected SHAPE:I,J,... of indices counted from 0, found 'x'"},
      {"--keep 0,50 --keep 1:1,2", "--keep: '0,50': expected SHAPE:I,J,... (no ':')"},
      {"--keep 0:0,50 --keep 0:1,2", "--keep: '0:1,2': shape 0 has anchors already"},
      {"--keep 0:0,50 --keep 2:1,2", "there is no shape 2 among the 2 inputs"},
      {"--keep 0:0,50,100", "shape 1 (" + donkey + ") has no anchors"},
      {"--keep 0:0,50,100 --keep 1:3,60,250", donkey + ": vertex 250: anchor 2 is not a vertex of the outline"},
      {"--keep 0:0,50,100 --keep 1:3,150,60", donkey + ": the anchors go round the outline the other way"},
  };
  for (const auto& c : cases) {
    const Outcome r = run(both + " " + c.keep);
    EXPECT_EQ(r.code, 2) << c.keep << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.expected)) << c.keep << ": " << r.output;
  }
}

TEST_F(Cli, EvalTabulatesSimpleFramesAndAreaDrift) {
  const std::string set = data + "/sets/jet-spider-n300/";
  const Outcome r = run("eval " + set + "fa-jet-fighter-up.poly " + set + "fa-spider.poly --frames 11");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "| hierarchical + repair | 11 / 11 |")) << r.output;
  EXPECT_TRUE(contains(r.output, "| linear | ")) << r.output;
  // The unrepaired halfway frame of this pair self-intersects (see the repair tests).
  EXPECT_FALSE(contains(r.output, "| hierarchical | 11 / 11 |")) << r.output;
  EXPECT_EQ(run("eval " + bird).code, 2);
}

// Hostile input on the command line: every refusal is exit 2 and one line
// that names the file (with its line or field where it applies) or the flag.
TEST_F(Cli, HostileInputGetsExitTwoAndOneLineNamingTheCulprit) {
  const std::string square = write("square.poly", "4\n0 0\n1 0\n1 1\n0 1\n");
  const std::string garbage = write("garbage.poly", std::string("\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", 16));
  const std::string huge_count = write("huge.poly", "1000000000\n0 0\n1 0\n0 1\n");
  const std::string json_garbage = write("garbage.json", "\xef\xbb\xbf{\"format\": \x01}");
  const std::string deep_json = write("deep.json", std::string(100000, '[') + std::string(100000, ']'));
  const std::string spec = std::string(POLYBLEND_TEST_DATA_DIR) + "/../../examples/specs/turkey-with-duck-head.json";
  const struct {
    std::string arguments;
    std::string expected;
  } cases[] = {
      {"hierarchy " + garbage + " -o " + path("h.json"), garbage + ":1: expected the vertex count"},
      {"hierarchy " + square + " " + huge_count + " -o " + path("h.json"),
       huge_count + ":1: the file declares 1000000000 vertices, more than the 100000"},
      {"verify " + json_garbage, json_garbage + ": not valid JSON"},
      {"verify " + deep_json, deep_json + ":1: nested more than 64 levels deep"},
      {"hierarchy " + path("missing.poly") + " -o " + path("h.json"), "File does not exist: " + path("missing.poly")},
      {"blend " + square + " " + square + " -o " + path("no/such/dir/b.svg"),
       path("no/such/dir/b.svg") + ": cannot open the file for writing"},
      {"morph " + spec + " --frames 2 -o " + path("no/such/dir/m.svg"), path("no/such/dir/m.svg") + ": cannot open"},
      {"hierarchy " + square + " --frobnicate -o " + path("h.json"), "--frobnicate"},
      {"blend --spec " + spec + " " + square + " -o " + path("b.svg"), "--spec: a spec names its own shapes"},
      {"blend " + square + " --method linear --repair -o " + path("b.svg"), "--repair: repair works on hierarchical"},
      {"blend " + square + " --method nope -o " + path("b.svg"), "--method"},
      {"hierarchy " + square + " --max-created -5 -o " + path("h.json"), "--max-created"},
      {"blend " + square + " " + square + " -w 0.5,nan -o " + path("b.svg"), "--weights"},
  };
  for (const auto& c : cases) {
    const Outcome r = run(c.arguments);
    EXPECT_EQ(r.code, 2) << c.arguments << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.expected)) << c.arguments << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.arguments << ": " << r.output;
  }
}

// Hardening: what hostile testing found (doc/reliability.md).

// A frame pattern is parsed, never given to printf: one %d field, with a
// zero flag and a width, and %% for a percent sign; anything else is refused.
TEST_F(Cli, FramePatternsTakeOneNumberFieldOnly) {
  const std::string morph = "morph " + specs + "dog-to-duck-via-turkey.json --frames 3 -o ";
  for (const char* bad : {"f%s.png", "f%n.svg", "f%d%d.svg", "f%x.svg", "f%123d.svg", "f%.svg", "f%"}) {
    const Outcome r = run(morph + "'" + path(bad) + "'");
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "a pattern has one field %d")) << r.output;
  }
  ASSERT_EQ(run(morph + "'" + path("f%03d.svg") + "'").code, 0);
  EXPECT_TRUE(std::filesystem::exists(path("f002.svg")));
  ASSERT_EQ(run(morph + "'" + path("g%3d.svg") + "'").code, 0);
  EXPECT_TRUE(std::filesystem::exists(path("g  1.svg")));
  ASSERT_EQ(run(morph + "'" + path("100%%-%d.svg") + "'").code, 0);
  EXPECT_TRUE(std::filesystem::exists(path("100%-2.svg")));
}

// A repair that moves the output by more than 1% of its size says so.
TEST_F(Cli, RepairSaysWhenItMovedTheBlendFar) {
  const std::string set = data + "/sets/letters-M-5fonts-n120/";
  const std::string shapes = set + "glyph-cantarell-M.poly " + set + "glyph-dejavusansbold-M.poly " + set +
                             "glyph-dejavuserifitalic-M.poly " + set + "glyph-liberationsans-M.poly " + set +
                             "glyph-linlibertine-M.poly";
  const Outcome far = run("blend " + shapes + " -w 0,0,0.3,0.7,0 --repair -o " + path("far.poly"));
  EXPECT_EQ(far.code, 0) << far.output;
  EXPECT_TRUE(contains(far.output, "the repair moved a vertex by")) << far.output;
  const Outcome near = run("blend " + shapes + " -w 0.5,0.5,0,0,0 --repair -o " + path("near.poly"));
  EXPECT_EQ(near.code, 0) << near.output;
  EXPECT_FALSE(contains(near.output, "the repair moved")) << near.output;
}

// Numbered frames go into their folder, which is made where missing.
TEST_F(Cli, NumberedFramesMakeTheirFolder) {
  const Outcome r =
      run("morph " + specs + "dog-to-duck-via-turkey.json --frames 2 -o '" + path("new/frames/%d.svg") + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(path("new/frames/0.svg")));
  EXPECT_TRUE(std::filesystem::exists(path("new/frames/1.svg")));
}

// eval takes as many frames as a morph, and no more.
TEST_F(Cli, EvalFramesAreCappedLikeAMorphs) {
  const Outcome r = run("eval " + bird + " " + donkey + " --frames 10001");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--frames")) << r.output;
}

// Devices, pipes and folders are refused before they are opened: a device
// never ends, and opening a pipe waits for a writer.
TEST_F(Cli, OnlyRegularFilesAreRead) {
  std::filesystem::create_symlink("/dev/zero", path("zero.poly"));
  ASSERT_EQ(mkfifo(path("pipe.poly").c_str(), 0600), 0);
  for (const std::string& shape : {path("zero.poly"), path("pipe.poly")}) {
    const Outcome r = run("blend " + shape + " " + bird + " -o " + path("out.poly"));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "polyblend reads regular files only")) << r.output;
  }
  const std::string spec = write("spec.json", R"({"format": "polyblend.blend", "version": 1,
    "shapes": ["zero.poly", ")" + bird + R"("], "groups": [{"name": "all", "ranges": [[0, 199]]}],
    "weights": {"all": [1, 1]}})");
  const Outcome r = run("blend --spec " + spec + " -o " + path("out.poly"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "a device, not a file")) << r.output;
}

// Output that does not reach standard output is a failure, not success.
TEST_F(Cli, AFailedWriteToStandardOutputFails) {
  const std::string command =
      std::string(POLYBLEND_CLI) + " distance " + bird + " " + donkey + " > /dev/full 2> " + path("err");
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  std::ifstream err(path("err"));
  const std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(contains(message, "writing to standard output failed")) << message;
}

// An outline whose perimeter overflows is refused, not resampled (it crashed).
TEST_F(Cli, ResampleRefusesAnOutlineBeyondTheRangeOfDoubles) {
  const std::string huge =
      write("huge.poly", "4\n-1.7e308 -1.7e308\n1.7e308 -1.7e308\n1.7e308 1.7e308\n-1.7e308 1.7e308\n");
  const Outcome r = run("resample " + huge + " " + bird + " -n 50 -o " + path("out"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "beyond the range of doubles")) << r.output;
}

// An output is never one of the inputs, however it is spelled, nor the file
// of another output; nothing is written then.
TEST_F(Cli, OutputsNeverOverwriteInputs) {
  const std::string square = write("square.poly", "4\n0 0\n1 0\n1 1\n0 1\n");
  const std::string other = write("other.poly", "4\n0 0\n2 0\n2 2\n0 2\n");
  std::filesystem::create_symlink(square, path("link.poly"));
  std::filesystem::create_symlink(square, path("square.svg"));
  const std::string spelled = (dir_ / ".." / dir_.filename() / "square.poly").string();
  const std::string spec = write("spec.json", R"({"format": "polyblend.blend", "version": 1,
    "shapes": [")" + square + R"(", ")" + other + R"("], "groups": [{"name": "all", "ranges": [[0, 3]]}],
    "weights": {"all": [1, 1]}})");
  const struct {
    std::string arguments, expected;
  } cases[] = {
      {"blend " + square + " " + other + " -o " + square, "is the input " + square},
      {"blend " + square + " " + other + " -o " + spelled, "is the input " + square},
      {"blend " + square + " " + other + " -o " + path("link.poly"), "is the input " + square},
      {"blend --spec " + spec + " -o " + other, "is the input " + other},
      {"blend --spec " + spec + " -o " + path("b.svg") + " --groups-svg " + path("b.svg"),
       "is also the file of --output"},
      {"hierarchy " + square + " " + other + " -o " + path("h.json") + " --svg " + path("h.json"),
       "is also the file of --output"},
      {"hierarchy " + square + " " + other + " -o " + other, "is the input " + other},
      {"morph " + spec + " --frames 2 -o " + path("square.svg"), "is the input " + square},
      {"morph " + spec + " --frames 2 -o '" + path("%d.svg") + "' --weights-svg " + path("1.svg"),
       "is also the file of --output"},
      {"resample " + square + " " + other + " -n 8 -o " + dir_.string(), "is the input " + square},
      {"eval " + square + " " + other + " --frames 3 --strip " + square, "is the input " + square},
  };
  for (const auto& c : cases) {
    const Outcome r = run(c.arguments);
    EXPECT_EQ(r.code, 2) << c.arguments << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.expected)) << c.arguments << ": " << r.output;
  }
  EXPECT_EQ(file_text(square), "4\n0 0\n1 0\n1 1\n0 1\n");
  EXPECT_EQ(file_text(other), "4\n0 0\n2 0\n2 2\n0 2\n");
  EXPECT_FALSE(std::filesystem::exists(path("h.json")));
  EXPECT_FALSE(std::filesystem::exists(path("b.svg")));
}

// Every command takes simple polygons, and refuses before it writes.
TEST_F(Cli, NonSimpleShapesAreRefusedByEveryCommandBeforeAnyOutput) {
  const std::string square = write("square.poly", "4\n0 0\n1 0\n1 1\n0 1\n");
  const std::string bowtie = write("bowtie.poly", "4\n0 0\n1 1\n1 0\n0 1\n");
  const std::string pinched = write("pinched.poly", "6\n0 0\n2 0\n1 1\n2 2\n0 2\n1 1\n");
  for (const std::string& bad : {bowtie, pinched}) {
    const Outcome distance = run("distance " + square + " " + bad);
    EXPECT_EQ(distance.code, 2) << distance.output;
    EXPECT_TRUE(contains(distance.output, bad)) << distance.output;
    EXPECT_TRUE(contains(distance.output, "not a simple polygon")) << distance.output;
  }
  const Outcome stats = run("stats " + square + " " + square + " " + bowtie);
  EXPECT_EQ(stats.code, 2) << stats.output;
  EXPECT_FALSE(contains(stats.output, "levels")) << stats.output;
  EXPECT_EQ(std::count(stats.output.begin(), stats.output.end(), '\n'), 1) << stats.output;
}
