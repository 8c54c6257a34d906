#include "core/text/parse_number.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <locale>
#include <string>

namespace ssl::core {
namespace {

TEST(ParseNumber, Doubles) {
  EXPECT_EQ(parse_double("1.5"), 1.5);
  EXPECT_EQ(parse_double("-0.00"), -0.0);
  EXPECT_EQ(parse_double("+2"), 2.0);
  EXPECT_EQ(parse_double("1e-3"), 1e-3);
  EXPECT_FALSE(parse_double(""));
  EXPECT_FALSE(parse_double("1.5x"));
  EXPECT_FALSE(parse_double(" 1.5"));
  EXPECT_FALSE(parse_double("+-1"));
  EXPECT_FALSE(parse_double("nan"));
  EXPECT_FALSE(parse_double("inf"));
  EXPECT_FALSE(parse_double("1e999"));
}

// A global locale with a decimal comma (as a host's or a library's setlocale may install)
// must not change how "1.25" reads.
struct DecimalComma : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
};

TEST(ParseNumber, IgnoresTheLocale) {
  const std::locale saved = std::locale::global(std::locale(std::locale::classic(), new DecimalComma));
  EXPECT_EQ(parse_double("1.25"), 1.25);
  EXPECT_FALSE(parse_double("1,25"));
  std::locale::global(saved);
}

TEST(ParseNumber, Integers) {
  EXPECT_EQ(parse_int("42"), 42);
  EXPECT_EQ(parse_int("-7"), -7);
  EXPECT_FALSE(parse_int("4.2"));
  EXPECT_FALSE(parse_int("99999999999"));
  EXPECT_EQ(parse_int64("99999999999"), 99999999999LL);
}

TEST(ParseNumber, BoolsAndTrim) {
  EXPECT_EQ(parse_bool("true"), true);
  EXPECT_EQ(parse_bool("0"), false);
  EXPECT_FALSE(parse_bool("yes"));
  EXPECT_EQ(trim("  a b \n"), "a b");
  EXPECT_EQ(trim(" \t\n"), "");
}

}  // namespace
}  // namespace ssl::core

namespace ssl::core {
namespace {

// The plain-decimal fast path must give exactly what from_chars gives.
TEST(ParseNumber, FastPathIsBitExact) {
  std::uint64_t x = 88172645463325252ull;
  for (int i = 0; i < 200000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    const int decimals = static_cast<int>(x % 8);
    const long long mantissa = static_cast<long long>((x >> 8) % 100000000000ll) * ((x & 0x80) ? -1 : 1);
    std::string text = std::to_string(std::llabs(mantissa));
    while (static_cast<int>(text.size()) <= decimals) text.insert(text.begin(), '0');
    if (decimals > 0) text.insert(text.end() - decimals, '.');
    if (mantissa < 0) text.insert(text.begin(), '-');
    double expected = 0;
    std::from_chars(text.data(), text.data() + text.size(), expected);
    const auto got = parse_double(text);
    ASSERT_TRUE(got) << text;
    ASSERT_EQ(*got, expected) << text;
  }
  EXPECT_EQ(parse_double("0.1"), 0.1);
  EXPECT_EQ(parse_double("-57.93"), -57.93);
  EXPECT_EQ(parse_double("3.80161e-11"), 3.80161e-11);  // exponent: the from_chars path
  EXPECT_EQ(parse_double("1234567890123456789"), 1234567890123456789.0);  // too many digits for the fast path
  EXPECT_EQ(parse_double(".0000000000000001"), 1e-16);  // more decimals than the fast path's table
  EXPECT_EQ(parse_double("0.000000000000001"), 1e-15);
  EXPECT_FALSE(parse_double("."));
  EXPECT_FALSE(parse_double("-"));
  EXPECT_FALSE(parse_double("1.2.3"));
}

}  // namespace
}  // namespace ssl::core
