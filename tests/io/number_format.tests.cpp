#include "vakhum/io/number_format.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>

namespace vakhum {
namespace {

std::string reference_fixed(double value, int decimals) {
  char buffer[400];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals).ptr;
  std::string text(buffer, end);
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

TEST(NumberFormat, append_fixed_matches_correctly_rounded_to_chars) {
  std::mt19937_64 random(99);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 14);
  for (int i = 0; i < 200000; ++i) {
    const double value = unit(random) * std::pow(10.0, exponent(random));
    for (int decimals = 1; decimals <= 9; ++decimals) {
      std::string text;
      append_fixed(text, value, decimals);
      ASSERT_EQ(text, reference_fixed(value, decimals)) << value << " " << decimals;
    }
  }
}

TEST(NumberFormat, append_fixed_rounds_ties_and_edges_like_to_chars) {
  for (double value : {0.5, 1.5, 2.5, 0.0000005, 0.0000015, 1e-7, -1e-7, 0.1234565, 1821.2029245, -0.0638225,
                       999999.9999995, 1e15, 1e20, -0.0, 0.0, 5e-324}) {
    for (int decimals : {0, 1, 6, 9, 12}) {
      std::string text;
      append_fixed(text, value, decimals);
      EXPECT_EQ(text, reference_fixed(value, decimals)) << value << " " << decimals;
    }
  }
  std::string negative_zero;
  append_fixed(negative_zero, -1e-9, 6);
  EXPECT_EQ(negative_zero, "0.000000");
}

TEST(NumberFormat, append_fixed_matches_to_chars_at_every_digit_count) {
  // Around each power of ten the integer part gains a digit and the
  // fraction may carry into it (9.9999999995 -> "10.000000000").
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> near(-1e-6, 1e-6);
  for (int power = 0; power <= 16; ++power) {
    const double edge = std::pow(10.0, power);
    for (int i = 0; i < 2000; ++i) {
      const double value = edge * (1.0 + near(random)) * (i % 2 ? -1.0 : 1.0);
      for (int decimals = 1; decimals <= 9; ++decimals) {
        std::string text;
        append_fixed(text, value, decimals);
        ASSERT_EQ(text, reference_fixed(value, decimals)) << value << " " << decimals;
      }
    }
  }
}

TEST(NumberFormat, format_exact_and_rounded) {
  EXPECT_EQ(format_exact(0.01, 3), "0.010");
  EXPECT_EQ(format_exact(1.057835, 6), "1.057835");
  EXPECT_EQ(format_exact(1.0 / 3.0, 6), "0.3333333333333333");
  EXPECT_EQ(format_rounded(132.053, 6), "132.053");
  EXPECT_EQ(format_rounded(-5.99e-16, 6), "0");
  EXPECT_EQ(format_rounded(2.0, 6), "2");
  EXPECT_EQ(format_rounded(-0.5, 6), "-0.5");
}

}  // namespace
}  // namespace vakhum
