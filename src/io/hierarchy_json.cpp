#include <polyblend/base/Invalid_input.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/text_file.h>
#include "io/quoted.h"

#include "io/read_text.h"
#include "parse_json.h"

#include <boost/multiprecision/cpp_int.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace polyblend {

using Json = nlohmann::ordered_json;

bool Hierarchy_document::has_rational_coordinates() const {
  for (const auto& shape : points)
    for (const auto& xy : shape)
      if (!xy[0].rational.empty() || !xy[1].rational.empty()) return true;
  return false;
}

namespace {

// "p/q" of decimal integers, q > 0: the one form of an exact coordinate.
bool is_rational_text(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto integer = [](const std::string& s, bool allow_sign) {
    const std::size_t start = allow_sign && !s.empty() && s[0] == '-' ? 1 : 0;
    return s.size() > start && s.find_first_not_of("0123456789", start) == std::string::npos;
  };
  return slash != std::string::npos && integer(text.substr(0, slash), true) && integer(text.substr(slash + 1), false) &&
         text.find_first_not_of('0', slash + 1) != std::string::npos;
}

// The writer makes the text itself rather than a JSON value per element:
// building and dumping nlohmann-json objects was a third of the `hierarchy`
// command on 20,000-vertex shapes. The layout is what `dump()` gives, one
// element per line, so that large files stay readable and diffable.
class Json_text {
 public:
  // The text collects in `text`; with `out`, it goes out in pieces, so
  // that a large file is never held whole.
  explicit Json_text(std::string& text, std::ostream* out = nullptr) : text_(text), out_(out) {}
  ~Json_text() { flush(); }
  Json_text(const Json_text&) = delete;
  Json_text& operator=(const Json_text&) = delete;

  Json_text& operator<<(const char* text) {
    text_ += text;
    return *this;
  }
  Json_text& operator<<(const std::string& text) {
    text_ += text;
    return *this;
  }
  template <class Integer, class = std::enable_if_t<std::is_integral_v<Integer>>>
  Json_text& operator<<(Integer value) {
    char digits[24];
    text_.append(digits, std::to_chars(digits, digits + sizeof digits, value).ptr);
    return *this;
  }
  // The shortest digits that read back as the same double, with ".0" where
  // they would otherwise read as an integer (and -0.0 as 0).
  Json_text& number(double value) {
    char digits[40];
    char* const end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    text_.append(digits, end);
    if (std::find_if(digits, end, [](char c) { return c == '.' || c == 'e'; }) == end) text_ += ".0";
    return *this;
  }
  void end_element() {
    if (out_ && text_.size() > (1u << 16)) flush();
  }

 private:
  void flush() {
    if (!out_) return;
    out_->write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }

