#pragma once
// One HTTP exchange of the repository website (guide chapter I), as plain
// data: the request as the router sees it, and the response a route gives
// back. The transport (server/http_server.h) turns them into bytes; HTTP's
// rules that do not depend on a route (conditional requests, ranges, gzip,
// HEAD) are applied by server/http_semantics.h. RFC 9110 (HTTP semantics).
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vakhum::server {

struct Request {
  std::string method;                         ///< GET or HEAD (others are refused before routing)
  std::string path;                           ///< percent-decoded, without the query: "/api/entries/12"
  std::map<std::string, std::string> query;   ///< decoded; a repeated key keeps its last value
  /// Header fields, names in lower case ("if-none-match", "range", "accept-encoding").
  std::map<std::string, std::string> headers;

  std::string header(const std::string& lower_name) const;
  /// The query parameter, or nullopt when absent.
  std::optional<std::string> parameter(const std::string& name) const;
};

/// A body produced piece by piece (a subset download), of a length known in
/// advance; `next` returns the following piece, empty at the end. Pieces stay
/// valid until the next call.
struct BodyStream {
  std::uint64_t length = 0;
  std::function<std::string_view()> next;
};

struct Response {
  unsigned status = 200;
  std::string content_type;
  /// Further header fields (Content-Disposition, Cache-Control, ...).
  std::vector<std::pair<std::string, std::string>> headers;
  /// The body is `body`, or the bytes `view` kept alive by `owner` (a mapped
  /// file, a cached preview), or `stream`.
  std::string body;
  std::shared_ptr<const void> owner;
  std::string_view view;
  std::shared_ptr<BodyStream> stream;
  /// A strong entity tag, without quotes (the entry's sha256): enables
  /// If-None-Match and Range (server/http_semantics.h).
  std::string etag;
  /// Whether the body may be sent gzip-compressed to a client that accepts it.
  bool compressible = false;

  /// The bytes of a body held in `body` or `view` (not a stream).
  std::string_view bytes() const { return owner ? view : std::string_view(body); }
};

/// A JSON or text error response: {"error": message}.
Response error_response(unsigned status, const std::string& message);

}  // namespace vakhum::server
