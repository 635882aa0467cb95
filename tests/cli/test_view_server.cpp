// The server of `polyblend view`, started in-process on a free loopback port:
// its blends are the library's, bit for bit; bad requests are refused.
#include "test_support.h"
#include "view_server.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/handover.h>
#include <polyblend/io/blend_spec.h>
#include <polyblend/io/poly.h>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using nlohmann::json;
using polyblend::Polygon_2d;
using polyblend::Spec_morph;
using polyblend::cli::View_server;

const std::string specs = std::string(POLYBLEND_TEST_DATA_DIR) + "/../../examples/specs/";

// A server on a free port, serving from a thread until the end of the test.
class Running_server {
 public:
  explicit Running_server(Spec_morph& session) : server_(session), thread_([this] { server_.run(); }) {}
  ~Running_server() {
    server_.stop();
    thread_.join();
  }
  httplib::Client client() const { return httplib::Client("127.0.0.1", server_.port()); }
  int port() const { return server_.port(); }

 private:
  View_server server_;
  std::thread thread_;
};

Polygon_2d points_of(const json& points) {
  Polygon_2d out;
  for (const json& p : points) out.push_back({p[0].get<double>(), p[1].get<double>()});
  return out;
}

// Every coordinate printed with round-trip precision: equal text, equal doubles.
void expect_same_polygon(const Polygon_2d& actual, const Polygon_2d& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    ASSERT_EQ(polyblend::format_double(actual[i].x), polyblend::format_double(expected[i].x)) << "vertex " << i;
    ASSERT_EQ(polyblend::format_double(actual[i].y), polyblend::format_double(expected[i].y)) << "vertex " << i;
  }
}

// The repair's fixtures were found on hierarchies of the greedy schedule.
polyblend::Morph_options greedy() {
  polyblend::Morph_options options;
  options.construction.schedule = polyblend::Removal_schedule::greedy;
  return options;
}

// The library's own hierarchy of a session's shapes.
polyblend::Numeric_hierarchy library_hierarchy(const Spec_morph& session,
                                               const polyblend::Morph_options& options = {}) {
  const auto kernel_shapes = polyblend::kernel_points(session.shapes());
  return polyblend::make_numeric_hierarchy(polyblend::Compatible_hierarchy_2<>(kernel_shapes, options.construction));
}

json post(const Running_server& server, const std::string& path, const json& body, int expected_status = 200) {
  const auto res = server.client().Post(path.c_str(), body.dump(), "application/json");
  EXPECT_TRUE(res);
  if (!res) return {};
  EXPECT_EQ(res->status, expected_status) << res->body;
  return json::parse(res->body);
}

// The shapes of a corpus set blended with one weight per shape.
class View_server_set : public ::testing::Test {
 protected:
  View_server_set()
      : files(polyblend_test::set_files("paper-bird-donkey-n200")),
        session(polyblend::cli::uniform_spec(files, 200), polyblend::read_shape_files(files), {}),
        server(session) {}

  std::vector<std::string> files;
  Spec_morph session;
  Running_server server;
};

TEST_F(View_server_set, BlendIsTheLibrarysBlendBitForBit) {
  // The library's own hierarchy of the same shapes, blended by a fresh Blender.
  const polyblend::Numeric_hierarchy h = library_hierarchy(session);
  for (const bool scaling : {false, true}) {
    // Normalised once these sum to 1 - 2^-53: normalised twice they would change.
    const std::vector<double> weights{0.4, 0.7};
    const json answer = post(server, "/api/blend", {{"weights", {weights}}, {"scaling", {scaling}}});
    expect_same_polygon(points_of(answer["points"]), polyblend::blend(h, weights, scaling));
  }
  const json linear = post(server, "/api/blend", {{"weights", {{2.0, 1.0}}}, {"method", "linear"}, {"compare", true}});
  expect_same_polygon(points_of(linear["points"]), polyblend::linear_blend(h, {2.0, 1.0}));
  expect_same_polygon(points_of(linear["linear"]), polyblend::linear_blend(h, {2.0, 1.0}));
}