  std::string& text_;
  std::ostream* out_;
};

// The same rule as the reader's: what the writer refuses, no reader would take back.
void write_coordinate(Json_text& out, const Exact_coordinate& c, std::size_t shape, std::size_t vertex) {
  if (!c.rational.empty()) {
    if (!is_rational_text(c.rational))
      throw Invalid_input(shape, vertex, "the rational coordinate \"" + c.rational + "\" is not \"p/q\"");
    out << "\"" << c.rational << "\"";
    return;
  }
  if (!std::isfinite(c.value)) throw Invalid_input(shape, vertex, "a coordinate is not finite");
  out.number(c.value);
}

void write_points(Json_text& out, const std::vector<std::array<Exact_coordinate, 2>>& points, std::size_t shape) {
  out << "[";
  for (std::size_t i = 0; i < points.size(); ++i) {
    out << (i ? ",[" : "[");
    write_coordinate(out, points[i][0], shape, i);
    out << ",";
    write_coordinate(out, points[i][1], shape, i);
    out << "]";
  }
  out << "]";
}

void write_event(Json_text& out, const Hierarchy_event& e) {
  if (e.kind == Hierarchy_event::Kind::insert)
    out << "{\"op\":\"insert\",\"vertex\":" << e.vertex << ",\"after\":" << e.after << ",\"before\":" << e.before
        << "}";
  else
    out << "{\"op\":\"remove\",\"vertex\":" << e.vertex << ",\"level\":" << e.level << "}";
}

void write_triangle(Json_text& out, const Hierarchy_triangle& t) {
  out << "{\"detail\":" << t.detail << ",\"base\":[" << t.base[0] << "," << t.base[1] << "],\"level\":" << t.level
      << ",\"parent\":";
  if (t.parent == Hierarchy_triangle::no_parent)
    out << "null}";
  else
    out << t.parent << "}";
}

// `write(i)` writes element i < `count` of the array `name`.
template <class Write>
void write_array(Json_text& out, const char* name, std::size_t count, const Write& write, bool last) {
  out << "  \"" << name << "\": [";
  for (std::size_t i = 0; i < count; ++i) {
    out << (i ? ",\n    " : "\n    ");
    write(i);
    out.end_element();
  }
  out << (count == 0 ? "]" : "\n  ]") << (last ? "\n" : ",\n");
}

void write_ring(Json_text& out, const Hierarchy_rings& rings, std::size_t j) {
  out << "{\"kind\":" << (rings.is_hole(j) ? "\"hole\"" : "\"outer\"") << ",\"first\":" << rings.first_vertex(j)
      << ",\"size\":" << rings.sizes[j];
  if (rings.is_hole(j)) out << ",\"part\":" << rings.part_of[j];
  out << "}";
}

// Version 2 only for shapes of several rings, so that polygons' files stay
// readable by readers of version 1.
void write_document(Json_text& out, const Hierarchy_document& doc) {
  const Hierarchy_topology& t = doc.topology;
  const Hierarchy_rings& rings = t.rings();
  const bool several_rings = rings.count() > 1;
  out << "{\n"
      << "  \"format\": \"polyblend.hierarchy\",\n"
      << "  \"version\": " << (several_rings ? 2 : 1) << ",\n"
      << "  \"shape_count\": " << doc.points.size() << ",\n"
      << "  \"input_vertex_count\": " << t.input_vertex_count() << ",\n"
      << "  \"vertex_count\": " << t.vertex_count() << ",\n"
      << "  \"level_count\": " << t.level_count() << ",\n";
  if (several_rings)
    write_array(
        out, "rings", rings.count(), [&](std::size_t j) { write_ring(out, rings, j); }, false);
  write_array(
      out, "points", doc.points.size(), [&](std::size_t s) { write_points(out, doc.points[s], s); }, false);
  write_array(
      out, "events", t.events().size(), [&](std::size_t i) { write_event(out, t.events()[i]); }, false);
  write_array(
      out, "triangles", t.triangles().size(), [&](std::size_t i) { write_triangle(out, t.triangles()[i]); }, false);
  out << "  \"root\": " << t.root() << "\n}\n";
}

// Enough for the text of doubles with full digits, so that it is seldom
// copied as it grows: most of a large file's time went to those copies.
std::size_t text_size_estimate(const Hierarchy_document& doc) {
  std::size_t points = 0;
  for (const auto& shape : doc.points) points += shape.size();
  return 1024 + 44 * points + 56 * doc.topology.events().size() + 64 * doc.topology.triangles().size() +
         64 * doc.topology.rings().count();
}

// ----- reading -----------------------------------------------------------

class Reader : public internal::Json_reader {
 public:
  explicit Reader(std::string source) : Json_reader(std::move(source), "hierarchy JSON") {}

  const Json& field(const Json& object, const std::string& path, const char* name) const {
    return required(object, path, name);
  }

  std::size_t index(const Json& value, const std::string& path, std::size_t limit, const char* what) const {
    return in_range(raw_index(value, path, what), path, limit, what);
  }

  // An index as the file gives it, before its range is known.
  unsigned long long raw_index(const Json& value, const std::string& path, const char* what) const {
    // JSON integers from 0 up are unsigned; a negative one is signed.
    if (!value.is_number_unsigned()) fail(path, std::string("expected a non-negative integer (") + what + ")");
    return value.get<unsigned long long>();
  }

