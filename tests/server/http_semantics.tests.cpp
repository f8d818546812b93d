// HTTP rules of the website against the examples of RFC 9110 and RFC 3986.
#include "vakhum/server/http_semantics.h"

#include <gtest/gtest.h>

#include "vakhum/io/gzip.h"

namespace vakhum::server {
namespace {

Request get(const std::string& target, std::map<std::string, std::string> headers = {}) {
  auto request = parse_target(target);
  EXPECT_TRUE(request.has_value()) << target;
  request->method = "GET";
  request->headers = std::move(headers);
  return *request;
}

Response body_of(const std::string& bytes, const std::string& etag = "abc") {
  Response response;
  response.content_type = "text/plain";
  response.body = bytes;
  response.etag = etag;
  return response;
}

std::string header(const Response& r, const std::string& name) {
  for (const auto& [n, v] : r.headers) {
    if (n == name) return v;
  }
  return {};
}

TEST(ParseTarget, decodes_the_path_and_the_query_as_rfc3986_says) {
  const auto r = parse_target("/api/entries?subject=subj006&q=femu%2A+bone&empty=&flag");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->path, "/api/entries");
  EXPECT_EQ(r->query.at("subject"), "subj006");
  EXPECT_EQ(r->query.at("q"), "femu* bone");
  EXPECT_EQ(r->query.at("empty"), "");
  EXPECT_EQ(r->query.at("flag"), "");
  EXPECT_EQ(parse_target("/a%20b/%7Euser")->path, "/a b/~user");
  EXPECT_EQ(parse_target("/x+y")->path, "/x+y");  // '+' is a space only in a query
}

TEST(ParseTarget, refuses_broken_escapes_nul_and_targets_not_in_origin_form) {
  EXPECT_FALSE(parse_target("/a%2"));
  EXPECT_FALSE(parse_target("/a%zz"));
  EXPECT_FALSE(parse_target("/a%00b"));
  EXPECT_FALSE(parse_target("/a?x=%00"));
  EXPECT_FALSE(parse_target("http://example.com/"));  // absolute-form: not to an origin server
  EXPECT_FALSE(parse_target("*"));
  EXPECT_FALSE(parse_target(""));
}

TEST(ParseTarget, decodes_once_so_a_double_encoded_dot_stays_a_literal_percent) {
  EXPECT_EQ(parse_target("/static/%252e%252e%252fCMakeLists.txt")->path, "/static/%2e%2e%2fCMakeLists.txt");
  EXPECT_EQ(parse_target("/static/%2e%2e%2fx")->path, "/static/../x");
}

TEST(ParseRange, gives_the_byte_ranges_of_rfc9110_section_14_1_2) {
  // RFC 9110 §14.1.2, on a 10000-byte representation.
  bool unsatisfiable = false;
  auto r = parse_range("bytes=0-499", 10000, unsatisfiable);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->first, 0u);
  EXPECT_EQ(r->last, 499u);
  r = parse_range("bytes=500-999", 10000, unsatisfiable);
  EXPECT_EQ(r->first, 500u);
  EXPECT_EQ(r->last, 999u);
  r = parse_range("bytes=-500", 10000, unsatisfiable);  // the final 500 bytes
  EXPECT_EQ(r->first, 9500u);
  EXPECT_EQ(r->last, 9999u);
  r = parse_range("bytes=9500-", 10000, unsatisfiable);
  EXPECT_EQ(r->first, 9500u);
  EXPECT_EQ(r->last, 9999u);
  r = parse_range("bytes=9500-20000", 10000, unsatisfiable);  // a last byte past the end is the end
  EXPECT_EQ(r->last, 9999u);
  r = parse_range("bytes=-20000", 10000, unsatisfiable);  // a suffix longer than the body: all of it
  EXPECT_EQ(r->first, 0u);
  EXPECT_FALSE(unsatisfiable);
}

