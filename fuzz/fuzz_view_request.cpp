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
  for (std::size_t at = answers.find("HTTP/"); at != std::string::npos; at = answers.find("HTTP/", at + 1))
    if (answers.compare(at, 12, "HTTP/1.1 500") == 0 || answers.compare(at, 12, "HTTP/1.0 500") == 0)
      violated("a request got 500: " + answers.substr(at, 200));
  if (!answers.empty() && answers.rfind("HTTP/1.", 0) != 0) violated("an answer is not HTTP");
}

POLYBLEND_FUZZ_TARGET(view_request)
