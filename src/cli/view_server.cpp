#include "view_server.h"
#include "shape_files.h"

#include "web_assets.h"

#include <polyblend/io/poly.h>
#include <polyblend/pictures/svg.h>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>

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

std::string stem_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return name.substr(0, name.rfind('.'));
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

// The API's answers are not compressed: brotli takes some 100 ms on a polygon
// of 2,000 vertices, where the blend takes one. The library compresses exactly
// "application/json", so the charset parameter keeps them out.
constexpr const char* json_type = "application/json; charset=utf-8";

void send_error(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(json{{"error", message}}.dump(), json_type);
}

}  // namespace

bool is_loopback_address(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1" || address.rfind("::ffff:127.", 0) == 0;
}

struct View_server::Impl {
  Spec_morph& session;
  std::mutex mutex;  // one request at a time on the session
  httplib::Server server;
  int port = 0;  // set once bound, before serving

  explicit Impl(Spec_morph& s) : session(s) {}

  // Runs `respond` on the session under the lock; refused settings are 400.
  template <class F>
  void api(httplib::Response& res, F&& respond) {
    try {
      const std::lock_guard<std::mutex> lock(mutex);
      respond();
    } catch (const Bad_request& e) {
      send_error(res, 400, e.what());
    } catch (const Invalid_input& e) {
      send_error(res, 400, e.what());
    } catch (const std::exception& e) {
      send_error(res, 500, e.what());
    }
  }

  // A page on another site could reach a loopback server through the
  // browser, by a DNS name that resolves to 127.0.0.1: only our own host
  // names are served.
  bool own_host(const httplib::Request& req) const {
    const std::string host = req.get_header_value("Host"), suffix = ":" + std::to_string(port);
    return host == "127.0.0.1" + suffix || host == "localhost" + suffix || host == "[::1]" + suffix;
  }

  // Before binding: the socket options apply to the listening socket.
  void route() {
    server.set_payload_max_length(view_request_limit);
    // The headers and the body go out in separate writes: without this, the
    // body waits for the client's delayed acknowledgement (some 40 ms).
    server.set_tcp_nodelay(true);
    server.set_default_headers({{"Cache-Control", "no-store"},
                                {"X-Content-Type-Options", "nosniff"},
                                {"Content-Security-Policy",
                                 "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
                                 "connect-src 'self'; frame-ancestors 'none'"}});
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (is_loopback_address(req.remote_addr) && own_host(req)) return httplib::Server::HandlerResponse::Unhandled;
      send_error(res, 403, "only requests from this machine for 127.0.0.1:" + std::to_string(port) + " are served");
      return httplib::Server::HandlerResponse::Handled;
    });
    server.Get("/api/info", [this](const httplib::Request&, httplib::Response& res) {
      api(res, [&] { res.set_content(info_json(session).dump(), json_type); });
    });
    server.Post("/api/blend", [this](const httplib::Request& req, httplib::Response& res) {
      api(res, [&] { res.set_content(blend_text(session, parse_frame_request(req.body, session)), json_type); });
    });
    server.Post("/api/spec", [this](const httplib::Request& req, httplib::Response& res) {
      api(res, [&] {
        std::ostringstream out;
        write_blend_spec(out, parse_frame_request(req.body, session).frame);
        res.set_header("Content-Disposition", "attachment; filename=\"polyblend-frame.json\"");
        res.set_content(out.str(), json_type);
      });
    });
    server.Post("/api/poly", [this](const httplib::Request& req, httplib::Response& res) {
      api(res, [&] {
        const Frame_request r = parse_frame_request(req.body, session);
        Polygon_2d linear;
        std::ostringstream out;
        write_poly(out, main_polygon(session, r, linear));
        res.set_header("Content-Disposition", "attachment; filename=\"polyblend-blend.poly\"");
        res.set_content(out.str(), "text/plain");
      });
    });
    // The page's own files, looked up by exact path: nothing else exists.
    server.Get(".*", [](const httplib::Request& req, httplib::Response& res) {
      const Web_asset* asset = find_asset(req.path);
      if (!asset) return send_error(res, 404, "no such page: " + req.path);
      res.set_content(reinterpret_cast<const char*>(asset->data), asset->size, content_type(asset->path).c_str());
    });
  }
};

View_server::View_server(Spec_morph& session, int port) : impl_(std::make_unique<Impl>(session)) {
  impl_->route();
  if (port == 0)
    port_ = impl_->server.bind_to_any_port("127.0.0.1");
  else if (impl_->server.bind_to_port("127.0.0.1", port))
    port_ = port;
  if (port_ <= 0) throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port));
  impl_->port = port_;
}

View_server::~View_server() = default;

std::string View_server::url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

void View_server::run() { impl_->server.listen_after_bind(); }

void View_server::stop() { impl_->server.stop(); }

}  // namespace polyblend::cli
