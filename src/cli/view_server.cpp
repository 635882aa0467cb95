#include "view_server.h"
#include "shape_files.h"

#include "web_assets.h"

#include <polyblend/io/poly.h>
#include <polyblend/pictures/svg.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace polyblend::cli {

namespace {

using nlohmann::json;

// A request the client got wrong: 400 with the message.
class Bad_request : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What one request asks for: the frame as a spec of constant weights (the
// spec that `blend --spec` reproduces), the method and the extras.
struct Frame_request {
  Blend_spec frame;
  bool linear = false;   // the main shape: the linear baseline instead of the hierarchical blend
  bool compare = false;  // also the linear baseline, side by side
  bool repair = false;   // the hierarchical blend with self-intersection repair
  int level = 0;         // > 0: also the hierarchy at this level
};

double number_field(const json& value, const std::string& name, double low, double high) {
  if (!value.is_number()) throw Bad_request(name + ": expected a number");
  const double x = value.get<double>();
  if (!std::isfinite(x) || x < low || x > high)
    throw Bad_request(name + ": " + format_double(x) + " is not in [" + format_double(low) + ", " +
                      format_double(high) + "]");
  return x;
}

const json& array_field(const json& value, const std::string& name, std::size_t size) {
  if (!value.is_array() || value.size() != size)
    throw Bad_request(name + ": expected an array of " + std::to_string(size));
  return value;
}

std::vector<double> shape_weights(const json& value, const std::string& name, std::size_t shape_count) {
  std::vector<double> out;
  for (std::size_t s = 0; s < shape_count; ++s)
    out.push_back(
        number_field(array_field(value, name, shape_count)[s], name + "[" + std::to_string(s) + "]", 0, HUGE_VAL));
  try {
    validate_weights(out, shape_count);
  } catch (const Invalid_input& e) {
    throw Bad_request(name + ": " + e.reason());
  }
  return out;
}

// The session's spec as one frame: each group's weights as given, or its
// track's at time t; the scaling flags and sigma as given or the spec's.
Frame_request parse_frame_request(const std::string& body, const Spec_morph& session) {
  json request;
  try {
    request = json::parse(body);
  } catch (const json::parse_error& e) {
    throw Bad_request(std::string("the body is not JSON: ") + e.what());
  }
  if (!request.is_object()) throw Bad_request("the body must be a JSON object");
  static const char* const known[] = {"t", "weights", "scaling", "sigma", "method", "compare", "repair", "level"};
  for (const auto& item : request.items())
    if (std::find(std::begin(known), std::end(known), item.key()) == std::end(known))
      throw Bad_request("unknown field '" + item.key() + "'");

  Frame_request out;
  out.frame = session.spec();
  Blend_spec& frame = out.frame;
  const std::size_t groups = frame.groups.size(), shapes = session.shapes().size();
  const double t = request.contains("t") ? number_field(request["t"], "t", 0, 1) : 0.0;
  for (std::size_t g = 0; g < groups; ++g) {
    Blend_spec_group& group = frame.groups[g];
    const std::string name = "weights[" + std::to_string(g) + "]";
    if (request.contains("weights") && !array_field(request["weights"], "weights", groups)[g].is_null())
      group.weights = shape_weights(request["weights"][g], name, shapes);
    else
      group.weights = session.tracks()[g].at(t);
    group.keyframes.clear();
    if (request.contains("scaling")) {
      const json& flag = array_field(request["scaling"], "scaling", groups)[g];
      if (!flag.is_boolean()) throw Bad_request("scaling[" + std::to_string(g) + "]: expected true or false");
      group.scaling = flag.get<bool>();
    }
  }
  if (request.contains("sigma")) {
    frame.sigma = number_field(request["sigma"], "sigma", 0, 1e6);
    if (!(frame.sigma > 0)) throw Bad_request("sigma: must be positive");
  }
  frame.frames = 1;
  frame.output.clear();
  if (session.spec().frames > 1)
    frame.description = "The frame at t = " + format_double(t) + " of: " + frame.description;
  if (request.contains("method")) {
    const json& method = request["method"];
    if (method != "hierarchical" && method != "linear")
      throw Bad_request("method: expected \"hierarchical\" or \"linear\"");
    out.linear = method == "linear";
  }
  if (request.contains("compare")) {
    if (!request["compare"].is_boolean()) throw Bad_request("compare: expected true or false");
    out.compare = request["compare"].get<bool>();
  }
  if (request.contains("repair")) {
    if (!request["repair"].is_boolean()) throw Bad_request("repair: expected true or false");
    out.repair = request["repair"].get<bool>();
  }
  if (request.contains("level")) {
    const int top = session.hierarchy().level_count();
    const double level = number_field(request["level"], "level", 0, top);
    if (level != std::floor(level)) throw Bad_request("level: expected an integer");
    out.level = static_cast<int>(level);
  }
  return out;
}

json points_json(const Polygon_2d& polygon) {
  json out = json::array();
  for (const Point_2d& p : polygon) out.push_back({p.x, p.y});
  return out;
}

const Polygon_2d& main_polygon(Spec_morph& session, const Frame_request& r, Polygon_2d& linear) {
  session.set_repair(r.repair);
  if (!r.linear) return session.frame(r.frame);
  linear = session.linear_frame(r.frame);
  return linear;
}

// The hierarchy at a level: its polygon, and the triangles above the level
// (all their vertices are alive there) as indices into it, with their levels.
json level_json(Spec_morph& session, const Frame_request& r) {
  session.set_repair(r.repair);
  const Level_polygon level = session.level_frame(r.frame, r.level);
  const Hierarchy_topology& topology = session.hierarchy().topology();
  std::vector<std::size_t> index(topology.vertex_count());
  for (std::size_t i = 0; i < level.ids.size(); ++i) index[level.ids[i]] = i;
  json triangles = json::array();
  for (const Hierarchy_triangle& t : topology.triangles())
    if (t.level > r.level) triangles.push_back({index[t.base[0]], index[t.detail], index[t.base[1]], t.level});
  return {{"level", r.level}, {"points", points_json(level.points)}, {"triangles", triangles}};
}

// Points as JSON text written directly, each number the shortest that reads
// back exactly: the polygons are most of every answer, and a JSON document
// of them would allocate a node per number.
void append_points(std::string& out, const Polygon_2d& polygon) {
  out += '[';
  for (const Point_2d& p : polygon) {
    out += out.back() == '[' ? "[" : ",[";
    out += format_double(p.x);
    out += ',';
    out += format_double(p.y);
    out += ']';
  }
  out += ']';
}

std::string blend_text(Spec_morph& session, const Frame_request& r) {
  std::string out = "{\"points\":";
  Polygon_2d linear;
  append_points(out, main_polygon(session, r, linear));
  if (r.repair && !r.linear) {
    const Repair_report& report = session.repair_report();
    out += std::string(",\"repair\":{\"repaired\":") + (report.repaired ? "true" : "false") +
           ",\"simple\":" + (report.simple ? "true" : "false") +
           ",\"pulled_toward_heaviest_shape\":" + json(report.pull_toward_heaviest_shape).dump() +
           ",\"vertices_pulled\":" + std::to_string(report.vertices_pulled_toward_heaviest_shape) + '}';
  }
  if (r.compare) {
    out += ",\"linear\":";
    append_points(out, session.linear_frame(r.frame));
  }
  json weights = json::array();
  for (const Blend_spec_group& g : r.frame.groups) weights.push_back(g.weights);
  out += ",\"weights\":" + weights.dump();
  if (r.level > 0) out += ",\"level\":" + level_json(session, r).dump();
  return out + '}';
}

json info_json(const Spec_morph& session) {
  const Blend_spec& spec = session.spec();
  const Numeric_hierarchy& h = session.hierarchy();
  json shapes = json::array();
  for (std::size_t s = 0; s < spec.shapes.size(); ++s)
    shapes.push_back({{"name", stem_of(spec.shapes[s])}, {"points", points_json(session.shapes()[s])}});
  json groups = json::array();
  bool morph = false;
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    const Blend_spec_group& group = spec.groups[g];
    json ranges = json::array();
    for (const Vertex_range& r : group.ranges) ranges.push_back({r.first, r.last});
    groups.push_back({{"name", group.name},
                      {"colour", group_colour(spec, g)},
                      {"ranges", ranges},
                      {"scaling", group.scaling},
                      {"weights", session.tracks()[g].at(0.0)},
                      {"keyframed", !group.keyframes.empty()}});
    morph = morph || !group.keyframes.empty();
  }
  json colours = json::array();
  for (int level = 0; level <= h.level_count(); ++level)
    colours.push_back(level_colour(std::max(level, 1), h.level_count()));
  return {{"description", spec.description},
          {"shapes", shapes},
          {"groups", groups},
          {"sigma", spec.sigma},
          {"morph", morph},
          {"frames", spec.frames},
          {"vertex_count", h.input_vertex_count()},
          {"triangle_count", h.triangle_count()},
          {"level_count", h.level_count()},
          {"level_colours", colours}};
}

std::string content_type(const std::string& path) {
  const std::string extension = path.substr(path.rfind('.') + 1);
  if (extension == "html") return "text/html; charset=utf-8";
  if (extension == "css") return "text/css; charset=utf-8";
  if (extension == "js") return "text/javascript; charset=utf-8";
  return "application/octet-stream";
}

const Web_asset* find_asset(const std::string& path) {
  const std::string wanted = path == "/" ? "/index.html" : path;
  for (std::size_t i = 0; i < web_asset_count; ++i)
    if (wanted == web_assets[i].path) return &web_assets[i];
  return nullptr;
}

// The API's answers are not compressed.
constexpr const char* json_type = "application/json; charset=utf-8";

namespace beast = boost::beast;
namespace http = boost::beast::http;
namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

// What a client may send and how long it may take: every bound holds for
// every body encoding, chunked included, and the timers run per request
// and per idle wait, not per byte, so a client that trickles is cut off.
constexpr auto request_timeout = std::chrono::seconds(5);
constexpr auto idle_timeout = std::chrono::seconds(5);  // between the requests of a kept-alive connection
constexpr unsigned requests_per_connection = 100;
constexpr std::size_t connection_limit = 64;  // beyond, a new connection is closed at once
constexpr unsigned io_threads = 4;

Response answer_with(unsigned status, std::string body, const char* type, unsigned version) {
  Response res{static_cast<http::status>(status), version};
  res.set(http::field::content_type, type);
  res.set(http::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  res.set("Content-Security-Policy",
          "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; "
          "frame-ancestors 'none'");
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

// JSON text of a value whose strings may hold bytes from the request or from
// file names that are not UTF-8: those are replaced, never thrown about.
std::string json_text(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }

Response error_answer(unsigned status, const std::string& message, unsigned version = 11) {
  return answer_with(status, json_text(json{{"error", message}}), json_type, version);
}

// The status for a request the parser refused.
unsigned refusal_status(const beast::error_code& ec) {
  if (ec == http::error::body_limit) return 413;
  if (ec == http::error::header_limit) return 431;
  return 400;
}

}  // namespace

bool is_loopback_address(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1" || address.rfind("::ffff:127.", 0) == 0;
}

namespace {

// The answers of the server, without the sockets: requests of one
// connection, or of the testing hook, go through `answer`.
class View_answers {
 public:
  View_answers(Spec_morph& session, int port) : session_(session), port_(port) {}

  void set_port(int port) { port_ = port; }

  // A parser with the limits above, for one request.
  static std::unique_ptr<http::request_parser<http::string_body>> make_parser() {
    auto parser = std::make_unique<http::request_parser<http::string_body>>();
    parser->header_limit(view_header_limit);
    parser->body_limit(view_request_limit);
    return parser;
  }

  // The answer to one parsed request from `peer`; what no handler expects
  // is a 500, never an exception out of the connection (it would stop the
  // server).
  Response answer(const Request& req, const std::string& peer) {
    const unsigned v = req.version();
    Response res = [&] {
      try {
        return route(req, peer, v);
      } catch (const std::exception& e) {
        return error_answer(500, e.what(), v);
      }
    }();
    res.keep_alive(req.keep_alive());
    return res;
  }

 private:
  Response route(const Request& req, const std::string& peer, unsigned v) {
    if (!is_loopback_address(peer) || !own_host(req))
      return error_answer(403, "only requests from this machine for 127.0.0.1:" + std::to_string(port_) + " are served",
                          v);
    const std::string target(req.target());
    if (req.method() == http::verb::get) return get(target, v);
    if (req.method() == http::verb::post) return post(target, req.body(), v);
    Response refused = error_answer(405, "only GET and POST are served", v);
    refused.set(http::field::allow, "GET, POST");
    return refused;
  }

  // A page on another site could reach a loopback server through the
  // browser, by a DNS name that resolves to 127.0.0.1: only our own host
  // names are served.
  bool own_host(const Request& req) const {
    const std::string host(req[http::field::host]), suffix = ":" + std::to_string(port_);
    return host == "127.0.0.1" + suffix || host == "localhost" + suffix || host == "[::1]" + suffix;
  }

  // Runs `respond` on the session under the lock; refused settings are 400.
  template <class F>
  Response api(unsigned version, F&& respond) {
    try {
      const std::lock_guard<std::mutex> lock(mutex_);
      return respond();
    } catch (const Bad_request& e) {
      return error_answer(400, e.what(), version);
    } catch (const Invalid_input& e) {
      return error_answer(400, e.what(), version);
    } catch (const std::exception& e) {
      return error_answer(500, e.what(), version);
    }
  }

  static Response download(std::string body, const char* type, const char* file, unsigned version) {
    Response res = answer_with(200, std::move(body), type, version);
    res.set(http::field::content_disposition, std::string("attachment; filename=\"") + file + "\"");
    return res;
  }

  Response post(const std::string& target, const std::string& body, unsigned v) {
    if (target == "/api/blend")
      return api(
          v, [&] { return answer_with(200, blend_text(session_, parse_frame_request(body, session_)), json_type, v); });
    if (target == "/api/spec")
      return api(v, [&] {
        std::ostringstream out;
        write_blend_spec(out, parse_frame_request(body, session_).frame);
        return download(out.str(), json_type, "polyblend-frame.json", v);
      });
    if (target == "/api/poly")
      return api(v, [&] {
        const Frame_request r = parse_frame_request(body, session_);
        Polygon_2d linear;
        std::ostringstream out;
        write_poly(out, main_polygon(session_, r, linear));
        return download(out.str(), "text/plain", "polyblend-blend.poly", v);
      });
    return error_answer(404, "no such page: " + target, v);
  }

  // The page's own files, looked up by exact path: nothing else exists.
  Response get(const std::string& target, unsigned v) {
    if (target == "/api/info")
      return api(v, [&] { return answer_with(200, json_text(info_json(session_)), json_type, v); });
    const Web_asset* asset = find_asset(target);
    if (!asset) return error_answer(404, "no such page: " + target, v);
    return answer_with(200, std::string(reinterpret_cast<const char*>(asset->data), asset->size),
                       content_type(asset->path).c_str(), v);
  }

  Spec_morph& session_;
  std::mutex mutex_;  // one request at a time on the session
  int port_;
};

// One connection: requests read and answered in turn, each within its time.
class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket socket, View_answers& answers, std::atomic<std::size_t>& open)
      : stream_(std::move(socket)), answers_(answers), open_(open) {
    beast::error_code ec;
    peer_ = stream_.socket().remote_endpoint(ec).address().to_string();
    // The headers and the body go out in separate writes: without this, the
    // body waits for the client's delayed acknowledgement (some 40 ms).
    stream_.socket().set_option(tcp::no_delay(true), ec);
  }
  ~Connection() { --open_; }

  void read() {
    parser_ = View_answers::make_parser();
    stream_.expires_after(served_ == 0 ? request_timeout : idle_timeout + request_timeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == asio::error::operation_aborted ||
        ec == asio::error::connection_reset || ec == asio::error::eof)
      return close();
    if (ec)
      return write(error_answer(refusal_status(ec), "the request is malformed or too large: " + ec.message()), true);
    Response res = answers_.answer(parser_->release(), peer_);
    const bool last = !res.keep_alive() || ++served_ >= requests_per_connection;
    if (last) res.keep_alive(false);
    write(std::move(res), last);
  }

  void write(Response res, bool last) {
    auto kept = std::make_shared<Response>(std::move(res));
    stream_.expires_after(request_timeout);
    http::async_write(stream_, *kept, [self = shared_from_this(), kept, last](beast::error_code ec, std::size_t) {
      if (ec || last) return self->close();
      self->read();
    });
  }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  beast::tcp_stream stream_;
  View_answers& answers_;
  std::atomic<std::size_t>& open_;
  beast::flat_buffer buffer_;
  std::unique_ptr<http::request_parser<http::string_body>> parser_;
  std::string peer_;
  unsigned served_ = 0;
};

}  // namespace

