#include <polyblend/base/limits.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/text_file.h>
#include "io/quoted.h"
#include "io/read_text.h"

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

// One coordinate of vertex i; the refusals say which rule the token breaks.
double parse_coordinate(const Token_reader& reader, const std::string& token, std::size_t i) {
  const char* end = token.data() + token.size();
  double value = 0;
  const auto [ptr, ec] = internal::read_double(token.data(), end, value);
  if (ec == std::errc::result_out_of_range)
    reader.fail("vertex " + std::to_string(i) + ": the number " + internal::quoted(token) +
                " is out of the range of doubles");
  if (ec != std::errc() || ptr != end)
    reader.fail("expected a number for vertex " + std::to_string(i) + ", found " + internal::quoted(token));
  if (!std::isfinite(value))
    reader.fail("vertex " + std::to_string(i) + " has a non-finite coordinate " + internal::quoted(token));
  return value;
}

std::size_t parse_count(Token_reader& reader) {
  std::string token;
  if (!reader.next(token)) reader.fail(reader.line() + 1, "expected the vertex count, found an empty file");
  if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos)
    reader.fail("expected the vertex count (a non-negative integer), found " + internal::quoted(token));
  unsigned long long count = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), count);
  if (ec != std::errc() || ptr != token.data() + token.size())
    reader.fail("vertex count " + internal::quoted(token) + " is too large");
  // Refused here, before anything is allocated for the vertices.
  if (count > max_file_vertices)
    reader.fail("the file declares " + token + " vertices, more than the " + std::to_string(max_file_vertices) +
                " that polyblend reads of a shape");
  return static_cast<std::size_t>(count);
}

}  // namespace

Polygon_2d read_poly(std::istream& in, const std::string& source) {
  // The whole text within the cap first: a line has no length limit.
  std::istringstream text(internal::read_text(in, source));
  Token_reader reader(text, source);
  const std::size_t count = parse_count(reader);
  Polygon_2d polygon;
  polygon.reserve(std::min<std::size_t>(count, 1 << 16));  // a short file with a large count allocates little
  std::string token;
  for (std::size_t i = 0; i < count; ++i) {
    double xy[2];
    for (double& c : xy) {
      if (!reader.next(token))
        reader.fail(reader.line() + 1,
                    "the file declares " + std::to_string(count) + " vertices but ends after " + std::to_string(i));
      c = parse_coordinate(reader, token, i);
    }
    polygon.push_back({xy[0], xy[1]});
  }
  if (reader.next(token))
    reader.fail("unexpected data " + internal::quoted(token) + " after the " + std::to_string(count) +
                " declared vertices");
  return polygon;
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

void write_poly(std::ostream& out, const Polygon_2d& polygon) {
  out << polygon.size() << '\n';
  for (const Point_2d& p : polygon) out << format_double(p.x) << ' ' << format_double(p.y) << '\n';
}

void write_poly(const std::string& path, const Polygon_2d& polygon) {
  std::ostringstream text;
  write_poly(text, polygon);
  write_text_file(path, text.str());
}

}  // namespace polyblend
