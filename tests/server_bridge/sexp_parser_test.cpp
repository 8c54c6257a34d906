#include "server_bridge/codec/sexp_parser.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>
#include <string>

#include "server_bridge/codec/sexp_writer.hpp"
#include "golden.hpp"

namespace ssl::server_bridge {
namespace {

TEST(SexpParser, ParsesNestedListsWithoutCopying) {
  const std::string text = "(HJ (n hj1) (ax 5.73))(syn)";
  SexpDocument doc;
  ASSERT_FALSE(doc.parse(text));
  const SexpView root = doc.root();
  ASSERT_EQ(root.size(), 2u);
  const SexpView hj = root.first();
  EXPECT_EQ(hj.head(), "HJ");
  EXPECT_EQ(hj.find("ax").child(1).atom(), "5.73");
  EXPECT_EQ(hj.find("ax").child(1).atom().data(), text.data() + 16);  // a view into the payload
  EXPECT_EQ(hj.find("ax").offset(), 12u);
  EXPECT_EQ(hj.next().head(), "syn");
  EXPECT_FALSE(hj.find("missing").valid());
  EXPECT_FALSE(hj.find("missing").child(1).valid());
  int n = 0;
  for (const SexpView c : hj) n += c.valid();
  EXPECT_EQ(n, 3);
}

TEST(SexpParser, MonitorHeaderParses) {
  const std::string text = testing::golden("monitor_header_4_agents");
  SexpDocument doc;
  ASSERT_FALSE(doc.parse(text));
  EXPECT_EQ(doc.root().size(), 3u);  // environment list, (RSG 0 1), scene graph
  EXPECT_EQ(doc.root().child(1).head(), "RSG");
  EXPECT_EQ(doc.root().first().find("FieldLength").child(1).atom(), "30");
}

TEST(SexpParser, ReusesItsNodeArray) {
  SexpDocument doc;
  ASSERT_FALSE(doc.parse("(a (b c) (d e f))"));
  EXPECT_EQ(doc.node_count(), 10u);  // root, 3 lists, 6 atoms
  ASSERT_FALSE(doc.parse("(x)"));
  EXPECT_EQ(doc.node_count(), 3u);
}

struct Bad {
  const char* label;
  std::string text;
  std::size_t offset;
  const char* message;
};

class SexpParserBad : public ::testing::TestWithParam<Bad> {};

TEST_P(SexpParserBad, ReportsOffset) {
  SexpDocument doc;
  const auto err = doc.parse(GetParam().text);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->offset, GetParam().offset) << err->message;
  EXPECT_NE(err->message.find(GetParam().message), std::string::npos) << err->message;
  EXPECT_FALSE(doc.root().valid());
}

void PrintTo(const Bad& b, std::ostream* os) { *os << b.label; }

INSTANTIATE_TEST_SUITE_P(
    Table, SexpParserBad,
    ::testing::Values(Bad{"unclosed", "(time (now 1.0)", 0, "not closed"},
                      Bad{"extra_close", "(time (now 1.0)))", 16, "without a matching"},
                      Bad{"empty_list", "(GS ())", 4, "empty list"},
                      Bad{"bare_atom", "time (now 1)", 0, "outside of any list"},
                      Bad{"too_deep", std::string(100, '(') + "a" + std::string(100, ')'), 64, "nested deeper"}),
    [](const auto& test_info) { return std::string(test_info.param.label); });

TEST(SexpParser, NodeLimit) {
  SexpDocument doc;
  SexpLimits limits;
  limits.max_nodes = 10;
  const auto err = doc.parse("(a b c d e f g h i j k l m)", limits);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("more than 10 nodes"), std::string::npos);
}

TEST(SexpParser, TokenCountMatches) {
  EXPECT_EQ(count_sexp_tokens("(HJ (n hj1) (ax 5.73))"), 11u);
  EXPECT_FALSE(count_sexp_tokens("(a (b)"));
  EXPECT_FALSE(count_sexp_tokens(")("));
}

TEST(SexpWriter, FormatsLikeTheProtocol) {
  std::string out;
  SexpWriter w(out);
  w.open("init").pair("unum", 3).pair("teamname", "TeamA").close();
  EXPECT_EQ(out, "(init (unum 3)(teamname TeamA))");
  out.clear();
  w.open("he1").number(1.0).close().open("beam").number(-2).number(0.5).number(-0.0).close();
  EXPECT_EQ(out, "(he1 1.0)(beam -2.0 0.5 0.0)");
  out.clear();
  w.open("ax").fixed(5.7296).fixed(-0.001).close();
  EXPECT_EQ(out, "(ax 5.73 -0.00)");
  EXPECT_EQ(format_number(0.123456), "0.1235");
  EXPECT_EQ(format_number(-6.1395), "-6.1395");
}

// The writer's own fixed-point digits against to_chars: exact ties (odd multiples of 1/8 are
// the only ones two decimals meet), their neighbours, and values of every magnitude.
TEST(SexpWriter, FixedGivesTheDigitsOfToChars) {
  const auto expect_same = [](double v) {
    for (int decimals = 0; decimals <= 4; ++decimals) {
      std::string ours;
      SexpWriter(ours).fixed(v, decimals);
      char buffer[400];
      const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals);
      ASSERT_EQ(ours, std::string(buffer, r.ptr))
          << std::hexfloat << v << " with " << decimals << " decimals";
    }
  };
  for (long k = -20000; k <= 20000; ++k) {
    const double tie = static_cast<double>(k) / 8.0;
    expect_same(tie);
    expect_same(std::nextafter(tie, 1e300));
    expect_same(std::nextafter(tie, -1e300));
    expect_same(static_cast<double>(k) * 0.005);
    expect_same(static_cast<double>(k) * 0.00005);
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < 100000; ++i) expect_same(unit(rng) * std::pow(10.0, static_cast<int>(rng() % 30) - 14));
  for (const double v : {0.0, -0.0, 1e-300, -1e-300, 5e-324, 0x1p50 / 100, 1e16, -1e20}) expect_same(v);
}

}  // namespace
}  // namespace ssl::server_bridge
