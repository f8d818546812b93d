#include "vakhum/io/number_format.h"

#include <charconv>
#include <cmath>

namespace vakhum {

void append_fixed(std::string& out, double value, int decimals) {
  if (value == 0.0) value = 0.0;  // no "-0.000000"
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) {  // |value| > 1e40: not a coordinate, but never lose it
    result = std::to_chars(buffer, buffer + sizeof buffer, value);
  }
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  // A value that rounds to zero at this precision prints without a sign.
  if (text.size() > 1 && text[0] == '-' && text.find_first_not_of("-0.") == std::string_view::npos) {
    text.remove_prefix(1);
  }
  out.append(text);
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

std::string format_shortest(double value) {
  if (value == 0.0) value = 0.0;
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace vakhum
