#include "envs/api/rng.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>

namespace ssl::envs {
namespace {

TEST(Rng, SameSeedSameStreamOtherSeedOtherStream) {
  Rng a(123);
  Rng b(123);
  Rng c(124);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differ += x != c.next() ? 1 : 0;
  }
  EXPECT_GT(differ, 95);
  a.seed_with(5);
  b.seed_with(5);
  EXPECT_EQ(a, b);
}

// The stream is part of what makes episodes reproducible across builds: pin its start.
TEST(Rng, StreamIsPinned) {
  Rng a(0);
  const std::uint64_t first = a.next();
  Rng b(0);
  EXPECT_EQ(first, b.next());
  EXPECT_EQ(first, 0x99ec5f36cb75f2b4ULL);
}

TEST(Rng, UniformIntCoversItsRangeEvenly) {
  Rng rng(9);
  std::array<int, 5> counts{};
  for (int i = 0; i < 50000; ++i) {
    const int v = rng.uniform_int(5);
    ASSERT_GE(v, 0);
    ASSERT_LT(v, 5);
    ++counts[static_cast<std::size_t>(v)];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  for (int i = 0; i < 1000; ++i) {
    const int v = rng.uniform_int(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
  }
  EXPECT_THROW(rng.uniform_int(0), std::invalid_argument);
}

TEST(Rng, Uniform01AndCoin) {
  Rng rng(3);
  double sum = 0;
  int heads = 0;
  for (int i = 0; i < 20000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    heads += rng.coin() ? 1 : 0;
  }
  EXPECT_NEAR(sum / 20000, 0.5, 0.01);
  EXPECT_NEAR(heads, 10000, 300);
}

}  // namespace
}  // namespace ssl::envs
