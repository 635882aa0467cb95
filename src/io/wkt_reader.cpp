#include <polyblend/base/limits.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/wkt.h>
#include "io/quoted.h"
#include "io/read_text.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <string>
#include <utility>

namespace polyblend {

namespace {

// A parenthesis, a comma, a word (a maximal run of other non-space
// characters: a keyword or a number), or the end of the input.
struct Token {
  enum Kind { open, close, comma, word, end };
  Kind kind = end;
  std::string text;
  std::size_t line = 1;
  std::size_t column = 1;
};

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool is_delimiter(char c) { return is_space(c) || c == '(' || c == ')' || c == ','; }

std::string upper_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::toupper(c); });
  return text;
}

std::string describe(const Token& token) {
  return token.kind == Token::end ? "the end of the input" : internal::quoted(token.text);
}

class Wkt_lexer {
 public:
  Wkt_lexer(std::string text, const std::string& source) : text_(std::move(text)), source_(source) {}

  Token next() {
    while (at_ < text_.size() && is_space(text_[at_])) advance();
    Token token;
    token.line = line_;
    token.column = column_;
    if (at_ == text_.size()) return token;
    const char c = text_[at_];
    token.kind = c == '(' ? Token::open : c == ')' ? Token::close : c == ',' ? Token::comma : Token::word;
    do {
      token.text += text_[at_];
      advance();
    } while (token.kind == Token::word && at_ < text_.size() && !is_delimiter(text_[at_]));
    return token;
  }

