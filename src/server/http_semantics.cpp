// HTTP rules shared by every route (see http_semantics.h).
#include "vakhum/server/http_semantics.h"

#include <algorithm>
#include <charconv>

#include <nlohmann/json.hpp>

#include "vakhum/io/gzip.h"
#include "vakhum/io/text_scanner.h"

namespace vakhum::server {

std::string Request::header(const std::string& lower_name) const {
  const auto it = headers.find(lower_name);
  return it == headers.end() ? std::string() : it->second;
}

std::optional<std::string> Request::parameter(const std::string& name) const {
  const auto it = query.find(name);
  if (it == query.end()) return std::nullopt;
  return it->second;
}

Response error_response(unsigned status, const std::string& message) {
  Response response;
  response.status = status;
  response.content_type = "application/json";
  response.body = nlohmann::json{{"error", message}}.dump() + "\n";
  response.headers.emplace_back("Cache-Control", "no-store");
  return response;
}

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::optional<std::uint64_t> parse_byte_count(std::string_view text) {
  if (text.empty() || text.size() > 19) return std::nullopt;
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

bool accepts_gzip(std::string_view accept_encoding) {
  // "gzip", "gzip;q=0.5", "deflate, gzip"; "gzip;q=0" refuses it.
  std::size_t start = 0;
  while (start <= accept_encoding.size()) {
    const std::size_t comma = std::min(accept_encoding.find(',', start), accept_encoding.size());
    std::string_view item = trim(accept_encoding.substr(start, comma - start));
    const std::size_t semicolon = item.find(';');
    const std::string_view coding = trim(item.substr(0, semicolon));
    if (coding == "gzip" || coding == "x-gzip") {
      if (semicolon == std::string_view::npos) return true;
      const std::string_view q = trim(item.substr(semicolon + 1));
      return !(q == "q=0" || q == "q=0.0" || q == "q=0.00" || q == "q=0.000");
    }
    start = comma + 1;
  }
  return false;
}

}  // namespace

std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space) {
  std::string decoded;
  decoded.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '%') {
      if (i + 2 >= text.size()) return std::nullopt;
      const int high = hex_value(text[i + 1]);
      const int low = hex_value(text[i + 2]);
      if (high < 0 || low < 0) return std::nullopt;
      c = static_cast<char>(high * 16 + low);
      i += 2;
    } else if (c == '+' && plus_is_space) {
      c = ' ';
    }
    if (c == '\0') return std::nullopt;
    decoded.push_back(c);
  }
  return decoded;
}

std::optional<Request> parse_target(std::string_view target) {
  if (target.empty() || target.front() != '/') return std::nullopt;  // origin-form only (RFC 9112 §3.2.1)
  const std::size_t question = target.find('?');
  Request request;
  auto path = percent_decode(target.substr(0, question), false);
  if (!path) return std::nullopt;
  request.path = std::move(*path);
  if (question == std::string_view::npos) return request;
  std::string_view query = target.substr(question + 1);
  const std::size_t hash = query.find('#');
  if (hash != std::string_view::npos) query = query.substr(0, hash);
  std::size_t start = 0;
  while (start < query.size()) {
    const std::size_t amp = std::min(query.find('&', start), query.size());
    const std::string_view pair = query.substr(start, amp - start);
    start = amp + 1;
    if (pair.empty()) continue;
    const std::size_t equals = pair.find('=');
    auto key = percent_decode(pair.substr(0, equals), true);
    auto value = percent_decode(equals == std::string_view::npos ? std::string_view() : pair.substr(equals + 1), true);
    if (!key || !value) return std::nullopt;
    request.query[*key] = std::move(*value);
  }
  return request;
}

