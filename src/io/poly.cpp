#include <polyblend/base/limits.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/text_file.h>
#include "io/quoted.h"
#include "io/read_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <vector>

namespace polyblend {

namespace {

// The words of `line` between the characters that `>>` on a stream takes for
// space in the "C" locale, split by hand: a string stream per line made
// reading and checking three 20,000-vertex outlines take 61 ms, not 44.
void split_words(const std::string& line, std::vector<std::string>& words) {
  constexpr const char* space = " \t\n\v\f\r";
  for (std::size_t at = line.find_first_not_of(space); at != std::string::npos;) {
    const std::size_t end = line.find_first_of(space, at);  // npos: the word runs to the end
    words.emplace_back(line, at, end - at);
    at = line.find_first_not_of(space, end);
  }
}

// Splits the stream into whitespace-separated tokens, keeping line numbers.
class Token_reader {
 public:
  Token_reader(std::istream& in, const std::string& source) : in_(in), source_(source) {}

  bool next(std::string& token) {
    while (pending_.empty() || cursor_ == pending_.size()) {
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_;
      if (line.find('\0') != std::string::npos) fail(line_, "binary data (a NUL byte)");
      pending_.clear();
      cursor_ = 0;
      split_words(line, pending_);
    }
    token = pending_[cursor_++];
    return true;
  }

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw File_error(source_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { fail(line_, what); }
  std::size_t line() const { return line_; }

 private:
  std::istream& in_;
  std::string source_;
  std::vector<std::string> pending_;
  std::size_t cursor_ = 0;
  std::size_t line_ = 0;
};

// One coordinate of vertex i of the ring that `ring` names ("ring 2"), or
// of the polygon (""); the refusals say which rule the token breaks.
double parse_coordinate(const Token_reader& reader, const std::string& token, const std::string& ring, std::size_t i) {
  const char* end = token.data() + token.size();
  double value = 0;
  const auto [ptr, ec] = internal::read_double(token.data(), end, value);
  const auto vertex = [&] { return (ring.empty() ? "" : ring + ", ") + "vertex " + std::to_string(i); };
  if (ec == std::errc::result_out_of_range)
    reader.fail(vertex() + ": the number " + internal::quoted(token) + " is out of the range of doubles");
  if (ec != std::errc() || ptr != end)
    reader.fail("expected a number for " + vertex() + ", found " + internal::quoted(token));
  if (!std::isfinite(value)) reader.fail(vertex() + " has a non-finite coordinate " + internal::quoted(token));
  return value;
}

// A non-negative integer token; `what` names it in refusals.
std::size_t parse_integer(const Token_reader& reader, const std::string& token, const std::string& what) {
  if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos)
    reader.fail("expected " + what + " (a non-negative integer), found " + internal::quoted(token));
  std::size_t value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || ptr != token.data() + token.size())
    reader.fail(what + " " + internal::quoted(token) + " is too large");
  return value;
}

// A vertex count; with the `earlier` vertices of the shape's rings before
// it, at most max_file_vertices in all, refused before anything is
// allocated for the vertices.
std::size_t parse_count(Token_reader& reader, const std::string& token, std::size_t earlier = 0) {
  const std::size_t count = parse_integer(reader, token, "the vertex count");
  if (count > max_file_vertices - earlier)
    reader.fail("the file declares " + (earlier ? std::to_string(earlier) + " + " : std::string()) + token +
                " vertices, more than the " + std::to_string(max_file_vertices) + " that polyblend reads of a shape");
  return count;
}

std::string first_token(Token_reader& reader) {
  std::string token;
  if (!reader.next(token)) reader.fail(reader.line() + 1, "expected the vertex count, found an empty file");
  return token;
}

// `count` vertices into `polygon`, of the ring that `ring` names ("ring 2")
// or of the polygon ("").
void read_vertices(Token_reader& reader, std::size_t count, const std::string& ring, Polygon_2d& polygon) {
  polygon.reserve(std::min<std::size_t>(count, 1 << 16));  // a short file with a large count allocates little
  const std::string owner = ring.empty() ? "the file" : ring;
  std::string token;
  for (std::size_t i = 0; i < count; ++i) {
    double xy[2];
    for (double& c : xy) {
      if (!reader.next(token))
        reader.fail(reader.line() + 1,
                    owner + " declares " + std::to_string(count) + " vertices but ends after " + std::to_string(i));
      c = parse_coordinate(reader, token, ring, i);
    }
    polygon.push_back({xy[0], xy[1]});
  }
}

void read_end(Token_reader& reader, const std::string& after) {
  std::string token;
  if (reader.next(token)) reader.fail("unexpected data " + internal::quoted(token) + " after " + after);
}

// A plain polygon, after its count `token`: its vertices, then nothing.
Polygon_2d read_plain(Token_reader& reader, const std::string& token) {
  const std::size_t count = parse_count(reader, token);
  Polygon_2d polygon;
  read_vertices(reader, count, "", polygon);
  read_end(reader, "the " + std::to_string(count) + " declared vertices");
  return polygon;
}

// After "rings": the ring count, then per ring its vertex count, "outer" or
// "hole K", and its vertices.
Shape_2d read_rings(Token_reader& reader) {
  std::string token;
  if (!reader.next(token)) reader.fail(reader.line() + 1, "expected the ring count after 'rings', found the end");
  const std::size_t rings = parse_integer(reader, token, "the ring count");
  if (rings == 0 || rings > max_file_vertices / 3)
    reader.fail("the ring count must be from 1 to " + std::to_string(max_file_vertices / 3) + ", found " + token);
  Shape_2d shape;
  std::size_t vertices = 0;
  for (std::size_t j = 0; j < rings; ++j) {
    const std::string ring = "ring " + std::to_string(j);
    if (!reader.next(token))
      reader.fail(reader.line() + 1,
                  "the file declares " + std::to_string(rings) + " rings but ends after " + std::to_string(j));
    const std::size_t count = parse_count(reader, token, vertices);
    const std::string expected = ring + ": expected 'outer' or 'hole K' after its vertex count";
    if (!reader.next(token)) reader.fail(reader.line() + 1, expected + ", found the end");
    if (token != "outer" && token != "hole") reader.fail(expected + ", found " + internal::quoted(token));
    std::size_t part = Shape_2d::outer;
    if (token == "hole") {
      if (!reader.next(token)) reader.fail(reader.line() + 1, ring + ": expected the index of its outer ring");
      part = parse_integer(reader, token, ring + "'s outer ring");
    }
    shape.rings.emplace_back();
    shape.part_of.push_back(part);
    read_vertices(reader, count, ring, shape.rings.back());
    vertices += count;
  }
  read_end(reader, "the " + std::to_string(rings) + " declared rings");
  return shape;
}

}  // namespace

