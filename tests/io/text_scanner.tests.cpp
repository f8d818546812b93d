#include "vakhum/io/text_scanner.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <random>
#include <string>

namespace vakhum {
namespace {

// scan_double against libstdc++'s std::from_chars: the same value (bit for
// bit, signed zeros included), the same end and the same error; for the
// text alone, and followed by bytes that end a number (or go on with it),
// as in a file, where eight bytes at a time are read past a short number:
// the bytes just below '0' and above '9', and bytes of 0x80 and over.
void expect_one_like_from_chars(const std::string& text) {
  double expected = -123.0, got = -123.0;
  const auto want = std::from_chars(text.data(), text.data() + text.size(), expected, std::chars_format::general);
  const auto have = scan_double(text.data(), text.data() + text.size(), got);
  ASSERT_EQ(have.ec, want.ec) << "'" << text << "'";
  ASSERT_EQ(have.ptr, want.ptr) << "'" << text << "'";
  if (want.ec == std::errc()) {
    ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << "'" << text << "': " << got << " vs " << expected;
  }
}

void expect_like_from_chars(const std::string& text) {
  for (const char* tail : {"", " 12345678", "\t-1.5\n", "/0123456", ":9876543", "\xb0\xb9\x80\xff\x30\x39x", "e+"}) {
    expect_one_like_from_chars(text + tail);
  }
}

TEST(ScanDouble, plain_decimals_read_as_from_chars_reads_them) {
  std::mt19937_64 random(2026);
  std::uniform_int_distribution<int> length(0, 21), digit(0, 9), coin(0, 3);
  for (int i = 0; i < 300000; ++i) {
    std::string text = coin(random) == 0 ? "-" : "";
    const int whole = length(random), fraction = length(random);
    for (int k = 0; k < whole; ++k) text += static_cast<char>('0' + digit(random));
    if (coin(random) != 0) text += '.';
    for (int k = 0; k < fraction; ++k) text += static_cast<char>('0' + digit(random));
    text += " 7";  // what follows a field in a row
    expect_like_from_chars(text);
  }
}

TEST(ScanDouble, decimals_with_an_exponent_read_as_from_chars_reads_them) {
  std::mt19937_64 random(2027);
  std::uniform_int_distribution<int> length(0, 18), digit(0, 9), coin(0, 3), exponent(0, 340), exponent_digits(0, 4);
  for (int i = 0; i < 300000; ++i) {
    std::string text = coin(random) == 0 ? "-" : "";
    const int whole = length(random) / 3 + 1, fraction = length(random);
    for (int k = 0; k < whole; ++k) text += static_cast<char>('0' + digit(random));
    text += '.';
    for (int k = 0; k < fraction; ++k) text += static_cast<char>('0' + digit(random));
    text += coin(random) == 0 ? 'E' : 'e';
    if (coin(random) != 0) text += coin(random) < 2 ? '-' : '+';
    std::string e = std::to_string(exponent(random) % (coin(random) == 0 ? 340 : 30));
    const int width = exponent_digits(random);  // with leading zeros ("e-07"), or not
    while (static_cast<int>(e.size()) < width) e.insert(e.begin(), '0');
    text += e + " 7";
    expect_like_from_chars(text);
  }
}

// 17 to 19 digits, as printed doubles have: through the 80-bit long double.
TEST(ScanDouble, seventeen_to_nineteen_digits_read_as_from_chars_reads_them) {
  std::mt19937_64 random(2028);
  std::uniform_int_distribution<int> count(17, 19), digit(0, 9), coin(0, 3), exponent(-30, 30);
  for (int i = 0; i < 1000000; ++i) {
    // n significant digits, the first not 0, a point after `point` of them ("0." first when 0).
    const int n = count(random);
    const int point = std::uniform_int_distribution<int>(0, n)(random);
    std::string text = coin(random) == 0 ? "-" : "";
    if (point == 0) text += '0';
    for (int k = 0; k < n; ++k) {
      if (k == point) text += '.';
      text += static_cast<char>(k == 0 ? '1' + digit(random) % 9 : '0' + digit(random));
    }
    if (coin(random) == 0) {
      text += 'e';
      text += std::to_string(exponent(random));
    }
    text += " 7";
    expect_like_from_chars(text);
  }
  // Exactly halfway between two doubles (ties to even): from_chars decides.
  for (const char* text : {"18014398509481986", "18014398509481990", "9007199254740993", "9007199254740995",
                           "1.8014398509481986e16", "180143985094819860e-1", "36028797018963970"}) {
    expect_like_from_chars(text);
  }
}

TEST(ScanDouble, everything_else_goes_to_from_chars) {
  for (const char* text : {"", "-", ".", "-.", ".5", "-.5", "5.", "-0", "0", "+1", "1e5", "1.5e", "1.5E-3", ".e1", "1e", "1e+", "1e-", "2e0001", "2e-0001", "1.5e+07", "7.699848e+01",
                           "0x10", "inf", "-nan", "1e400", "1e-400", "00012.50", "9007199254740993",
                           "9007199254740992.5", "1234567890123456789012", "0.30000000000000004441",
                           "4.9406564584124654e-324", "1.7976931348623157e308", "12.5x", "3\n", "-0.000000",
                           "1821.2029245", "0.0000005"}) {
    expect_like_from_chars(text);
  }
}

}  // namespace
}  // namespace vakhum