// With the repair switch, the blend is the library's repaired blend; a
// self-intersecting blend comes back simple.
TEST(View_server, RepairIsTheLibrarysRepairedBlend) {
  const std::vector<std::string> files = polyblend_test::set_files("jet-spider-n300");
  Spec_morph session(polyblend::cli::uniform_spec(files, 300), polyblend::read_shape_files(files), greedy());
  Running_server server(session);
  const polyblend::Numeric_hierarchy h = library_hierarchy(session, greedy());
  const std::vector<double> weights{0.5, 0.5};
  ASSERT_FALSE(polyblend::check_simple(polyblend::blend(h, weights)).simple);
  const json answer = post(server, "/api/blend", {{"weights", {weights}}, {"repair", true}});
  const Polygon_2d repaired = polyblend::blend(h, weights, false, polyblend::Blender_options{true});
  expect_same_polygon(points_of(answer["points"]), repaired);
  EXPECT_TRUE(polyblend::check_simple(repaired).simple);
  EXPECT_TRUE(answer["repair"]["repaired"].get<bool>());
  EXPECT_TRUE(answer["repair"]["simple"].get<bool>());
  const json plain = post(server, "/api/blend", {{"weights", {weights}}, {"repair", false}});
  expect_same_polygon(points_of(plain["points"]), polyblend::blend(h, weights));
}

// The answer says how far the repair's last resort pulled the blend.
TEST(View_server, RepairAnswerSaysHowFarTheLastResortPulled) {
  const std::string dir = polyblend_test::data_dir() + "/repair/forced-drop/";
  const std::vector<std::string> files = {dir + "a.poly", dir + "b.poly"};
  Spec_morph session(polyblend::cli::uniform_spec(files, 25), polyblend::read_shape_files(files), greedy());
  Running_server server(session);
  const polyblend::Numeric_hierarchy h = library_hierarchy(session, greedy());
  const std::vector<double> weights{0.79048283710144462, 0.11343992014881224};
  polyblend::Blender blender(h, polyblend::Blender_options{true});
  const json answer = post(server, "/api/blend", {{"weights", {weights}}, {"repair", true}});
  expect_same_polygon(points_of(answer["points"]), blender.blend(weights));
  ASSERT_GT(blender.repair_report().pull_toward_heaviest_shape, 0);
  EXPECT_EQ(answer["repair"]["pulled_toward_heaviest_shape"].get<double>(),
            blender.repair_report().pull_toward_heaviest_shape);
  EXPECT_EQ(answer["repair"]["vertices_pulled"].get<std::size_t>(),
            blender.repair_report().vertices_pulled_toward_heaviest_shape);
  EXPECT_TRUE(answer["repair"]["simple"].get<bool>());
}

TEST_F(View_server_set, PolyDownloadIsWritePolyOfTheBlend) {
  const json settings = {{"weights", {{0.25, 0.75}}}};
  const auto res = server.client().Post("/api/poly", settings.dump(), "application/json");
  ASSERT_TRUE(res);
  std::ostringstream expected;
  polyblend::write_poly(expected, points_of(post(server, "/api/blend", settings)["points"]));
  EXPECT_EQ(res->body, expected.str());
}

TEST_F(View_server_set, SpecDownloadReproducesTheFrame) {
  const json settings = {{"weights", {{0.4, 0.9}}}, {"scaling", {true}}};
  const Polygon_2d shown = points_of(post(server, "/api/blend", settings)["points"]);
  const auto res = server.client().Post("/api/spec", settings.dump(), "application/json");
  ASSERT_TRUE(res);
  std::istringstream text(res->body);
  polyblend::Blend_spec spec = polyblend::read_blend_spec(text, "frame.json");
  ASSERT_EQ(spec.groups.size(), 1u);
  EXPECT_EQ(spec.groups[0].weights, (std::vector<double>{0.4, 0.9}));
  EXPECT_TRUE(spec.groups[0].scaling);
  Spec_morph again(std::move(spec), {}, {});
  expect_same_polygon(again.frame(0.0), shown);
}

TEST_F(View_server_set, LevelShowsThePolygonAndTheTrianglesAboveIt) {
  const int level = session.hierarchy().level_count() / 2;
  const json answer = post(server, "/api/blend", {{"level", level}})["level"];
  EXPECT_EQ(answer["level"], level);
  const std::size_t size = answer["points"].size();
  EXPECT_EQ(size, session.hierarchy().topology().polygon_at_level(level).size());
  ASSERT_FALSE(answer["triangles"].empty());
  for (const json& t : answer["triangles"]) {
    EXPECT_GT(t[3].get<int>(), level);
    for (int k = 0; k < 3; ++k) EXPECT_LT(t[k].get<std::size_t>(), size);
  }
}

