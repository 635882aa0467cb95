#include <polyblend/base/limits.h>
#include <polyblend/io/cgal_polygon.h>
#include <polyblend/io/poly.h>
#include "io/read_text.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace polyblend {

namespace {

// The whitespace of C++ streams, which CGAL's operator>> skips.
bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// A number of the file and the line it is on.
struct Token {
  double value = 0;
  bool whole = false;  // an integer written without a fraction or exponent
  std::size_t line = 0;
};

double decimal(std::string_view text, const std::string& where) {
  double value = 0;
  const auto [end, ec] = internal::read_double(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range)
    throw File_error(where + "the number '" + std::string(text) + "' is out of the range of doubles");
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw File_error(where + "expected a number, found '" + std::string(text) + "'");
  return value;
}

Token parse_token(std::string_view text, std::size_t line, const std::string& source) {
  const std::string where = source + ":" + std::to_string(line) + ": ";
  Token token{0, text.find_first_not_of("+-0123456789") == std::string_view::npos, line};
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) {
    token.value = decimal(text, where);
    return token;
  }
  const double q = decimal(text.substr(slash + 1), where);
  if (q == 0) throw File_error(where + "the rational '" + std::string(text) + "' has a zero denominator");
  token.value = decimal(text.substr(0, slash), where) / q;
  token.whole = false;
  if (!std::isfinite(token.value))
    throw File_error(where + "the number '" + std::string(text) + "' is out of the range of doubles");
  return token;
}

std::vector<Token> tokens_of(const std::string& text, const std::string& source) {
  std::vector<Token> tokens;
  std::size_t line = 1;
  for (std::size_t at = 0; at < text.size();) {
    if (text[at] == '\0') throw File_error(source + ":" + std::to_string(line) + ": binary data (a NUL byte)");
    if (is_space(text[at])) {
      line += text[at++] == '\n';
      continue;
    }
    const std::size_t begin = at;
    while (at < text.size() && !is_space(text[at]) && text[at] != '\0') ++at;
    tokens.push_back(parse_token(std::string_view(text).substr(begin, at - begin), line, source));
  }
  return tokens;
}

// The count form from token `at`: polygons of a count and that many points,
// the outer one, then (optionally) a hole count and the holes. Returns why
// the tokens do not fit it, or "" with `out` filled.
class Count_form {
 public:
  Count_form(const std::vector<Token>& tokens, const std::string& source) : tokens_(tokens), source_(source) {}

  std::string read(std::size_t at, Cgal_polygon_2d& out) {
    at_ = at;
    std::string why = polygon(out.outer, "vertex count");
    if (!why.empty() || at_ == tokens_.size()) return why;
    std::optional<std::size_t> holes = count("hole count", why);
    if (!holes) return why;
    for (std::size_t h = 0; h < *holes; ++h)
      if (!(why = polygon(out.holes.emplace_back(), "vertex count of hole " + std::to_string(h))).empty()) return why;
    if (at_ != tokens_.size())
      return place(tokens_[at_]) + "numbers follow the last hole, where the polygon with holes ends";
    return "";
  }

 private:
  std::string place(const Token& t) const { return source_ + ":" + std::to_string(t.line) + ": "; }

  std::optional<std::size_t> count(const std::string& what, std::string& why) {
    if (at_ == tokens_.size()) {
      why = source_ + ": the file ends where the " + what + " should be";
      return std::nullopt;
    }
    const Token& t = tokens_[at_++];
    if (!t.whole || t.value < 0) {
      why = place(t) + "the " + what + " must be a whole number, found " + format_double(t.value);
      return std::nullopt;
    }
    if (t.value > static_cast<double>(max_file_vertices)) {
      why = place(t) + "a " + what + " above " + std::to_string(max_file_vertices) +
            ", the most vertices polyblend reads of a shape";
      return std::nullopt;
    }
    return static_cast<std::size_t>(t.value);
  }

  std::string polygon(Polygon_2d& out, const std::string& what) {
    std::string why;
    const std::size_t count_at = at_;
    const std::optional<std::size_t> n = count(what, why);
    if (!n) return why;
    if (*n < 3) return place(tokens_[count_at]) + "a " + what + " of " + std::to_string(*n) + ", below 3";
    if (tokens_.size() - at_ < 2 * *n)
      return place(tokens_[count_at]) + "the " + what + " " + std::to_string(*n) + " asks for " + std::to_string(*n) +
             " points, and " + std::to_string((tokens_.size() - at_) / 2) + " follow";
    for (std::size_t i = 0; i < *n; ++i, at_ += 2) out.push_back({tokens_[at_].value, tokens_[at_ + 1].value});
    return "";
  }

  const std::vector<Token>& tokens_;
  const std::string& source_;
  std::size_t at_ = 0;
};

}  // namespace

Cgal_polygon_2d read_cgal_polygon(std::istream& in, const std::string& source) {
  const std::vector<Token> tokens = tokens_of(internal::read_text(in, source), source);
  if (tokens.empty()) throw File_error(source + ": the file holds no numbers");
  Count_form form(tokens, source);
  Cgal_polygon_2d polygon;
  const std::string why = form.read(0, polygon);
  if (why.empty()) return polygon;
  // The first number of a test file is the answer the test expects.
  const bool flag = tokens[0].whole && (tokens[0].value == 0 || tokens[0].value == 1);
  if (flag && tokens.size() > 1 && form.read(1, polygon = {}).empty()) return polygon;
  // A bare list of points, when no count fits.
  if (tokens.size() % 2 == 0 && tokens.size() >= 6 && tokens.size() / 2 <= max_file_vertices) {
    polygon = {};
    for (std::size_t i = 0; i < tokens.size(); i += 2) polygon.outer.push_back({tokens[i].value, tokens[i + 1].value});
    return polygon;
  }
  throw File_error(why);
}

Cgal_polygon_2d read_cgal_polygon(const std::string& path) {
  std::ifstream in = internal::open_for_reading(path);
  return read_cgal_polygon(in, path);
}

}  // namespace polyblend
