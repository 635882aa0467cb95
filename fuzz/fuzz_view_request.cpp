// The view server's request handling on arbitrary bytes, as they would
// arrive on a connection (answer_request_bytes: the server's parser, limits
// and handlers, without a socket), on the session of a small spec. Every
// answer must be an HTTP answer of a status the server gives on purpose: a
// 500 means a handler threw what it did not expect, and is a bug, as is
// any crash.
#include "fuzz_input.h"

#include "view_server.h"

#include <polyblend/morph.h>

#include <string>

void polyblend_fuzz::view_request(const std::uint8_t* data, std::size_t size) {
  static polyblend::Spec_morph session(POLYBLEND_FUZZ_SPEC_DIR "/dog-to-duck-via-turkey.json");
  const std::string answers =
      polyblend::cli::answer_request_bytes(session, 8000, std::string(reinterpret_cast<const char*>(data), size));
  // The answers one after the other: a status line, headers, a body of
  // Content-Length bytes (which may quote the request, "HTTP/1.1 500" too).
  for (std::size_t at = 0; at < answers.size();) {
    if (answers.compare(at, 7, "HTTP/1.") != 0) violated("an answer is not HTTP");
    if (answers.compare(at + 9, 3, "500") == 0) violated("a request got 500: " + answers.substr(at, 300));
    const std::size_t head_end = answers.find("\r\n\r\n", at);
    const std::size_t length_at = answers.find("Content-Length: ", at);
    if (head_end == std::string::npos || length_at == std::string::npos || length_at > head_end)
      violated("an answer has no Content-Length");
    at = head_end + 4 + std::stoul(answers.substr(length_at + 16, 20));
  }
}

POLYBLEND_FUZZ_TARGET(view_request)
