// The server of `polyblend view`: the page and a JSON API that blends a
// spec session on every request (doc/view.md).
#ifndef POLYBLEND_CLI_VIEW_SERVER_H
#define POLYBLEND_CLI_VIEW_SERVER_H

#include "session.h"

#include <cstddef>
#include <memory>
#include <string>

namespace polyblend::cli {

/// The largest request body the server reads; longer ones get 413.
constexpr std::size_t view_request_limit = 64 * 1024;

/// Whether a peer address is on this machine (127.0.0.0/8 or ::1, also as
/// IPv4-mapped IPv6).
bool is_loopback_address(const std::string& address);

/// The most bytes of the request line and headers of one request; more get 431.
constexpr std::size_t view_header_limit = 16 * 1024;

/// Serves the page and the API on 127.0.0.1, blending `session` natively on
/// every request. Requests are served one at a time on the session (a
/// Blender has one set of buffers); the server refuses peers that are not
/// loopback and requests for another host (403), malformed or out-of-range
/// settings (400 with a message), bodies over `view_request_limit` in any
/// encoding (413), headers over `view_header_limit` (431), and requests
/// that take more than 5 s to arrive (the connection is closed; so is a
/// kept-alive one idle for 5 s), and serves only the page's own files.
/// Reads are asynchronous: idle and slow connections hold no thread.
/// Testing hook: the answers, as bytes on the wire, that the server gives a
/// connection from `peer` on which `bytes` arrive, for a server on `port`:
/// every complete request in turn, with the same parser, limits and
/// handlers as on a socket, and nothing for an incomplete one at the end.
std::string answer_request_bytes(Spec_morph& session, int port, const std::string& bytes,
                                 const std::string& peer = "127.0.0.1");

class View_server {
 public:
  /// Binds 127.0.0.1:`port`, or a free port for 0. Throws
  /// std::runtime_error when the port cannot be bound.
  View_server(Spec_morph& session, int port = 0);
  ~View_server();
  View_server(const View_server&) = delete;
  View_server& operator=(const View_server&) = delete;

  /// The bound port.
  int port() const noexcept { return port_; }
  /// "http://127.0.0.1:PORT/".
  std::string url() const;
  /// Serves until `stop` is called (from another thread).
  void run();
  /// Makes `run` return.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace polyblend::cli

#endif