Polygon_2d read_poly(std::istream& in, const std::string& source) {
  // The whole text within the cap first: a line has no length limit.
  std::istringstream text(internal::read_text(in, source));
  Token_reader reader(text, source);
  const std::string token = first_token(reader);
  if (token == "rings")
    reader.fail(
        "the file holds a shape of several rings, not one outline (shapes with holes and parts are read by "
        "read_poly_shape, as polyblend check does)");
  return read_plain(reader, token);
}

Shape_2d read_poly_shape(std::istream& in, const std::string& source) {
  // The whole text within the cap first, as read_poly.
  std::istringstream text(internal::read_text(in, source));
  Token_reader reader(text, source);
  const std::string token = first_token(reader);
  return token == "rings" ? read_rings(reader) : Shape_2d::of_polygon(read_plain(reader, token));
}

Shape_2d read_poly_shape(const std::string& path) {
  std::ifstream in = internal::open_for_reading(path);
  return read_poly_shape(in, path);
}

Polygon_2d read_poly(const std::string& path) {
  std::ifstream in = internal::open_for_reading(path);
  return read_poly(in, path);
}

std::string format_double(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ec == std::errc() ? ptr : buffer);
}

namespace {

void write_vertices(std::ostream& out, const Polygon_2d& polygon) {
  for (const Point_2d& p : polygon) out << format_double(p.x) << ' ' << format_double(p.y) << '\n';
}

}  // namespace

void write_poly(std::ostream& out, const Polygon_2d& polygon) {
  out << polygon.size() << '\n';
  write_vertices(out, polygon);
}

void write_poly(const std::string& path, const Polygon_2d& polygon) {
  std::ostringstream text;
  write_poly(text, polygon);
  write_text_file(path, text.str());
}

void write_poly(std::ostream& out, const Shape_2d& shape) {
  if (shape.rings.size() == 1 && !shape.is_hole(0)) return write_poly(out, shape.rings[0]);
  out << "rings " << shape.rings.size() << '\n';
  for (std::size_t j = 0; j < shape.rings.size(); ++j) {
    out << shape.rings[j].size() << (shape.is_hole(j) ? " hole " + std::to_string(shape.part_of[j]) : " outer") << '\n';
    write_vertices(out, shape.rings[j]);
  }
}

void write_poly(const std::string& path, const Shape_2d& shape) {
  std::ostringstream text;
  write_poly(text, shape);
  write_text_file(path, text.str());
}

}  // namespace polyblend
