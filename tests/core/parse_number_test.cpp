#include "core/text/parse_number.hpp"

#include <gtest/gtest.h>

#include <locale>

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
