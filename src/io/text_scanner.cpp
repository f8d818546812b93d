#include "vakhum/io/text_scanner.h"

#include <charconv>
#include <cmath>

namespace vakhum {

bool LineScanner::next(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  const std::size_t begin = position_;
  std::size_t end = begin;
  while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
  line = text_.substr(begin, end - begin);
  if (end < text_.size()) {
    const bool carriage_return = text_[end] == '\r';
    ++end;
    if (carriage_return && end < text_.size() && text_[end] == '\n') ++end;  // CRLF
  }
  position_ = end;
  ++line_number_;
  return true;
}

static bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view text) {
  std::size_t b = 0, e = text.size();
  while (b < e && is_blank(text[b])) ++b;
  while (e > b && is_blank(text[e - 1])) --e;
  return text.substr(b, e - b);
}

std::size_t split_fields(std::string_view line, std::string_view* fields, std::size_t capacity) {
  std::size_t count = 0;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (true) {
    while (i < n && is_blank(line[i])) ++i;
    if (i == n) break;
    const std::size_t begin = i;
    while (i < n && !is_blank(line[i])) ++i;
    if (count < capacity) fields[count] = line.substr(begin, i - begin);
    ++count;
  }
  return count;
}

bool parse_number(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') ++first;
  if (first == last) return false;
  const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
  return error == std::errc() && end == last && std::isfinite(value);
}

bool parse_count(std::string_view token, std::size_t& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first == last) return false;
  const auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

}  // namespace vakhum
