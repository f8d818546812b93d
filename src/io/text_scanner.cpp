#include "vakhum/io/text_scanner.h"

#include <charconv>
#include <cmath>
#include <cstdint>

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

std::string_view without_comment(std::string_view line) { return trim(line.substr(0, line.find('#'))); }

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

std::from_chars_result scan_double(const char* first, const char* last, double& value) {
  static constexpr double powers_of_ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;  // wraps past 19 digits, which then go to from_chars
  int digits = 0;
  for (; p != last && static_cast<unsigned>(*p - '0') < 10; ++p, ++digits) mantissa = 10 * mantissa + (*p - '0');
  int decimals = 0;
  if (p != last && *p == '.') {
    for (++p; p != last && static_cast<unsigned>(*p - '0') < 10; ++p, ++decimals) mantissa = 10 * mantissa + (*p - '0');
  }
  digits += decimals;
  int power = -decimals;  // value = mantissa x 10^power
  if (p != last && (*p == 'e' || *p == 'E')) {  // an exponent of at most 3 digits: "1.5e-07"
    const char* q = p + 1;
    const bool negative_exponent = q != last && *q == '-';
    if (q != last && (*q == '-' || *q == '+')) ++q;
    int exponent = 0, exponent_digits = 0;
    for (; q != last && static_cast<unsigned>(*q - '0') < 10 && exponent_digits < 4; ++q, ++exponent_digits) {
      exponent = 10 * exponent + (*q - '0');
    }
    if (exponent_digits == 0 || exponent_digits == 4) return std::from_chars(first, last, value, std::chars_format::general);
    power += negative_exponent ? -exponent : exponent;
    p = q;
  }
  if (digits == 0 || digits > 19 || mantissa > (std::uint64_t{1} << 53) || power < -22 || power > 22) {
    return std::from_chars(first, last, value, std::chars_format::general);
  }
  const double m = static_cast<double>(mantissa);  // exact, as 10^|power| is
  const double magnitude = power < 0 ? m / powers_of_ten[-power] : m * powers_of_ten[power];
  value = negative ? -magnitude : magnitude;
  return {p, std::errc()};
}

const char* scan_number(const char* first, const char* last, double& value) {
  if (first != last && *first == '+') ++first;
  if (first == last) return nullptr;
  const auto [end, error] = scan_double(first, last, value);
  return error == std::errc() && std::isfinite(value) ? end : nullptr;
}

bool parse_number(std::string_view token, double& value) {
  const char* last = token.data() + token.size();
  return scan_number(token.data(), last, value) == last;
}

bool parse_count(std::string_view token, std::size_t& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first == last) return false;
  const auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

}  // namespace vakhum
