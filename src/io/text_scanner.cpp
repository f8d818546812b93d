#include "vakhum/io/text_scanner.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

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

namespace {

// Eight characters as one little-endian word, the first in the low byte.
std::uint64_t load_eight(const char* p) {
  std::uint64_t word;
  std::memcpy(&word, p, 8);
  if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
  return word;
}

// The number the eight digits spell: pairs, then fours, then the eight
// combined by multiplication (the SWAR method of Lemire's fast_float).
std::uint32_t value_of_eight_digits(std::uint64_t word) {
  word -= 0x3030303030303030u;
  word = word * 10 + (word >> 8);  // byte 2k: the two-digit number of digits 2k, 2k + 1
  const std::uint64_t mask = 0x000000FF000000FFu;
  const std::uint64_t mul1 = 100 + (1000000ull << 32), mul2 = 1 + (10000ull << 32);
  return static_cast<std::uint32_t>(((word & mask) * mul1 + ((word >> 16) & mask) * mul2) >> 32);
}

// How many of the eight characters, from the first, are digits (0 to 8):
// a byte is a digit when byte ^ '0' is below 10, which adding 0x76 to its
// low 7 bits shows in bit 7 (no carry leaves a byte), as does a byte of
// 0x80 or more.
int leading_digits(std::uint64_t word) {
  const std::uint64_t x = word ^ 0x3030303030303030u;
  const std::uint64_t not_digit = (((x & 0x7F7F7F7F7F7F7F7Fu) + 0x7676767676767676u) | x) & 0x8080808080808080u;
  return not_digit == 0 ? 8 : std::countr_zero(not_digit) / 8;
}

// 17 to 19 digits (2^53 < m < 10^19, most doubles printed in full): m and
// 10^|power| (|power| <= 22) are exact in the x87 80-bit long double (a
// 64-bit significand), whose product or quotient is rounded once to 64
// bits; rounding that to the 53 bits of a double gives the correctly
// rounded value unless it lies exactly halfway between two doubles, the
// one case where the two roundings can differ from one. Then, or where
// long double is not that format, false: from_chars.
bool long_mantissa(std::uint64_t mantissa, int power, double& magnitude) {
  if constexpr (std::numeric_limits<long double>::digits == 64) {
    static constexpr long double powers[] = {1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,
                                             1e8L,  1e9L,  1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L,
                                             1e16L, 1e17L, 1e18L, 1e19L, 1e20L, 1e21L, 1e22L};
    const auto m = static_cast<long double>(mantissa);
    const long double q = power < 0 ? m / powers[-power] : m * powers[power];
    magnitude = static_cast<double>(q);
    // Halfway: q is off the nearest double d by half its spacing, so d + 2 (q - d) is the
    // other neighbour, a double too; for any other q that sum falls between doubles.
    const long double off = q - static_cast<long double>(magnitude);  // exact
    const long double other = static_cast<long double>(magnitude) + 2 * off;
    return off == 0 || static_cast<long double>(static_cast<double>(other)) != other;
  } else {
    return false;
  }
}

}  // namespace

std::from_chars_result scan_double(const char* first, const char* last, double& value) {
  static constexpr double powers_of_ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;  // wraps past 19 digits, which then go to from_chars
  static constexpr std::uint64_t powers_of_ten_int[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
  const auto add_digits = [&](int& count) {
    // Eight characters at a time: their leading digits, right-aligned in
    // a word of '0's, are one value_of_eight_digits; a run of eight goes on.
    while (last - p >= 8) {
      const std::uint64_t eight = load_eight(p);
      const int n = leading_digits(eight);
      if (n == 0) return;
      const std::uint64_t aligned = n == 8 ? eight : (eight << (8 * (8 - n))) | (0x3030303030303030u >> (8 * n));
      mantissa = powers_of_ten_int[n] * mantissa + value_of_eight_digits(aligned);
      p += n;
      count += n;
      if (n < 8) return;
    }
    for (; p != last && static_cast<unsigned>(*p - '0') < 10; ++p, ++count) mantissa = 10 * mantissa + (*p - '0');
  };
  int digits = 0;
  add_digits(digits);
  int decimals = 0;
  if (p != last && *p == '.') {
    ++p;
    add_digits(decimals);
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
  if (digits == 0 || digits > 19 || power < -22 || power > 22) {
    return std::from_chars(first, last, value, std::chars_format::general);
  }
  double magnitude;
  if (mantissa <= (std::uint64_t{1} << 53)) {
    const double m = static_cast<double>(mantissa);  // exact, as 10^|power| is
    magnitude = power < 0 ? m / powers_of_ten[-power] : m * powers_of_ten[power];
  } else if (!long_mantissa(mantissa, power, magnitude)) {
    return std::from_chars(first, last, value, std::chars_format::general);
  }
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
