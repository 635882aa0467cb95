#include <polyblend/base/limits.h>
#include <polyblend/io/blend_spec.h>
#include <polyblend/io/shape_file.h>
#include <polyblend/io/text_file.h>
#include "blend/weight_rules.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <sstream>

#include "io/read_text.h"
#include "parse_json.h"

#include <nlohmann/json.hpp>

namespace polyblend {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using internal::Rule_violation;

constexpr const char* format_name = "polyblend.blend";
constexpr int format_version = 1;

// ---- JSON paths ---------------------------------------------------------------

using internal::json_element;
using internal::json_member;

// The path of a violation's item within the list at `path`.
std::string item_path(const std::string& path, const Rule_violation& v) {
  return v.item == Rule_violation::npos ? path : json_element(path, v.item);
}

[[noreturn]] void spec_error(const std::string& source, const std::string& path, const std::string& what) {
  internal::Json_reader(source, "blend spec").fail(path, what);
}

std::string json_string(const std::string& text) { return Json(text).dump(); }

// ---- value rules, for specs from files and from memory ---------------------------

bool is_colour(const std::string& c) {
  return c.size() == 7 && c[0] == '#' &&
         std::all_of(c.begin() + 1, c.end(), [](char x) { return std::isxdigit(static_cast<unsigned char>(x)) != 0; });
}

void check_names(const Blend_spec& spec) {
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    const std::string path = json_member(json_element("groups", g), "name");
    if (spec.groups[g].name.empty()) spec_error(spec.source, path, "the name is empty");
    for (std::size_t h = 0; h < g; ++h)
      if (spec.groups[h].name == spec.groups[g].name)
        spec_error(spec.source, path,
                   "group name " + json_string(spec.groups[g].name) + " is also the name of groups[" +
                       std::to_string(h) + "]");
  }
}

void check_weight_list(const std::string& source, const std::string& path, const std::vector<double>& weights,
                       std::size_t shape_count) {
  if (auto v = internal::check_weights(weights.data(), weights.size(), shape_count))
    spec_error(source, item_path(path, *v), v->reason);
}

void check_group_weights(const Blend_spec& spec, const Blend_spec_group& group, std::size_t shape_count) {
  const std::string path = json_member("weights", group.name);
  if (group.weights.empty() && group.keyframes.empty())
    spec_error(spec.source, "weights", "no weights for group " + json_string(group.name));
  if (!group.weights.empty() && !group.keyframes.empty())
    spec_error(spec.source, path, "both constant weights and keyframes");
  if (group.keyframes.empty()) {
    check_weight_list(spec.source, path, group.weights, shape_count);
    return;
  }
  if (auto v = internal::check_key_times(group.keyframes)) {
    const std::string at = item_path(path, *v);
    spec_error(spec.source, v->item == Rule_violation::npos ? at : json_member(at, "t"), v->reason);
  }
  for (std::size_t k = 0; k < group.keyframes.size(); ++k)
    check_weight_list(spec.source, json_member(json_element(path, k), "weights"), group.keyframes[k].weights,
                      shape_count);
}

void check_partition(const Blend_spec& spec, std::size_t vertex_count) {
  std::vector<std::string> names;
  for (const Blend_spec_group& g : spec.groups) names.push_back(g.name);
  const auto v = internal::check_partition(vertex_groups(spec), vertex_count, names);
  if (!v) return;
  const std::string ranges =
      v->group == Rule_violation::npos ? "groups" : json_member(json_element("groups", v->group), "ranges");
  spec_error(spec.source, item_path(ranges, *v), v->reason);
}

// ---- reading ------------------------------------------------------------------

// Typed access to the JSON tree; every refusal names the field's path.
class Reader : public internal::Json_reader {
 public:
  explicit Reader(std::string source) : Json_reader(source, "blend spec"), source_(std::move(source)) {}

