#pragma once
// The parts of HTTP that every route shares, applied to a route's response
// before it is sent (RFC 9110): 
//   - If-None-Match against the strong ETag -> 304 Not Modified (§13.1.2);
//   - a single byte Range -> 206 Partial Content with Content-Range, an
//     unsatisfiable one -> 416 (§14); several ranges are answered with the
//     whole body (200), as §14.2 allows;
//   - gzip content coding for compressible bodies when the client accepts it
//     (§8.4), with Vary: Accept-Encoding;
//   - HEAD: the headers of GET, no body (§9.3.2).
// And the decoding of a request target (RFC 3986 §2.1): a path whose
// percent-encoding is broken, or that holds NUL, is refused (400).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "vakhum/server/http_exchange.h"

namespace vakhum::server {

/// The target "/a%20b?x=1&y=%2F" as path "/a b" and query {x: 1, y: /};
/// nullopt when it is not a valid origin-form target.
std::optional<Request> parse_target(std::string_view target);

/// Percent-decoding; nullopt for a broken escape or a NUL byte. `plus_is_space`
/// for query components (application/x-www-form-urlencoded).
std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space);

/// A byte range [first, last] of a body of `length` bytes.
struct ByteRange {
  std::uint64_t first = 0;
  std::uint64_t last = 0;
};
/// The one range of a Range header "bytes=a-b" / "bytes=a-" / "bytes=-n";
/// nullopt when the header is absent, not one byte range (then the whole body
/// is sent). Sets `unsatisfiable` when it is a byte range that lies outside
/// the body.
std::optional<ByteRange> parse_range(std::string_view header, std::uint64_t length, bool& unsatisfiable);

/// Whether an If-None-Match field value matches `etag` (weak comparison, as
/// §13.1.2 requires for If-None-Match; "*" matches any).
bool etag_matches(std::string_view if_none_match, std::string_view etag);

/// Applies conditional requests, ranges, gzip and HEAD to `response`.
void apply_http_semantics(const Request& request, Response& response);

}  // namespace vakhum::server
