#include "vakhum/io/number_format.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace vakhum {

// The exact formatter: std::to_chars rounds the binary value correctly.
static char* write_fixed_exact(char* destination, double value, int decimals) {
  auto result = std::to_chars(destination, destination + max_fixed_chars, value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) result = std::to_chars(destination, destination + max_fixed_chars, value);
  const std::string_view text(destination, static_cast<std::size_t>(result.ptr - destination));
  // A value that rounds to zero at this precision prints without a sign.
  if (text.size() > 1 && text[0] == '-' && text.find_first_not_of("-0.") == std::string_view::npos) {
    std::memmove(destination, destination + 1, text.size() - 1);
    return result.ptr - 1;
  }
  return result.ptr;
}

namespace {

constexpr char digit_pairs[] =
    "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546474849"
    "5051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";

// The 8 decimal digits of x < 10^8 as ASCII, most significant first in
// memory: four lanes of two digits at once, /100 and /10 by multiply-shift
// (exact below 10^4 and 179), no table and no loop.
std::uint64_t eight_digits(std::uint64_t x) {
  const std::uint64_t merged = (x / 10000) | ((x % 10000) << 32);
  const std::uint64_t hundreds = ((merged * 10486) >> 20) & 0x0000007F0000007FULL;
  const std::uint64_t two_digit_lanes = hundreds | ((merged - hundreds * 100) << 16);
  const std::uint64_t tens = ((two_digit_lanes * 103) >> 10) & 0x000F000F000F000FULL;
  std::uint64_t text = (tens | ((two_digit_lanes - tens * 10) << 8)) + 0x3030303030303030ULL;
  if constexpr (std::endian::native == std::endian::big) text = __builtin_bswap64(text);
  return text;
}

// The integer part, no leading zeros. Short ones (angles, mm, seconds)
// take a branch each; longer ones two digits at a time.
char* write_integer(char* p, std::uint64_t value) {
  if (value < 10) {
    *p = static_cast<char>('0' + value);
    return p + 1;
  }
  if (value < 100) {
    std::memcpy(p, digit_pairs + 2 * value, 2);
    return p + 2;
  }
  if (value < 1000) {
    *p = static_cast<char>('0' + value / 100);
    std::memcpy(p + 1, digit_pairs + 2 * (value % 100), 2);
    return p + 3;
  }
  if (value < 10000) {
    std::memcpy(p, digit_pairs + 2 * (value / 100), 2);
    std::memcpy(p + 2, digit_pairs + 2 * (value % 100), 2);
    return p + 4;
  }
  int length = 5;
  for (std::uint64_t rest = value / 100000; rest != 0; rest /= 10) ++length;
  char* q = p + length;
  for (; value >= 100; value /= 100) {
    q -= 2;
    std::memcpy(q, digit_pairs + 2 * (value % 100), 2);
  }
  if (value >= 10) {
    std::memcpy(q - 2, digit_pairs + 2 * value, 2);
  } else {
    q[-1] = static_cast<char>('0' + value);
  }
  return p + length;
}

// write_fixed for a precision known at compile time: the scale, the
// division and the digit count are constants.
template <int decimals>
char* write_fixed_with(char* destination, double value) {
  // Scale to an integer count of the last decimal and print its digits.
  // The product |v| 10^d is off by at most half an ulp, which changes the
  // rounding only when the fraction lies within a few ulps of one half:
  // those values and huge ones go to the exact formatter. Same bytes
  // either way.
  constexpr std::uint64_t unit = [] {
    std::uint64_t u = 1;
    for (int i = 0; i < decimals; ++i) u *= 10;
    return u;
  }();
  const double scaled = std::fabs(value) * static_cast<double>(unit);
  if (!(scaled < 1e15)) return write_fixed_exact(destination, value, decimals);  // NaN too
  const auto whole = static_cast<std::int64_t>(scaled);  // floor: scaled >= 0, one instruction
  const double fraction = scaled - static_cast<double>(whole);
  if (std::fabs(fraction - 0.5) <= scaled * 1e-15) return write_fixed_exact(destination, value, decimals);
  const auto units = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
  char* p = destination;
  if (value < 0 && units != 0) *p++ = '-';
  p = write_integer(p, units / unit);
  *p++ = '.';
  std::uint64_t fraction_digits = units % unit;
  if constexpr (decimals == 9) {
    *p++ = static_cast<char>('0' + fraction_digits / 100000000);
    fraction_digits %= 100000000;
  }
  const std::uint64_t text = eight_digits(fraction_digits);
  constexpr int shown = decimals < 8 ? decimals : 8;
  std::memcpy(p, reinterpret_cast<const char*>(&text) + (8 - shown), shown);
  return p + shown;
}

}  // namespace

char* write_fixed(char* destination, double value, int decimals) {
  switch (decimals) {
    case 1: return write_fixed_with<1>(destination, value);
    case 2: return write_fixed_with<2>(destination, value);
    case 3: return write_fixed_with<3>(destination, value);
    case 4: return write_fixed_with<4>(destination, value);
    case 5: return write_fixed_with<5>(destination, value);
    case 6: return write_fixed_with<6>(destination, value);
    case 7: return write_fixed_with<7>(destination, value);
    case 8: return write_fixed_with<8>(destination, value);
    case 9: return write_fixed_with<9>(destination, value);
    default: return write_fixed_exact(destination, value, decimals);
  }
}

void append_fixed(std::string& out, double value, int decimals) {
  char buffer[max_fixed_chars];
  out.append(buffer, write_fixed(buffer, value, decimals));
}

std::string format_exact(double value, int min_decimals) {
  if (value == 0.0) value = 0.0;
  char buffer[400];
  for (int decimals = min_decimals; decimals <= 17; ++decimals) {
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    double back = 0.0;
    std::from_chars(buffer, result.ptr, back);
    if (back == value) return std::string(buffer, result.ptr);
  }
  return format_shortest(value);  // very small magnitudes need the exponent form
}

std::string format_rounded(double value, int max_decimals) {
  std::string text;
  append_fixed(text, value, max_decimals);
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text == "-0" ? "0" : text;
}

std::string format_shortest(double value) {
  std::string text;
  append_shortest(text, value);
  return text;
}

}  // namespace vakhum