  // An object whose fields are all among `known`.
  const Json& object(const Json& value, const std::string& path, std::initializer_list<const char*> known) const {
    if (!value.is_object()) fail(path, "expected an object");
    for (const auto& field : value.items())
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return field.key() == k; })) {
        std::string list;
        for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(json_member(path, field.key()), "unknown field (the fields here are " + list + ")");
      }
    return value;
  }

  const Json& array(const Json& value, const std::string& path, const char* of) const {
    if (!value.is_array() || value.empty()) fail(path, std::string("expected a non-empty array of ") + of);
    return value;
  }

  double number(const Json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, "expected a number");
    return value.get<double>();
  }

  std::vector<double> numbers(const Json& value, const std::string& path) const {
    std::vector<double> out;
    for (std::size_t i = 0; i < array(value, path, "numbers").size(); ++i)
      out.push_back(number(value[i], json_element(path, i)));
    return out;
  }

  std::string text(const Json& value, const std::string& path) const {
    if (!value.is_string()) fail(path, "expected a string");
    return value.get<std::string>();
  }

  bool boolean(const Json& value, const std::string& path) const {
    if (!value.is_boolean()) fail(path, "expected true or false");
    return value.get<bool>();
  }

  std::size_t count(const Json& value, const std::string& path, const char* what) const {
    // JSON integers from 0 up are unsigned; a negative one is signed.
    if (!value.is_number_unsigned()) fail(path, std::string("expected ") + what + " (a non-negative integer)");
    return value.get<std::size_t>();
  }

  Vertex_id vertex(const Json& value, const std::string& path) const {
    const std::size_t v = count(value, path, "a vertex id");
    if (v > std::numeric_limits<Vertex_id>::max()) fail(path, "vertex " + std::to_string(v) + " is out of range");
    return static_cast<Vertex_id>(v);
  }

  // A path as written, made absolute against the spec's directory.
  std::string resolved(const std::string& path) const {
    return (fs::absolute(fs::path(source_)).parent_path() / fs::path(path)).lexically_normal().string();
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

void read_header(const Reader& r, const Json& root) {
  if (const Json* f = r.optional(root, "format"); f && *f != format_name)
    r.fail("format", std::string("expected \"") + format_name + "\"");
  if (const Json* v = r.optional(root, "version"); v && *v != format_version)
    r.fail("version", "expected " + std::to_string(format_version));
}

std::vector<std::string> read_shapes(const Reader& r, const Json& root) {
  const Json& shapes = r.array(r.required(root, "", "shapes"), "shapes", "file names");
  if (shapes.size() > max_shapes)
    r.fail("shapes", std::to_string(shapes.size()) + " shapes, more than the " + std::to_string(max_shapes) +
                         " that polyblend blends");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const std::string path = json_element("shapes", i);
    out.push_back(r.resolved(r.text(shapes[i], path)));
    // The error_code form, because a name the system cannot look up (too
    // long, say) is bad input like a missing file, not an exception to leak.
    const std::string file = split_shape_file_name(out.back()).file;  // without an SVG's #fragment
    std::error_code error;
    if (!fs::exists(file, error))
      r.fail(path, "file " + json_string(file) +
                       (error ? " cannot be looked up: " + error.message() : std::string(" does not exist")));
  }
  return out;
}

Blend_spec_group read_group(const Reader& r, const Json& value, const std::string& path) {
  const Json& g = r.object(value, path, {"name", "ranges", "colour", "scaling"});
  Blend_spec_group group;
  group.name = r.text(r.required(g, path, "name"), json_member(path, "name"));
  const std::string ranges_path = json_member(path, "ranges");
  const Json& ranges = r.array(r.required(g, path, "ranges"), ranges_path, "ranges [first, last]");
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const std::string range_path = json_element(ranges_path, i);
    if (!ranges[i].is_array() || ranges[i].size() != 2) r.fail(range_path, "expected a range [first, last]");
    group.ranges.push_back(
        {r.vertex(ranges[i][0], json_element(range_path, 0)), r.vertex(ranges[i][1], json_element(range_path, 1))});
  }
  if (const Json* c = r.optional(g, "colour")) group.colour = r.text(*c, json_member(path, "colour"));
  if (const Json* s = r.optional(g, "scaling")) group.scaling = r.boolean(*s, json_member(path, "scaling"));
  return group;
}

void read_keyframes(const Reader& r, const Json& keys, const std::string& path, Blend_spec_group& group) {
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string key_path = json_element(path, k);
    const Json& key = r.object(keys[k], key_path, {"t", "weights"});
    group.keyframes.push_back({r.number(r.required(key, key_path, "t"), json_member(key_path, "t")),
                               r.numbers(r.required(key, key_path, "weights"), json_member(key_path, "weights"))});
  }
}

