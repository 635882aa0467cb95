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

/// Serves the page and the API on 127.0.0.1, blending `session` natively on
/// every request. Requests are served one at a time on the session (a
/// Blender has one set of buffers); the server refuses peers that are not
/// loopback and requests for another host (403), malformed or out-of-range
/// settings (400 with a message) and bodies over `view_request_limit` (413),
/// and serves only the page's own files.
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