std::optional<ByteRange> parse_range(std::string_view header, std::uint64_t length, bool& unsatisfiable) {
  unsatisfiable = false;
  header = trim(header);
  if (!header.starts_with("bytes=")) return std::nullopt;
  const std::string_view spec = trim(header.substr(6));
  if (spec.find(',') != std::string_view::npos) return std::nullopt;  // several ranges: the whole body
  const std::size_t dash = spec.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const std::string_view a = trim(spec.substr(0, dash));
  const std::string_view b = trim(spec.substr(dash + 1));
  ByteRange range;
  if (a.empty()) {  // suffix range: the last n bytes
    const auto n = parse_byte_count(b);
    if (!n) return std::nullopt;
    if (*n == 0 || length == 0) {
      unsatisfiable = true;
      return std::nullopt;
    }
    range.first = length - std::min(*n, length);
    range.last = length - 1;
    return range;
  }
  const auto first = parse_byte_count(a);
  if (!first) return std::nullopt;
  std::uint64_t last = length == 0 ? 0 : length - 1;
  if (!b.empty()) {
    const auto parsed = parse_byte_count(b);
    if (!parsed || *parsed < *first) return std::nullopt;  // invalid: ignored (§14.2)
    last = std::min(*parsed, last);
  }
  if (*first >= length) {
    unsatisfiable = true;
    return std::nullopt;
  }
  range.first = *first;
  range.last = last;
  return range;
}

bool etag_matches(std::string_view if_none_match, std::string_view etag) {
  if (trim(if_none_match) == "*") return true;
  std::size_t start = 0;
  while (start < if_none_match.size()) {
    const std::size_t comma = std::min(if_none_match.find(',', start), if_none_match.size());
    std::string_view tag = trim(if_none_match.substr(start, comma - start));
    start = comma + 1;
    if (tag.starts_with("W/")) tag.remove_prefix(2);
    if (tag.size() >= 2 && tag.front() == '"' && tag.back() == '"' && tag.substr(1, tag.size() - 2) == etag) {
      return true;
    }
  }
  return false;
}

void apply_http_semantics(const Request& request, Response& response) {
  const bool head = request.method == "HEAD";
  if (!response.etag.empty() && response.status == 200) {
    response.headers.emplace_back("ETag", "\"" + response.etag + "\"");
    const std::string if_none_match = request.header("if-none-match");
    if (!if_none_match.empty() &&
        (etag_matches(if_none_match, response.etag) || etag_matches(if_none_match, response.etag + "-gzip"))) {
      response.status = 304;
      response.body.clear();
      response.owner.reset();
      response.view = {};
      response.stream.reset();
      return;
    }
    if (!response.stream) {
      response.headers.emplace_back("Accept-Ranges", "bytes");
      const std::string range_header = request.header("range");
      const std::string if_range = request.header("if-range");
      const bool range_applies = !range_header.empty() && (if_range.empty() || etag_matches(if_range, response.etag));
      if (range_applies) {
        const std::string_view bytes = response.bytes();
        bool unsatisfiable = false;
        const auto range = parse_range(range_header, bytes.size(), unsatisfiable);
        if (unsatisfiable) {
          Response refused = error_response(416, "range not satisfiable: the body has " +
                                                     std::to_string(bytes.size()) + " bytes");
          refused.headers.emplace_back("Content-Range", "bytes */" + std::to_string(bytes.size()));
          response = std::move(refused);
          if (head) response.body.clear();
          return;
        }
        if (range) {
          response.status = 206;
          response.headers.emplace_back("Content-Range", "bytes " + std::to_string(range->first) + "-" +
                                                             std::to_string(range->last) + "/" +
                                                             std::to_string(bytes.size()));
          const std::string_view part = bytes.substr(range->first, range->last - range->first + 1);
          if (response.owner) {
            response.view = part;
          } else {
            response.body = std::string(part);
          }
          response.compressible = false;  // a range is of the identity coding
        }
      }
    }
  }
  if (response.compressible && !response.stream) {
    response.headers.emplace_back("Vary", "Accept-Encoding");
    const std::string_view bytes = response.bytes();
    if (bytes.size() >= 256 && accepts_gzip(request.header("accept-encoding"))) {
      response.body = gzip_compress(bytes, 1);
      response.owner.reset();
      response.view = {};
      response.headers.emplace_back("Content-Encoding", "gzip");
      if (!response.etag.empty()) {
        // A strong ETag names one representation: the gzip coding has its own.
        for (auto& [name, value] : response.headers) {
          if (name == "ETag") value = "\"" + response.etag + "-gzip\"";
        }
      }
    }
  }
}

}  // namespace vakhum::server
