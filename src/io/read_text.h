/// \file
/// Opening files for reading, and reading a whole stream within the cap on
/// text input.
#ifndef POLYBLEND_INTERNAL_READ_TEXT_H
#define POLYBLEND_INTERNAL_READ_TEXT_H

#include <charconv>
#include <fstream>
#include <string>

namespace polyblend::internal {

/// The whole of `in`. Throws File_error naming `source` when it holds more
/// than max_text_bytes, having read no more than that.
std::string read_text(std::istream& in, const std::string& source);

/// The file `path` opened for reading (in binary: the readers count bytes).
/// Throws File_error naming it when it cannot be opened or is not a regular
/// file (a folder, a pipe, a device, a socket), which it refuses before
/// opening.
std::ifstream open_for_reading(const std::string& path);

/// std::from_chars on a decimal number that may also start with one '+'
/// (which from_chars refuses), but not with "+-" or "++".
inline std::from_chars_result read_double(const char* begin, const char* end, double& value) {
  if (end - begin > 1 && begin[0] == '+' && begin[1] != '-' && begin[1] != '+') ++begin;
  return std::from_chars(begin, end, value);
}

}  // namespace polyblend::internal

#endif
