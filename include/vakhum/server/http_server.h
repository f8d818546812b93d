#pragma once
// The transport of the repository website: HTTP/1.1 over TCP with
// Boost.Beast (asynchronous, one strand per connection, `threads` threads
// running the I/O and the routes). Read-only: GET and HEAD; any other
// method is answered 405. The limits below keep a public server up under
// bad or hostile clients; each is documented in docs/api.md and tested
// (tests/cli/serve_cli_tests.sh):
//   - the request line and header fields together at most max_header_bytes
//     (else 431 and the connection closed), a target of at most
//     max_target_bytes (414), no request body (413);
//   - a whole request head must arrive within request_timeout of its first
//     byte being awaited: a slow-loris client is disconnected (408 is not
//     sent: the client is not reading);
//   - an idle keep-alive connection is closed after request_timeout too;
//   - each write of a response must progress within send_timeout;
//   - at most max_connections connections at once: one more is answered
//     503 and closed.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "vakhum/server/http_exchange.h"

namespace vakhum::server {

struct ServerLimits {
  std::size_t max_header_bytes = 16 * 1024;
  std::size_t max_target_bytes = 4 * 1024;
  std::chrono::milliseconds request_timeout{10'000};
  std::chrono::milliseconds send_timeout{30'000};
  std::size_t max_connections = 2048;
};

struct ServerOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;  ///< 0: any free port (the bound one is passed to on_listening)
  std::size_t threads = 0;    ///< 0: all cores
  ServerLimits limits;
};

/// Routes one decoded request (method GET or HEAD) to its response; the
/// transport applies http_semantics.h afterwards. An exception becomes 500.
using RequestHandler = std::function<Response(const Request&)>;

/// Serves until SIGINT or SIGTERM. Calls `on_listening(port)` once the socket
/// is bound. Throws std::runtime_error when the address cannot be bound.
void run_http_server(const ServerOptions& options, const RequestHandler& handler,
                     const std::function<void(std::uint16_t)>& on_listening);

}  // namespace vakhum::server