// The weights object: group name -> constant weights or keyframes.
void read_weights(const Reader& r, const Json& root, Blend_spec& spec) {
  const Json& weights = r.required(root, "", "weights");
  if (!weights.is_object()) r.fail("weights", "expected an object: group name -> weights or keyframes");
  for (const auto& entry : weights.items()) {
    const std::string path = json_member("weights", entry.key());
    const auto group = std::find_if(spec.groups.begin(), spec.groups.end(),
                                    [&](const Blend_spec_group& g) { return g.name == entry.key(); });
    if (group == spec.groups.end()) r.fail(path, "unknown group " + json_string(entry.key()));
    const Json& value = r.array(entry.value(), path, "weights (one per shape) or keyframes");
    if (value.front().is_object())
      read_keyframes(r, value, path, *group);
    else
      group->weights = r.numbers(value, path);
  }
}

Interpolation read_interpolation(const Reader& r, const Json& value) {
  const std::string name = r.text(value, "interpolation");
  if (name == "linear") return Interpolation::linear;
  if (name == "smooth") return Interpolation::smooth;
  r.fail("interpolation", "expected \"linear\" or \"smooth\", found " + json_string(name));
}

void read_parameters(const Reader& r, const Json& root, Blend_spec& spec) {
  if (const Json* d = r.optional(root, "description")) spec.description = r.text(*d, "description");
  if (const Json* i = r.optional(root, "interpolation")) spec.interpolation = read_interpolation(r, *i);
  if (const Json* s = r.optional(root, "sigma")) spec.sigma = r.number(*s, "sigma");
  if (const Json* e = r.optional(root, "epsilon")) spec.epsilon = r.number(*e, "epsilon");
  if (const Json* f = r.optional(root, "frames")) spec.frames = r.count(*f, "frames", "a frame count");
  if (const Json* o = r.optional(root, "output")) spec.output = r.resolved(r.text(*o, "output"));
}

// The common vertex count of the shape files.
std::size_t read_vertex_count(const Reader& r, const std::vector<std::string>& shapes) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const std::size_t n = read_shape_file(shapes[i]).size();
    if (i > 0 && n != count)
      r.fail(json_element("shapes", i), json_string(shapes[i]) + " has " + std::to_string(n) +
                                            " vertices, shapes[0] has " + std::to_string(count));
    count = n;
  }
  return count;
}

// ---- writing ------------------------------------------------------------------

Json group_json(const Blend_spec_group& g) {
  Json ranges = Json::array();
  for (const Vertex_range& r : g.ranges) ranges.push_back({r.first, r.last});
  Json out{{"name", g.name}, {"ranges", ranges}};
  if (!g.colour.empty()) out["colour"] = g.colour;
  out["scaling"] = g.scaling;
  return out;
}

// A list of JSON texts, one per line at `indent`.
std::string lines(const std::vector<std::string>& items, const std::string& indent, char open, char close) {
  std::string out(1, open);
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ",\n" : "\n") + indent + "  " + items[i];
  return out + "\n" + indent + close;
}

std::string weights_text(const Blend_spec_group& g) {
  if (g.keyframes.empty()) return Json(g.weights).dump();
  std::vector<std::string> keys;
  for (const Weight_key& k : g.keyframes) keys.push_back(Json{{"t", k.time}, {"weights", k.weights}}.dump());
  return lines(keys, "    ", '[', ']');
}

}  // namespace

Blend_spec read_blend_spec(std::istream& in, const std::string& source) {
  const Reader r(source);
  const Json root = internal::parse_json(in, source, source.empty() ? "blend spec" : source);
  r.object(root, "",
           {"format", "version", "description", "shapes", "groups", "weights", "interpolation", "sigma", "epsilon",
            "frames", "output"});
  read_header(r, root);
  Blend_spec spec;
  spec.source = source;
  spec.shapes = read_shapes(r, root);
  const Json& groups = r.array(r.required(root, "", "groups"), "groups", "groups");
  for (std::size_t g = 0; g < groups.size(); ++g)
    spec.groups.push_back(read_group(r, groups[g], json_element("groups", g)));
  check_names(spec);
  read_weights(r, root, spec);
  read_parameters(r, root, spec);
  validate_against(spec, read_vertex_count(r, spec.shapes), spec.shapes.size());
  return spec;
}