  std::size_t in_range(unsigned long long value, const std::string& path, std::size_t limit, const char* what) const {
    if (value >= limit)
      fail(path, std::string(what) + " " + std::to_string(value) + " is out of range (at most " +
                     std::to_string(limit - 1) + ")");
    return static_cast<std::size_t>(value);
  }

  int level(const Json& value, const std::string& path) const {
    if (!value.is_number_integer() || value.get<long long>() < 1 ||
        value.get<long long>() > std::numeric_limits<int>::max())
      fail(path, "expected a level (a positive integer)");
    return value.get<int>();
  }

  const Json& array(const Json& value, const std::string& path, std::size_t size = npos) const {
    if (!value.is_array()) fail(path, "expected an array");
    if (size != npos && value.size() != size)
      fail(path, "expected " + std::to_string(size) + " elements, found " + std::to_string(value.size()));
    return value;
  }

  Exact_coordinate coordinate(const Json& value, const std::string& path) const {
    if (value.is_number()) {
      const double d = value.get<double>();
      if (!std::isfinite(d)) fail(path, "coordinate is not finite");
      return {d, ""};
    }
    if (!value.is_string()) fail(path, "expected a number or a rational \"p/q\"");
    const std::string text = value.get<std::string>();
    if (!is_rational_text(text))
      fail(path, "expected a rational \"p/q\" of decimal integers (q > 0), found \"" + text + "\"");
    return {rational_value(text, path), text};
  }

  // The double of an exact rational whose parts may have any number of
  // digits (a file of the exact kernel): the quotient truncated toward zero,
  // computed exactly, not by dividing two rounded parts, which overflow long
  // before the quotient does.
  double rational_value(const std::string& text, const std::string& path) const {
    const std::size_t slash = text.find('/');
    const bool negative = text[0] == '-';
    const Integer numerator = decimal(text.substr(negative ? 1 : 0, slash - (negative ? 1 : 0)));
    const Integer denominator = decimal(text.substr(slash + 1));
    if (numerator > denominator * largest_double)
      fail(path, "the rational " + internal::quoted(text) + " is beyond the range of doubles");
    const double magnitude = truncated_quotient(numerator, denominator);
    return negative ? -magnitude : magnitude;
  }

  using Integer = boost::multiprecision::cpp_int;
  inline static const Integer largest_double{std::numeric_limits<double>::max()};

  // Decimal digits (a leading zero would make them octal to cpp_int).
  static Integer decimal(const std::string& digits) {
    const std::size_t first = digits.find_first_not_of('0');
    return first == std::string::npos ? Integer(0) : Integer(digits.substr(first));
  }

  // n / d rounded toward zero to a double, for 0 <= n / d <= DBL_MAX: the
  // quotient is taken with 53 significant bits (fewer where the result is
  // subnormal), and then scaled exactly.
  static double truncated_quotient(const Integer& n, const Integer& d) {
    if (n == 0) return 0.0;
    // 2^(e - 1) <= n / d < 2^(e + 1) for e = the difference of the bit lengths.
    const long e = static_cast<long>(msb(n)) - static_cast<long>(msb(d));
    const long shift = std::min(53 - e, 1074L);  // the scale that leaves 53 or 54 integer bits, within the subnormals
    Integer q = shift >= 0 ? Integer((n << shift) / d) : Integer(n / (d << -shift));
    if (q == 0) return 0.0;  // below the smallest subnormal
    long scale = shift;
    if (msb(q) == 53) {  // 54 bits: drop the last one, truncating (a subnormal quotient never has them)
      q >>= 1;
      --scale;
    }
    return std::ldexp(q.convert_to<double>(), static_cast<int>(-scale));
  }