struct View_server::Impl {
  View_answers answers;
  std::atomic<std::size_t> connections{0};  // outlives the connections, which io_context destroys
  asio::io_context io{static_cast<int>(io_threads)};
  tcp::acceptor acceptor{io};

  explicit Impl(Spec_morph& session) : answers(session, 0) {}

  void accept() {
    acceptor.async_accept(asio::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
      if (ec == asio::error::operation_aborted) return;
      if (!ec && ++connections > connection_limit) {
        --connections;
        socket.close(ec);
      } else if (!ec) {
        std::make_shared<Connection>(std::move(socket), answers, connections)->read();
      }
      accept();
    });
  }
};

std::string answer_request_bytes(Spec_morph& session, int port, const std::string& bytes, const std::string& peer) {
  View_answers answers(session, port);
  std::string out;
  beast::flat_buffer buffer;
  buffer.commit(asio::buffer_copy(buffer.prepare(bytes.size()), asio::buffer(bytes)));
  // Each complete request in the bytes, as a connection reads them in turn;
  // an incomplete one at the end is left waiting, as on a connection.
  for (unsigned served = 0; served < requests_per_connection && buffer.size() > 0; ++served) {
    auto parser = View_answers::make_parser();
    parser->eager(true);
    // need_more means what is left waits for more bytes: put is not called
    // on it again, as a connection's read would not call it before more
    // arrive (Beast's chunk parser asserts as much).
    beast::error_code ec;
    while (!ec && !parser->is_done() && buffer.size() > 0) {
      const std::size_t used = parser->put(buffer.data(), ec);
      buffer.consume(used);
      if (!ec && used == 0) break;
    }
    if (ec == http::error::need_more || (!ec && !parser->is_done())) break;
    Response res = ec ? error_answer(refusal_status(ec), "the request is malformed or too large: " + ec.message())
                      : answers.answer(parser->release(), peer);
    std::ostringstream text;
    text << res;
    out += text.str();
    if (ec || !res.keep_alive()) break;
  }
  return out;
}

View_server::View_server(Spec_morph& session, int port) : impl_(std::make_unique<Impl>(session)) {
  beast::error_code ec;
  const tcp::endpoint at(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port));
  impl_->acceptor.open(at.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(at, ec);
  if (!ec) impl_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec || port < 0 || port > 65535)
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + (ec ? ": " + ec.message() : ""));
  port_ = impl_->acceptor.local_endpoint().port();
  impl_->answers.set_port(port_);
}

View_server::~View_server() = default;

std::string View_server::url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

// The calling thread and three more serve: a blend in progress holds one
// of them, and idle or trickling connections hold none (every read is
// asynchronous).
void View_server::run() {
  impl_->accept();
  std::vector<std::thread> others;
  for (unsigned i = 1; i < io_threads; ++i) others.emplace_back([this] { impl_->io.run(); });
  impl_->io.run();
  for (std::thread& t : others) t.join();
}

void View_server::stop() { impl_->io.stop(); }

}  // namespace polyblend::cli