TEST(ParseRange, sends_the_whole_body_for_several_ranges_and_invalid_ones) {
  bool unsatisfiable = false;
  EXPECT_FALSE(parse_range("bytes=0-1,5-6", 100, unsatisfiable));
  EXPECT_FALSE(parse_range("bytes=5-1", 100, unsatisfiable));
  EXPECT_FALSE(parse_range("items=0-1", 100, unsatisfiable));
  EXPECT_FALSE(parse_range("bytes=a-b", 100, unsatisfiable));
  EXPECT_FALSE(parse_range("bytes=99999999999999999999-", 100, unsatisfiable));
  EXPECT_FALSE(unsatisfiable);
}

TEST(ParseRange, marks_a_range_past_the_end_unsatisfiable) {
  bool unsatisfiable = false;
  EXPECT_FALSE(parse_range("bytes=100-", 100, unsatisfiable));
  EXPECT_TRUE(unsatisfiable);
  EXPECT_FALSE(parse_range("bytes=-0", 100, unsatisfiable));
  EXPECT_TRUE(unsatisfiable);
}

TEST(EtagMatches, compares_weakly_as_if_none_match_requires) {
  EXPECT_TRUE(etag_matches("\"abc\"", "abc"));
  EXPECT_TRUE(etag_matches("W/\"abc\"", "abc"));
  EXPECT_TRUE(etag_matches("\"x\", \"abc\"", "abc"));
  EXPECT_TRUE(etag_matches("*", "abc"));
  EXPECT_FALSE(etag_matches("\"abcd\"", "abc"));
  EXPECT_FALSE(etag_matches("abc", "abc"));  // unquoted: not an entity tag
}

TEST(ApplyHttpSemantics, answers_304_to_a_matching_if_none_match) {
  Response r = body_of("hello");
  apply_http_semantics(get("/f", {{"if-none-match", "\"abc\""}}), r);
  EXPECT_EQ(r.status, 304u);
  EXPECT_TRUE(r.bytes().empty());
  EXPECT_EQ(header(r, "ETag"), "\"abc\"");
  Response other = body_of("hello");
  apply_http_semantics(get("/f", {{"if-none-match", "\"old\""}}), other);
  EXPECT_EQ(other.status, 200u);
  EXPECT_EQ(other.bytes(), "hello");
}

TEST(ApplyHttpSemantics, answers_206_with_content_range_for_one_byte_range) {
  Response r = body_of("0123456789");
  apply_http_semantics(get("/f", {{"range", "bytes=2-4"}}), r);
  EXPECT_EQ(r.status, 206u);
  EXPECT_EQ(r.bytes(), "234");
  EXPECT_EQ(header(r, "Content-Range"), "bytes 2-4/10");
  // If-Range with another tag: the whole body (RFC 9110 §13.1.5).
  Response changed = body_of("0123456789");
  apply_http_semantics(get("/f", {{"range", "bytes=2-4"}, {"if-range", "\"old\""}}), changed);
  EXPECT_EQ(changed.status, 200u);
  EXPECT_EQ(changed.bytes().size(), 10u);
}

TEST(ApplyHttpSemantics, answers_416_with_the_length_for_a_range_past_the_end) {
  Response r = body_of("0123456789");
  apply_http_semantics(get("/f", {{"range", "bytes=10-"}}), r);
  EXPECT_EQ(r.status, 416u);
  EXPECT_EQ(header(r, "Content-Range"), "bytes */10");
}

TEST(ApplyHttpSemantics, gzips_compressible_bodies_for_clients_that_accept_it) {
  const std::string text(4000, 'a');
  Response r = body_of(text);
  r.compressible = true;
  apply_http_semantics(get("/f", {{"accept-encoding", "br, gzip;q=0.8"}}), r);
  EXPECT_EQ(header(r, "Content-Encoding"), "gzip");
  EXPECT_EQ(header(r, "Vary"), "Accept-Encoding");
  EXPECT_EQ(gzip_decompress(r.bytes(), 1 << 20, "body"), text);
  EXPECT_NE(header(r, "ETag"), "\"abc\"");  // another representation, another strong tag

  Response refused = body_of(text);
  refused.compressible = true;
  apply_http_semantics(get("/f", {{"accept-encoding", "gzip;q=0"}}), refused);
  EXPECT_EQ(header(refused, "Content-Encoding"), "");
  EXPECT_EQ(refused.bytes(), text);
}

}  // namespace
}  // namespace vakhum::server
