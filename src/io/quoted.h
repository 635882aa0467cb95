/// \file
/// Input text quoted for an error message.
#ifndef POLYBLEND_INTERNAL_QUOTED_H
#define POLYBLEND_INTERNAL_QUOTED_H

#include <cctype>
#include <cstddef>
#include <cstdio>
#include <string>

namespace polyblend::internal {

/// `text` in single quotes, with bytes that would not print shown as \xNN and
/// anything beyond the first 40 bytes cut to "...", so that a message about
/// binary or runaway input stays one short, readable line.
inline std::string quoted(const std::string& text) {
  constexpr std::size_t shown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (std::isprint(c)) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out + (text.size() > shown ? "...'" : "'");
}

}  // namespace polyblend::internal

#endif