  static std::string at(const std::string& path, std::size_t i) { return internal::json_element(path, i); }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

// Indices as the file gives them, checked against their range once the
// whole file is read (the points, which give the range, may come after
// them); the path of a refusal is made again from the element's position.
struct Raw_event {
  unsigned long long vertex = 0, after = 0, before = 0;
  int level = 0;  // 0 for an insertion
};

Raw_event read_event(const Reader& r, const Json& e, const std::string& path) {
  const Json& op = r.field(e, path, "op");
  Raw_event out;
  out.vertex = r.raw_index(r.field(e, path, "vertex"), path + ".vertex", "vertex");
  if (op == "insert") {
    out.after = r.raw_index(r.field(e, path, "after"), path + ".after", "vertex");
    out.before = r.raw_index(r.field(e, path, "before"), path + ".before", "vertex");
  } else if (op == "remove") {
    out.level = r.level(r.field(e, path, "level"), path + ".level");
  } else {
    r.fail(path + ".op", "expected \"insert\" or \"remove\"");
  }
  return out;
}

struct Raw_triangle {
  unsigned long long detail = 0, base[2] = {0, 0};
  int level = 0;
  std::optional<unsigned long long> parent;
};

Raw_triangle read_triangle(const Reader& r, const Json& t, const std::string& path) {
  Raw_triangle out;
  out.detail = r.raw_index(r.field(t, path, "detail"), path + ".detail", "vertex");
  const Json& base = r.array(r.field(t, path, "base"), path + ".base", 2);
  for (int k = 0; k < 2; ++k) out.base[k] = r.raw_index(base[k], Reader::at(path + ".base", k), "vertex");
  out.level = r.level(r.field(t, path, "level"), path + ".level");
  const Json& parent = r.field(t, path, "parent");
  if (!parent.is_null()) out.parent = r.raw_index(parent, path + ".parent", "triangle index");
  return out;
}

std::vector<Hierarchy_event> checked_events(const Reader& r, const std::vector<Raw_event>& raw,
                                            std::size_t vertex_count) {
  std::vector<Hierarchy_event> out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Raw_event& e = raw[i];
    const std::string path = Reader::at("events", i);
    const auto vertex = [&](unsigned long long v, const char* field) {
      return static_cast<Vertex_id>(r.in_range(v, path + "." + field, vertex_count, "vertex"));
    };
    const Vertex_id v = vertex(e.vertex, "vertex");
    if (e.level == 0)
      out.push_back(Hierarchy_event::insertion(v, vertex(e.after, "after"), vertex(e.before, "before"), 0));
    else
      out.push_back(Hierarchy_event::removal(v, e.level));
  }
  // An insertion belongs to the level of the removal that follows it.
  int next_level = 0;
  for (auto it = out.rbegin(); it != out.rend(); ++it) {
    if (it->kind == Hierarchy_event::Kind::remove)
      next_level = it->level;
    else
      it->level = next_level;
  }
  return out;
}

std::vector<Hierarchy_triangle> checked_triangles(const Reader& r, const std::vector<Raw_triangle>& raw,
                                                  std::size_t vertex_count) {
  std::vector<Hierarchy_triangle> out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Raw_triangle& t = raw[i];
    const std::string path = Reader::at("triangles", i);
    Hierarchy_triangle tri;
    tri.detail = static_cast<Vertex_id>(r.in_range(t.detail, path + ".detail", vertex_count, "vertex"));
    for (int k = 0; k < 2; ++k)
      tri.base[k] =
          static_cast<Vertex_id>(r.in_range(t.base[k], Reader::at(path + ".base", k), vertex_count, "vertex"));
    tri.level = t.level;
    if (t.parent) tri.parent = r.in_range(*t.parent, path + ".parent", raw.size(), "triangle index");
    out.push_back(tri);
  }
  return out;
}

// The large arrays of a hierarchy file, read one element at a time as the
// parser completes it: a parsed JSON tree takes some twenty times its text,
// and the elements of "points", "events" and "triangles" are most of a
// file. Each element is converted and dropped from the tree; what is left
// of the tree is the small top-level object.
class Streamed_arrays {
 public:
  explicit Streamed_arrays(const Reader& r) : r_(r) {}

