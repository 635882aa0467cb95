/// \file
/// Reading a whole stream within the cap on text input.
#ifndef POLYBLEND_INTERNAL_READ_TEXT_H
#define POLYBLEND_INTERNAL_READ_TEXT_H

#include <iosfwd>
#include <string>

namespace polyblend::internal {

/// The whole of `in`. Throws File_error naming `source` when it holds more
/// than max_text_bytes, having read no more than that.
std::string read_text(std::istream& in, const std::string& source);

}  // namespace polyblend::internal

#endif
