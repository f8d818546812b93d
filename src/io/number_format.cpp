#include "vakhum/io/number_format.h"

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

char* write_fixed(char* destination, double value, int decimals) {
  // Fast path for the CSV tables (millions of numbers): scale to an integer
  // count of the last decimal and print its digits. The product |v| 10^d is
  // off by at most half an ulp, which changes the rounding only when the
  // fraction lies within a few ulps of one half: those values, huge ones
  // and unusual precisions go to the exact formatter. Same bytes either way.
  static constexpr double scale[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  if (decimals < 1 || decimals > 9) return write_fixed_exact(destination, value, decimals);
  const double scaled = std::fabs(value) * scale[decimals];
  const double whole = std::floor(scaled);
  const double fraction = scaled - whole;
  if (!(scaled < 1e15) || std::fabs(fraction - 0.5) <= scaled * 1e-15) {
    return write_fixed_exact(destination, value, decimals);
  }
  static constexpr std::uint64_t powers[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000,
                                             1000000000};
  static constexpr char pairs[] =
      "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546474849"
      "5051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";
  const std::uint64_t units = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
  char digits[24];
  char* const end = digits + sizeof digits;
  char* p = end;
  // The decimals, two digits at a time, then the integer part.
  std::uint64_t fraction_digits = units % powers[decimals];
  std::uint64_t rest = units / powers[decimals];
  int left = decimals;
  for (; left >= 2; left -= 2) {
    p -= 2;
    std::memcpy(p, pairs + 2 * (fraction_digits % 100), 2);
    fraction_digits /= 100;
  }
  if (left == 1) *--p = static_cast<char>('0' + fraction_digits);
  *--p = '.';
  while (rest >= 100) {
    p -= 2;
    std::memcpy(p, pairs + 2 * (rest % 100), 2);
    rest /= 100;
  }
  if (rest >= 10) {
    p -= 2;
    std::memcpy(p, pairs + 2 * rest, 2);
  } else {
    *--p = static_cast<char>('0' + rest);
  }
  if (value < 0 && units != 0) *--p = '-';
  const auto length = static_cast<std::size_t>(end - p);
  std::memcpy(destination, p, length);
  return destination + length;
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