  // nlohmann-json's parser callback; false drops the value just parsed.
  bool operator()(int depth, nlohmann::ordered_json::parse_event_t event, Json& parsed) {
    using Event = nlohmann::ordered_json::parse_event_t;
    switch (event) {
      case Event::key:
        if (depth == 1)
          section_ = parsed == "points"      ? points
                     : parsed == "events"    ? events
                     : parsed == "triangles" ? triangles
                                             : other;
        return true;
      case Event::object_start:
        if (depth == 2 && section_ == points) r_.fail(Reader::at("points", shapes.size()), "expected an array");
        return true;
      case Event::array_start:
        if (depth == 2 && section_ == points) vertex_ = 0;  // a shape's array opens
        return true;
      case Event::array_end:
      case Event::object_end:
      case Event::value:
        return element(depth, event, parsed);
    }
    return true;
  }

  std::vector<std::vector<std::array<Exact_coordinate, 2>>> shapes;
  std::vector<std::size_t> shape_sizes;  // elements of each shape's array, as given
  std::vector<Raw_event> raw_events;
  std::vector<Raw_triangle> raw_triangles;

 private:
  enum Section { other, points, events, triangles };

  // `depth` is that of the value: 1 for a top-level field, 2 for an element
  // of its array, 3 for an element of a shape's array.
  bool element(int depth, nlohmann::ordered_json::parse_event_t event, Json& parsed) {
    using Event = nlohmann::ordered_json::parse_event_t;
    const bool ends = event != Event::value;  // an array or object closed, at the depth of its value
    if (section_ == points && depth == 3) {
      const std::string path = Reader::at(Reader::at("points", shapes.size()), vertex_);
      const Json& xy = r_.array(parsed, path, 2);
      current_.push_back({r_.coordinate(xy[0], path + "[0]"), r_.coordinate(xy[1], path + "[1]")});
      ++vertex_;
      return false;
    }
    if (section_ == points && depth == 2) {  // a shape's array closed, or a value where one belongs
      if (!ends) r_.array(parsed, Reader::at("points", shapes.size()));
      shapes.push_back(std::move(current_));
      shape_sizes.push_back(vertex_);
      current_.clear();
      return false;
    }
    if (section_ == events && depth == 2) {
      raw_events.push_back(read_event(r_, parsed, Reader::at("events", raw_events.size())));
      return false;
    }
    if (section_ == triangles && depth == 2) {
      raw_triangles.push_back(read_triangle(r_, parsed, Reader::at("triangles", raw_triangles.size())));
      return false;
    }
    return true;
  }

  const Reader& r_;
  Section section_ = other;
  std::size_t vertex_ = 0;
  std::vector<std::array<Exact_coordinate, 2>> current_;
};

}  // namespace

void write_hierarchy_json(std::ostream& out, const Hierarchy_document& doc) {
  std::string text;
  Json_text json(text, &out);
  write_document(json, doc);
}

void write_hierarchy_json(const std::string& path, const Hierarchy_document& doc) {
  std::string text;
  text.reserve(text_size_estimate(doc));
  Json_text json(text);
  write_document(json, doc);
  write_text_file(path, text);
}

// Version 2's "rings", checked against the input vertex count n.
Hierarchy_rings read_rings(const Reader& r, const Json& root, std::size_t n) {
  const Json& list = r.array(r.field(root, "", "rings"), "rings");
  if (list.empty()) r.fail("rings", "expected at least one ring");
  Hierarchy_rings rings;
  std::size_t first = 0;
  for (std::size_t j = 0; j < list.size(); ++j) {
    const std::string path = Reader::at("rings", j);
    const Json& ring = list[j];
    const Json& kind = r.field(ring, path, "kind");
    if (kind != "outer" && kind != "hole") r.fail(path + ".kind", "expected \"outer\" or \"hole\"");
    if (r.raw_index(r.field(ring, path, "first"), path + ".first", "vertex") != first)
      r.fail(path + ".first", "expected " + std::to_string(first) + ": rings follow one another from vertex 0");
    // Each size is at most n - first, so first stays at most n and the limit never wraps.
    const std::size_t size = r.index(r.field(ring, path, "size"), path + ".size", n - first + 1, "ring size");
    if (size < 3) r.fail(path + ".size", "a ring needs at least 3 vertices");
    rings.sizes.push_back(size);
    first += size;
    if (kind == "outer") {
      rings.part_of.push_back(Hierarchy_rings::outer);
      continue;
    }
    const std::size_t part = r.index(r.field(ring, path, "part"), path + ".part", list.size(), "ring index");
    if (list[part].value("kind", "") != "outer") r.fail(path + ".part", "names a ring that is not outer");
    rings.part_of.push_back(part);
  }
  if (first != n)
    r.fail("rings", "hold " + std::to_string(first) + " vertices, not the input_vertex_count " + std::to_string(n));
  return rings;
}

