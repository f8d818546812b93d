// The website's HTTP transport on Boost.Beast (see http_server.h).
// Boost.Beast's "advanced server" example shows the pattern followed here:
// an acceptor, one session per connection on its own strand, a
// request_parser per request with its limits, and buffer_body for bodies
// sent piece by piece (https://www.boost.org/doc/libs/1_74_0/libs/beast/).
#include "vakhum/server/http_server.h"

#include <algorithm>
#include <atomic>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "vakhum/io/ascii_case.h"
#include "vakhum/server/http_semantics.h"

namespace vakhum::server {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

const char* reason_of(unsigned status) {
  return http::obsolete_reason(static_cast<http::status>(status)).data();
}

struct Shared {
  const ServerOptions& options;
  const RequestHandler& handler;
  std::atomic<std::size_t> connections{0};
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket&& socket, Shared& shared) : stream_(std::move(socket)), shared_(shared) {
    ++shared_.connections;
  }
  ~Session() { --shared_.connections; }

  void start() {
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&Session::read, shared_from_this()));
  }

  // One more connection than allowed: 503, then close.
  void refuse() {
    respond_now(error_response(503, "too many connections; try again later"), false);
  }

 private:
  void read() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(shared_.options.limits.max_header_bytes));
    parser_->body_limit(0);
    stream_.expires_after(shared_.options.limits.request_timeout);
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&Session::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted ||
        ec == net::error::connection_reset || ec == net::error::eof) {
      return close();
    }
    if (ec == http::error::header_limit) {
      return respond_now(error_response(431, "request header fields larger than " +
                                                 std::to_string(shared_.options.limits.max_header_bytes) +
                                                 " bytes"),
                         false);
    }
    if (ec == http::error::body_limit) return respond_now(error_response(413, "a request body is not accepted"), false);
    if (ec) return respond_now(error_response(400, "malformed HTTP request: " + ec.message()), false);

    const auto& message = parser_->get();
    const bool keep_alive = message.keep_alive();
    const std::string_view method(message.method_string().data(), message.method_string().size());
    if (method != "GET" && method != "HEAD") {
      Response refused = error_response(405, "method not allowed: this server is read-only (GET and HEAD)");
      refused.headers.emplace_back("Allow", "GET, HEAD");
      return respond_now(std::move(refused), false);
    }
    const std::string_view target(message.target().data(), message.target().size());
    if (target.size() > shared_.options.limits.max_target_bytes) {
      return respond_now(error_response(414, "request target longer than " +
                                                 std::to_string(shared_.options.limits.max_target_bytes) + " bytes"),
                         false);
    }
    std::optional<Request> request = parse_target(target);
    if (!request) return respond_now(error_response(400, "malformed request target"), keep_alive);
    request->method = std::string(method);
    for (const auto& field : message) {
      request->headers[ascii_lower(std::string(field.name_string()))] = std::string(field.value());
    }
    Response response;
    try {
      response = shared_.handler(*request);
    } catch (const std::exception& e) {
      std::cerr << "vakhum serve: " << request->method << ' ' << target << ": " << e.what() << '\n';
      response = error_response(500, "internal error");
    }
    apply_http_semantics(*request, response);
    respond(std::move(response), keep_alive, request->method == "HEAD");
  }

  void respond_now(Response response, bool keep_alive) { respond(std::move(response), keep_alive, false); }

  void respond(Response response, bool keep_alive, bool head) {
    response_ = std::move(response);
    keep_alive_ = keep_alive;
    message_.emplace();
    auto& m = *message_;
    m.result(response_.status);
    m.reason(reason_of(response_.status));
    m.version(11);
    m.set(http::field::server, "vakhum");
    if (!response_.content_type.empty()) m.set(http::field::content_type, response_.content_type);
    for (const auto& [name, value] : response_.headers) m.insert(name, value);
    const bool no_body = response_.status == 304 || response_.status == 204;
    const std::uint64_t length = response_.stream ? response_.stream->length : response_.bytes().size();
    if (!no_body) m.content_length(length);
    m.keep_alive(keep_alive);
    serializer_.emplace(m);
    stream_.expires_after(shared_.options.limits.send_timeout);
    // A stream, or a large body, goes as the header and then pieces, each
    // write with its own send_timeout (a slow client may take long in all).
    if (!head && !no_body && (response_.stream || response_.bytes().size() > piece_bytes)) {
      m.body().data = nullptr;
      m.body().size = 0;
      m.body().more = true;
      remaining_ = response_.stream ? std::string_view() : response_.bytes();
      pending_ = next_piece();
      http::async_write_header(stream_, *serializer_,
                               beast::bind_front_handler(&Session::on_header, shared_from_this()));
      return;
    }
    // The header and the whole body in one write.
    const std::string_view bytes = head || no_body ? std::string_view() : response_.bytes();
    m.body().data = bytes.empty() ? nullptr : const_cast<char*>(bytes.data());
    m.body().size = bytes.size();
    m.body().more = false;
    http::async_write(stream_, *serializer_, beast::bind_front_handler(&Session::on_body, shared_from_this()));
  }

  static constexpr std::size_t piece_bytes = std::size_t{4} << 20;

  // The body's next piece: the stream's, or the next piece_bytes of the body.
  std::string_view next_piece() {
    if (response_.stream) return response_.stream->next();
    const std::string_view piece = remaining_.substr(0, piece_bytes);
    remaining_.remove_prefix(piece.size());
    return piece;
  }

  void on_header(beast::error_code ec, std::size_t) {
    if (ec) return close();
    write_body();
  }

  void write_body() {
    auto& body = message_->body();
    if (!body.more) return finish();
    if (pending_.empty()) {
      body.data = nullptr;
      body.size = 0;
      body.more = false;
    } else {
      body.data = const_cast<char*>(pending_.data());
      body.size = pending_.size();
      body.more = true;
    }
    stream_.expires_after(shared_.options.limits.send_timeout);
    http::async_write(stream_, *serializer_, beast::bind_front_handler(&Session::on_body, shared_from_this()));
  }

  void on_body(beast::error_code ec, std::size_t) {
    if (ec == http::error::need_buffer) {
      try {
        pending_ = next_piece();
      } catch (const std::exception& e) {  // a file changed while streamed: the length no longer holds
        std::cerr << "vakhum serve: " << e.what() << '\n';
        return close();
      }
      return write_body();
    }
    if (ec) return close();
    finish();
  }

  void finish() {
    serializer_.reset();
    message_.reset();
    response_ = {};
    if (!keep_alive_) return close();
    read();
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.close();
  }

  beast::tcp_stream stream_;
  Shared& shared_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::empty_body>> parser_;
  Response response_;
  std::optional<http::response<http::buffer_body>> message_;
  std::optional<http::response_serializer<http::buffer_body>> serializer_;
  std::string_view pending_;
  std::string_view remaining_;
  bool keep_alive_ = false;
};

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  Listener(net::io_context& io, tcp::endpoint endpoint, Shared& shared)
      : io_(io), acceptor_(net::make_strand(io)), shared_(shared) {
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(net::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen(net::socket_base::max_listen_connections);
  }
  std::uint16_t port() const { return acceptor_.local_endpoint().port(); }
  void accept() {
    acceptor_.async_accept(net::make_strand(io_), beast::bind_front_handler(&Listener::on_accept, shared_from_this()));
  }

 private:
  void on_accept(beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) {
      socket.set_option(tcp::no_delay(true), ec);
      auto session = std::make_shared<Session>(std::move(socket), shared_);
      if (shared_.connections > shared_.options.limits.max_connections) {
        session->refuse();
      } else {
        session->start();
      }
    }
    accept();
  }

  net::io_context& io_;
  tcp::acceptor acceptor_;
  Shared& shared_;
};

}  // namespace

void run_http_server(const ServerOptions& options, const RequestHandler& handler,
                     const std::function<void(std::uint16_t)>& on_listening) {
  const std::size_t threads =
      options.threads > 0 ? options.threads : std::max<std::size_t>(1, std::thread::hardware_concurrency());
  net::io_context io(static_cast<int>(threads));
  Shared shared{options, handler};
  beast::error_code ec;
  const auto address = net::ip::make_address(options.host, ec);
  if (ec) throw std::runtime_error("--host " + options.host + ": not an IP address");
  std::shared_ptr<Listener> listener;
  try {
    listener = std::make_shared<Listener>(io, tcp::endpoint(address, options.port), shared);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot listen on " + options.host + ":" + std::to_string(options.port) + ": " +
                             e.code().message());
  }
  on_listening(listener->port());
  listener->accept();
  net::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&io](beast::error_code, int) { io.stop(); });
  std::vector<std::thread> pool;
  for (std::size_t i = 1; i < threads; ++i) pool.emplace_back([&io] { io.run(); });
  io.run();
  for (auto& t : pool) t.join();
}

}  // namespace vakhum::server