  [[noreturn]] void fail(const Token& at, const std::string& reason) const {
    throw File_error(source_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " + reason);
  }

 private:
  void advance() {
    if (text_[at_++] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
  }

  std::string text_;
  std::string source_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
  std::size_t column_ = 1;
};

double to_number(const Wkt_lexer& lexer, const Token& token) {
  if (token.kind != Token::word) lexer.fail(token, "expected a number, found " + describe(token));
  const char* end = token.text.data() + token.text.size();
  double value = 0;
  const auto [ptr, ec] = internal::read_double(token.text.data(), end, value);
  if (ec == std::errc::result_out_of_range)
    lexer.fail(token, "the number " + describe(token) + " is out of the range of doubles");
  if (ec != std::errc() || ptr != end) lexer.fail(token, "expected a number, found " + describe(token));
  if (!std::isfinite(value)) lexer.fail(token, "expected a finite number, found " + describe(token));
  return value;
}

// Names the geometry types of WKT so that they are refused as such rather
// than as unknown words.
bool is_wkt_geometry_type(const std::string& name) {
  static const std::array<const char*, 14> types = {
      "POINT",      "LINESTRING",  "MULTIPOINT",        "MULTILINESTRING", "MULTIPOLYGON",  "GEOMETRYCOLLECTION",
      "TRIANGLE",   "TIN",         "POLYHEDRALSURFACE", "CIRCULARSTRING",  "COMPOUNDCURVE", "CURVEPOLYGON",
      "MULTICURVE", "MULTISURFACE"};
  return std::find(types.begin(), types.end(), name) != types.end();
}

// Reads the geometry type: POLYGON, or with `multi` also MULTIPOLYGON.
// Returns whether it is MULTIPOLYGON.
bool read_polygon_keyword(Wkt_lexer& lexer, bool multi) {
  const Token token = lexer.next();
  const std::string name = upper_case(token.text);
  if (token.kind == Token::word && name == "POLYGON") return false;
  if (token.kind == Token::word && name == "MULTIPOLYGON" && multi) return true;
  if (token.kind == Token::word && name == "MULTIPOLYGON")
    lexer.fail(token,
               "MULTIPOLYGON is a shape of several parts, not one outline (shapes with holes and parts are "
               "read by read_wkt_shape, as polyblend check does)");
  if (token.kind == Token::word && is_wkt_geometry_type(name))
    lexer.fail(token, name + " is not supported, only POLYGON" + (multi ? " and MULTIPOLYGON" : ""));
  lexer.fail(token, "expected POLYGON" + std::string(multi ? " or MULTIPOLYGON" : "") + ", found " + describe(token));
}

void read_polygon_opening(Wkt_lexer& lexer, const char* type) {
  const Token token = lexer.next();
  if (token.kind == Token::open) return;
  const std::string word = upper_case(token.text);
  if (token.kind == Token::word && word == "EMPTY") lexer.fail(token, type + std::string(" EMPTY has no outline"));
  if (token.kind == Token::word && (word == "Z" || word == "M" || word == "ZM"))
    lexer.fail(token, type + (" " + word) + " is not supported, only x y coordinates");
  lexer.fail(token, "expected '(' after " + std::string(type) + ", found " + describe(token));
}

// The ring as written, closing point included, with the tokens that errors
// point at: the x of its last point and its ')'.
struct Ring {
  Polygon_2d points;
  Token last, closing;
};

Ring read_ring(Wkt_lexer& lexer) {
  const Token opening = lexer.next();
  if (opening.kind != Token::open) lexer.fail(opening, "expected '(' opening a ring, found " + describe(opening));
  Ring ring;
  for (;;) {
    ring.last = lexer.next();
    const double x = to_number(lexer, ring.last);
    const double y = to_number(lexer, lexer.next());
    ring.points.push_back({x, y});
    if (ring.points.size() > max_file_vertices + 1)  // the closing point aside
      lexer.fail(ring.last, "the ring has more than " + std::to_string(max_file_vertices) +
                                " vertices, the most polyblend reads of a shape");
    ring.closing = lexer.next();
    if (ring.closing.kind == Token::close) return ring;
    if (ring.closing.kind == Token::word)
      lexer.fail(ring.closing, "expected ',' or ')' after a point, found a third coordinate " + describe(ring.closing) +
                                   " (only x y is supported)");
    if (ring.closing.kind != Token::comma)
      lexer.fail(ring.closing, "expected ',' or ')' after a point, found " + describe(ring.closing));
  }
}

std::string format_point(const Point_2d& p) { return "(" + format_double(p.x) + " " + format_double(p.y) + ")"; }

// The outline: the ring without its closing point, which WKT requires.
Polygon_2d outline_of(const Wkt_lexer& lexer, Ring ring) {
  if (ring.points.front() != ring.points.back())
    lexer.fail(ring.last, "the ring is not closed: its last point " + format_point(ring.points.back()) +
                              " differs from its first " + format_point(ring.points.front()));
  if (ring.points.size() < 4)
    lexer.fail(ring.closing, "a ring needs at least 4 points (3 vertices and the closing point), this one has " +
                                 std::to_string(ring.points.size()));
  ring.points.pop_back();
  return std::move(ring.points);
}

void read_end(Wkt_lexer& lexer, const char* what) {
  const Token rest = lexer.next();
  if (rest.kind != Token::end) lexer.fail(rest, "unexpected " + describe(rest) + " after the " + what);
}

// The rings of one polygon after its '(': an outer ring, then its holes,
// through the ')' that closes the polygon.
void read_polygon_rings(Wkt_lexer& lexer, Shape_2d& shape, std::size_t& vertices) {
  const std::size_t part = shape.rings.size();
  for (;;) {
    Ring ring = read_ring(lexer);
    const Token closing = ring.closing;
    shape.rings.push_back(outline_of(lexer, std::move(ring)));
    shape.part_of.push_back(shape.rings.size() - 1 == part ? Shape_2d::outer : part);
    vertices += shape.rings.back().size();
    if (vertices > max_file_vertices)
      lexer.fail(closing, "the shape has more than " + std::to_string(max_file_vertices) +
                              " vertices in all, the most polyblend reads of a shape");
    const Token after = lexer.next();
    if (after.kind == Token::close) return;
    if (after.kind != Token::comma) lexer.fail(after, "expected ',' or ')' after a ring, found " + describe(after));
  }
}

}  // namespace

Polygon_2d read_wkt_polygon(std::istream& in, const std::string& source) {
  Wkt_lexer lexer(internal::read_text(in, source), source);
  read_polygon_keyword(lexer, false);
  read_polygon_opening(lexer, "POLYGON");
  Polygon_2d outline = outline_of(lexer, read_ring(lexer));
  const Token after = lexer.next();
  if (after.kind == Token::comma)
    lexer.fail(after,
               "the polygon has a second ring, a hole, so it is not one outline (shapes with holes and parts "
               "are read by read_wkt_shape, as polyblend check does)");
  if (after.kind != Token::close) lexer.fail(after, "expected ')' closing the polygon, found " + describe(after));
  read_end(lexer, "polygon");
  return outline;
}

Polygon_2d read_wkt_polygon(const std::string& path) {
  std::ifstream in = internal::open_for_reading(path);
  return read_wkt_polygon(in, path);
}

Shape_2d read_wkt_shape(std::istream& in, const std::string& source) {
  Wkt_lexer lexer(internal::read_text(in, source), source);
  const bool multi = read_polygon_keyword(lexer, true);
  const char* type = multi ? "MULTIPOLYGON" : "POLYGON";
  read_polygon_opening(lexer, type);
  Shape_2d shape;
  std::size_t vertices = 0;
  if (!multi) {
    read_polygon_rings(lexer, shape, vertices);
  } else {
    for (;;) {
      const Token opening = lexer.next();
      if (opening.kind != Token::open)
        lexer.fail(opening, "expected '(' opening a polygon of the MULTIPOLYGON, found " + describe(opening));
      read_polygon_rings(lexer, shape, vertices);
      const Token after = lexer.next();
      if (after.kind == Token::close) break;
      if (after.kind != Token::comma)
        lexer.fail(after, "expected ',' or ')' after a polygon of the MULTIPOLYGON, found " + describe(after));
    }
  }
  read_end(lexer, multi ? "multipolygon" : "polygon");
  return shape;
}

Shape_2d read_wkt_shape(const std::string& path) {
  std::ifstream in = internal::open_for_reading(path);
  return read_wkt_shape(in, path);
}

}  // namespace polyblend