TEST_F(View_server_set, InfoDescribesTheSession) {
  const auto res = server.client().Get("/api/info");
  ASSERT_TRUE(res);
  const json info = json::parse(res->body);
  EXPECT_EQ(info["shapes"].size(), 2u);
  EXPECT_EQ(info["shapes"][0]["points"].size(), 200u);
  EXPECT_EQ(info["groups"].size(), 1u);
  EXPECT_EQ(info["level_count"], session.hierarchy().level_count());
  EXPECT_EQ(info["level_colours"].size(), static_cast<std::size_t>(session.hierarchy().level_count() + 1));
  EXPECT_FALSE(info["morph"].get<bool>());
}

TEST_F(View_server_set, BadRequestsGet400WithAMessage) {
  const std::string level_too_high = json{{"level", session.hierarchy().level_count() + 1}}.dump();
  for (const std::string body :
       {std::string("{"), std::string("[]"), std::string(R"({"weights": [[-1, 1]]})"),
        std::string(R"({"weights": [[0, 0]]})"), std::string(R"({"weights": [[1]]})"),
        std::string(R"({"weights": [[1e308, 1e308]]})"), std::string(R"({"weights": [[1, 2], [1, 2]]})"),
        std::string(R"({"t": 2})"), std::string(R"({"sigma": 0})"), std::string(R"({"sigma": "4"})"),
        std::string(R"({"level": 1.5})"), level_too_high, std::string(R"({"method": "cubic"})"),
        std::string(R"({"scaling": [1]})"), std::string(R"({"compare": "yes"})"), std::string(R"({"repair": 1})"),
        std::string(R"({"wieghts": []})")}) {
    const auto res = server.client().Post("/api/blend", body, "application/json");
    ASSERT_TRUE(res) << body;
    EXPECT_EQ(res->status, 400) << body;
    EXPECT_FALSE(json::parse(res->body)["error"].get<std::string>().empty()) << body;
  }
  EXPECT_EQ(post(server, "/api/blend", json::object())["points"].size(), 200u);  // and it still serves
}

TEST_F(View_server_set, OversizedBodiesAreRefused) {
  const std::string body = "{\"t\": 0" + std::string(polyblend::cli::view_request_limit, ' ') + "}";
  const auto res = server.client().Post("/api/blend", body, "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 413);
}

TEST_F(View_server_set, ServesOnlyItsOwnFiles) {
  httplib::Client client = server.client();
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<script src=\"view.js\">"), std::string::npos);
  ASSERT_TRUE(client.Get("/view.js"));
  EXPECT_EQ(client.Get("/view.js")->status, 200);
  for (const char* path : {"/../CMakeLists.txt", "/%2e%2e/%2e%2e/CMakeLists.txt", "/..%2fCMakeLists.txt",
                           "/web/index.html", "/view.js/../../CMakeLists.txt", "//etc/passwd", "/etc/passwd"}) {
    const auto res = client.Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 404) << path;
    EXPECT_EQ(res->body.find("cmake_minimum_required"), std::string::npos) << path;
  }
}