Hierarchy_document read_hierarchy_json(std::istream& in, const std::string& source) {
  const Reader r(source);
  Streamed_arrays streamed(r);
  const Json root = internal::parse_json(in, source, source, std::ref(streamed));
  if (!root.is_object()) r.fail("", "expected a JSON object");
  if (r.field(root, "", "format") != "polyblend.hierarchy") r.fail("format", "expected \"polyblend.hierarchy\"");
  const Json& version = r.field(root, "", "version");
  if (version != 1 && version != 2) r.fail("version", "unsupported version (this reader knows versions 1 and 2)");
  r.array(r.field(root, "", "points"), "points");
  std::vector<std::vector<std::array<Exact_coordinate, 2>>>& points = streamed.shapes;
  const std::size_t shape_count =
      r.index(r.field(root, "", "shape_count"), "shape_count", points.size() + 1, "shape count");
  if (shape_count == 0 || shape_count != points.size())
    r.fail("shape_count",
           "is " + std::to_string(shape_count) + " but \"points\" has " + std::to_string(points.size()) + " shapes");
  const std::size_t vertex_count = streamed.shape_sizes[0];
  const std::size_t n =
      r.index(r.field(root, "", "input_vertex_count"), "input_vertex_count", vertex_count + 1, "input vertex count");
  if (r.index(r.field(root, "", "vertex_count"), "vertex_count", vertex_count + 1, "vertex count") != vertex_count)
    r.fail("vertex_count", "does not match the " + std::to_string(vertex_count) + " points of shape 0");
  if (n < 3) r.fail("input_vertex_count", "a polygon needs at least 3 vertices");
  for (std::size_t s = 0; s < points.size(); ++s)
    if (streamed.shape_sizes[s] != vertex_count)
      r.fail(Reader::at("points", s), "expected " + std::to_string(vertex_count) + " elements, found " +
                                          std::to_string(streamed.shape_sizes[s]));
  r.array(r.field(root, "", "events"), "events");
  r.array(r.field(root, "", "triangles"), "triangles");
  Hierarchy_document doc;
  doc.points = std::move(points);
  std::vector<Hierarchy_event> events = checked_events(r, streamed.raw_events, vertex_count);
  std::vector<Hierarchy_triangle> triangles = checked_triangles(r, streamed.raw_triangles, vertex_count);
  if (triangles.empty()) r.fail("triangles", "expected at least the root triangle");
  Hierarchy_rings rings = version == 2 ? read_rings(r, root, n) : Hierarchy_rings::one_ring(n);
  if (triangles.size() < rings.count()) r.fail("triangles", "expected at least one root triangle per ring");
  const std::size_t root_index = triangles.size() - rings.count() + rings.first_part();
  if (r.index(r.field(root, "", "root"), "root", triangles.size(), "triangle index") != root_index)
    r.fail("root", version == 2 ? "the root must be the first outer ring's root triangle, " + std::to_string(root_index)
                                : std::string("the root must be the last triangle"));
  doc.topology = Hierarchy_topology(std::move(rings), vertex_count, std::move(events), std::move(triangles));
  return doc;
}

Numeric_hierarchy numeric_hierarchy_of(const Hierarchy_document& document) {
  std::vector<Polygon_2d> points;
  for (const auto& shape : document.points) {
    points.emplace_back();
    for (const auto& xy : shape) points.back().push_back({xy[0].value, xy[1].value});
  }
  return Numeric_hierarchy(document.topology, std::move(points));
}

Hierarchy_document read_hierarchy_json(const std::string& path) {
  std::ifstream in = internal::open_for_reading(path);
  return read_hierarchy_json(in, path);
}

}  // namespace polyblend