Blend_spec read_blend_spec(const std::string& path) {
  std::ifstream in = internal::open_for_reading(path);
  return read_blend_spec(in, path);
}

void validate_against(const Blend_spec& spec, std::size_t vertex_count, std::size_t shape_count) {
  if (spec.shapes.size() != shape_count)
    spec_error(
        spec.source, "shapes",
        "expected " + std::to_string(shape_count) + " shapes, the spec names " + std::to_string(spec.shapes.size()));
  if (spec.groups.empty()) spec_error(spec.source, "groups", "expected at least one group");
  check_names(spec);
  for (std::size_t g = 0; g < spec.groups.size(); ++g)
    if (!spec.groups[g].colour.empty() && !is_colour(spec.groups[g].colour))
      spec_error(spec.source, json_member(json_element("groups", g), "colour"),
                 "expected a colour \"#rrggbb\", found " + json_string(spec.groups[g].colour));
  check_partition(spec, vertex_count);
  for (const Blend_spec_group& g : spec.groups) check_group_weights(spec, g, shape_count);
  if (auto reason = internal::check_sigma(spec.sigma)) spec_error(spec.source, "sigma", *reason);
  if (auto reason = internal::check_epsilon(spec.epsilon)) spec_error(spec.source, "epsilon", *reason);
  if (spec.frames == 0) spec_error(spec.source, "frames", "expected at least one frame");
  if (spec.frames > max_frames)
    spec_error(
        spec.source, "frames",
        std::to_string(spec.frames) + " frames are more than the " + std::to_string(max_frames) + " a morph renders");
}

void write_blend_spec(std::ostream& out, const Blend_spec& spec, const std::string& directory) {
  auto path_text = [&](const std::string& path) {
    if (directory.empty()) return path;
    const fs::path base = fs::absolute(directory).lexically_normal();
    return fs::absolute(path).lexically_normal().lexically_proximate(base).generic_string();
  };
  std::vector<std::string> fields{"\"format\": " + json_string(format_name),
                                  "\"version\": " + std::to_string(format_version)};
  if (!spec.description.empty()) fields.push_back("\"description\": " + json_string(spec.description));
  std::vector<std::string> shapes, groups, weights;
  for (const std::string& s : spec.shapes) shapes.push_back(json_string(path_text(s)));
  for (const Blend_spec_group& g : spec.groups) {
    groups.push_back(group_json(g).dump());
    weights.push_back(json_string(g.name) + ": " + weights_text(g));
  }
  fields.push_back("\"shapes\": " + lines(shapes, "  ", '[', ']'));
  fields.push_back("\"groups\": " + lines(groups, "  ", '[', ']'));
  fields.push_back("\"weights\": " + lines(weights, "  ", '{', '}'));
  fields.push_back(std::string("\"interpolation\": ") +
                   (spec.interpolation == Interpolation::smooth ? "\"smooth\"" : "\"linear\""));
  fields.push_back("\"sigma\": " + Json(spec.sigma).dump());
  fields.push_back("\"epsilon\": " + Json(spec.epsilon).dump());
  fields.push_back("\"frames\": " + std::to_string(spec.frames));
  if (!spec.output.empty()) fields.push_back("\"output\": " + json_string(path_text(spec.output)));
  out << lines(fields, "", '{', '}') << '\n';
}

void write_blend_spec(const std::string& path, const Blend_spec& spec) {
  std::ostringstream text;
  write_blend_spec(text, spec, fs::absolute(path).parent_path().string());
  write_text_file(path, text.str());
}

std::vector<Vertex_group> vertex_groups(const Blend_spec& spec) {
  std::vector<Vertex_group> out;
  for (const Blend_spec_group& g : spec.groups) out.push_back({g.ranges, g.scaling});
  return out;
}

std::vector<Weight_track> weight_tracks(const Blend_spec& spec) {
  std::vector<Weight_track> out;
  for (const Blend_spec_group& g : spec.groups)
    out.push_back(g.keyframes.empty() ? Weight_track(g.weights) : Weight_track(g.keyframes, spec.interpolation));
  return out;
}

double frame_time(const Blend_spec& spec, std::size_t frame) {
  return spec.frames <= 1 ? 0.0 : static_cast<double>(frame) / static_cast<double>(spec.frames - 1);
}

}  // namespace polyblend