TEST_F(View_server_set, RequestsForAnotherHostAreRefused) {
  // What a page on another site would send through a name that resolves to 127.0.0.1.
  const auto res = server.client().Get("/api/info", {{"Host", "attacker.example:80"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 403);
}

TEST(View_server, LoopbackAddresses) {
  using polyblend::cli::is_loopback_address;
  for (const char* local : {"127.0.0.1", "127.1.2.3", "::1", "::ffff:127.0.0.1"})
    EXPECT_TRUE(is_loopback_address(local)) << local;
  for (const char* remote : {"10.0.0.1", "192.168.1.2", "::ffff:10.0.0.1", "1127.0.0.1", "fe80::1", ""})
    EXPECT_FALSE(is_loopback_address(remote)) << remote;
}

// A spec with groups: the server's blend is the weight field's.
TEST(View_server, GroupBlendIsTheWeightFieldsBlend) {
  Spec_morph session(specs + "turkey-with-duck-head.json");
  Running_server server(session);
  const std::vector<std::vector<double>> weights{{0.2, 0.8, 0.0}, {0.1, 0.0, 0.9}};
  const json answer = post(server, "/api/blend", {{"weights", weights}, {"sigma", 2.5}, {"scaling", {true, false}}});

  std::vector<polyblend::Vertex_group> groups = polyblend::vertex_groups(session.spec());
  groups[0].scaling = true;
  const polyblend::Weight_field field(session.hierarchy().topology(), groups, 2.5, session.spec().epsilon);
  polyblend::Blender blender(session.hierarchy());
  expect_same_polygon(points_of(answer["points"]), blender.blend(field.mix(polyblend::Group_weights(weights))));
}

// A morph spec: a frame without weights is the spec's at time t, as `blend --spec --t` gives it.
TEST(View_server, MorphFrameIsTheSpecsFrame) {
  Spec_morph session(specs + "dog-to-duck-via-turkey.json");
  Running_server server(session);
  const json answer = post(server, "/api/blend", {{"t", 0.35}});
  Spec_morph reference(specs + "dog-to-duck-via-turkey.json");
  expect_same_polygon(points_of(answer["points"]), reference.frame(0.35));
}

// ---- Under abuse (loopback only) ----------------------------------------------

// A raw connection to the server: bytes out, bytes in, no HTTP library.
class Raw_connection {
 public:
  explicit Raw_connection(int port) : fd_(socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in at{};
    at.sin_family = AF_INET;
    at.sin_port = htons(static_cast<std::uint16_t>(port));
    at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = connect(fd_, reinterpret_cast<const sockaddr*>(&at), sizeof at) == 0;
  }
  ~Raw_connection() { close(fd_); }
  bool connected() const { return connected_; }
  // False once the server has stopped reading.
  bool send_all(const std::string& bytes) {
    for (std::size_t sent = 0; sent < bytes.size();) {
      const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return false;
      sent += static_cast<std::size_t>(n);
    }
    return true;
  }
  // What arrives until the server closes, or `limit` passes without a byte.
  std::string receive_until_closed(std::chrono::milliseconds limit = std::chrono::milliseconds(10000)) {
    std::string in;
    pollfd p{fd_, POLLIN, 0};
    char buffer[4096];
    while (poll(&p, 1, static_cast<int>(limit.count())) > 0) {
      const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0) break;
      in.append(buffer, static_cast<std::size_t>(n));
    }
    return in;
  }
  // The first answer's status line, or empty.
  std::string receive_status_line() {
    std::string in;
    char c;
    while (in.find("\r\n") == std::string::npos && recv(fd_, &c, 1, 0) == 1) in += c;
    return in.substr(0, in.find("\r\n"));
  }

 private:
  int fd_;
  bool connected_ = false;
};

std::string request_head(const std::string& method, const std::string& path, int port) {
  return method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n";
}

// A chunked body is bounded like any other: a 200 MiB chunked body was accepted.
TEST_F(View_server_set, ChunkedBodiesAreBoundedToo) {
  Raw_connection c(server.port());
  ASSERT_TRUE(c.connected());
  std::string chunk = std::string(4096, ' ');
  std::ostringstream head;
  head << std::hex << chunk.size() << "\r\n";
  std::string body = "{\"t\": 0";
  c.send_all(request_head("POST", "/api/blend", server.port()) +
             "Content-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n" + "7\r\n" + body + "\r\n");
  for (int k = 0; k < 64 && c.send_all(head.str() + chunk + "\r\n"); ++k) {
  }
  EXPECT_EQ(c.receive_status_line(), "HTTP/1.1 413 Payload Too Large");
  EXPECT_EQ(post(server, "/api/blend", json::object())["points"].size(), 200u);  // and it still serves
}

// Headers are bounded in size, and so in number: a 315 MB header flood was accepted.
TEST_F(View_server_set, HeaderFloodsAreRefused) {
  for (const std::string& flood : {std::string(polyblend::cli::view_header_limit, 'x'), std::string()}) {
    Raw_connection c(server.port());
    ASSERT_TRUE(c.connected());
    std::string request = request_head("GET", "/api/info", server.port());
    if (flood.empty())
      for (int k = 0; k < 10000; ++k) request += "X-" + std::to_string(k) + ": 1\r\n";
    else
      request += "X-Long: " + flood + "\r\n";
    c.send_all(request + "\r\n");
    EXPECT_EQ(c.receive_status_line(), "HTTP/1.1 431 Request Header Fields Too Large");
  }
  EXPECT_EQ(post(server, "/api/blend", json::object())["points"].size(), 200u);
}

// Eight connections that trickle a request a byte at a time and eight idle
// kept-alive ones hold no thread of the server: a normal client is served
// as fast as without them, and the trickling ones are cut off after 5 s.
TEST_F(View_server_set, SlowAndIdleConnectionsDoNotDelayOthers) {
  std::vector<std::unique_ptr<Raw_connection>> idle;
  for (int k = 0; k < 8; ++k) {
    idle.push_back(std::make_unique<Raw_connection>(server.port()));
    idle.back()->send_all(request_head("GET", "/api/info", server.port()) + "\r\n");
    EXPECT_EQ(idle.back()->receive_status_line(), "HTTP/1.1 200 OK");
  }
  std::atomic<bool> done{false};
  std::vector<std::thread> slow;
  std::vector<double> cut_after(8, 0.0);
  for (int k = 0; k < 8; ++k)
    slow.emplace_back([&, k] {
      Raw_connection c(server.port());
      const auto start = std::chrono::steady_clock::now();
      c.send_all(request_head("GET", "/api/info", server.port()));
      while (!done && c.send_all("X")) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      cut_after[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::vector<double> latency;
  for (int k = 0; k < 200; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const auto res = server.client().Get("/api/info");
    latency.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 200);
  }
  std::sort(latency.begin(), latency.end());
  const double p99 = latency[latency.size() * 99 / 100];
  std::printf("[ info     ] with 8 trickling and 8 idle connections: p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
              latency[latency.size() / 2], p99, latency.back());
  EXPECT_LT(p99, 100.0);
  for (std::thread& t : slow) t.join();  // each ends when the server cuts it off
  done = true;
  for (double seconds : cut_after) {
    EXPECT_GE(seconds, 4.5);
    EXPECT_LT(seconds, 8.0);
  }
}

// The testing hook answers raw bytes as a connection would: pipelined
// requests in turn, the limits, nothing for an incomplete request.
TEST_F(View_server_set, RawBytesGetTheAnswersOfAConnection) {
  const std::string get = request_head("GET", "/api/info", 8000) + "\r\n";
  const std::string two = polyblend::cli::answer_request_bytes(session, 8000, get + get);
  EXPECT_EQ(two.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << two;
  EXPECT_NE(two.find("HTTP/1.1 200 OK\r\n", 10), std::string::npos) << two;
  EXPECT_EQ(polyblend::cli::answer_request_bytes(session, 8000, get.substr(0, 20)), "");
  EXPECT_EQ(polyblend::cli::answer_request_bytes(session, 8000, "nonsense\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);
  EXPECT_EQ(polyblend::cli::answer_request_bytes(session, 8000, get, "10.0.0.1").rfind("HTTP/1.1 403", 0), 0u);
  EXPECT_EQ(polyblend::cli::answer_request_bytes(session, 8001, get).rfind("HTTP/1.1 403", 0), 0u);
  const std::string chunked = request_head("POST", "/api/blend", 8000) + "Transfer-Encoding: chunked\r\n\r\n" +
                              "10000\r\n" + std::string(0x10000, ' ') + "\r\n1\r\n \r\n0\r\n\r\n";
  EXPECT_EQ(polyblend::cli::answer_request_bytes(session, 8000, chunked).rfind("HTTP/1.1 413", 0), 0u);
  // A body that is not UTF-8 gets 400, its bytes replaced in the message (they made the message throw).
  const std::string body = "{\"repair\xfd: true}";
  const std::string not_utf8 = polyblend::cli::answer_request_bytes(
      session, 8000,
      request_head("POST", "/api/blend", 8000) + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
  EXPECT_EQ(not_utf8.rfind("HTTP/1.1 400", 0), 0u) << not_utf8;
  EXPECT_NE(not_utf8.find("\"error\""), std::string::npos) << not_utf8;
  EXPECT_EQ(polyblend::cli::answer_request_bytes(session, 8000, request_head("PUT", "/", 8000) + "\r\n")
                .rfind("HTTP/1.1 405", 0),
            0u);
}

}  // namespace
