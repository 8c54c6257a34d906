#include "learning/nn/init.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ssl::learning {
namespace {

// a3c3.md §1.1: Xavier weights within sqrt(6/(in+out)), biases within sqrt(3/n).
TEST(Init, XavierWeightsAndBiasesStayWithinTheirLimits) {
  const MlpShape shape(19, {{80, Activation::kRelu}, {40, Activation::kRelu}});
  std::vector<double> p(shape.parameter_count());
  Rng rng(7);
  init_mlp<double>(shape, LayerInit::kXavier, rng, p);
  for (std::size_t l = 0; l < 2; ++l) {
    const auto ls = shape.linear(l);
    const double wl = std::sqrt(6.0 / (ls.in + ls.out));
    const double bl = std::sqrt(3.0 / ls.out);
    double wmax = 0, bmax = 0;
    for (std::size_t i = 0; i < ls.weight_count(); ++i) wmax = std::max(wmax, std::abs(p[shape.offset(l) + i]));
    for (int i = 0; i < ls.out; ++i) bmax = std::max(bmax, std::abs(p[shape.offset(l) + ls.weight_count() + i]));
    EXPECT_LE(wmax, wl);
    EXPECT_GT(wmax, 0.8 * wl);  // the draws fill the interval
    EXPECT_LE(bmax, bl);
    EXPECT_GT(bmax, 0.5 * bl);
  }
  EXPECT_NEAR(std::sqrt(3.0 / 40), 0.27, 0.005);  // the spec's example
}

// The policy head: weights into each action have norm 0.01, the bias vector as a whole too.
TEST(Init, PolicyHeadHasNormalisedRowsAndBias) {
  const MlpShape shape(40, {{5, Activation::kLinear}});
  std::vector<double> p(shape.parameter_count());
  Rng rng(3);
  init_mlp<double>(shape, LayerInit::kNormalizedPolicy, rng, p);
  for (int o = 0; o < 5; ++o) {
    double sq = 0;
    for (int i = 0; i < 40; ++i) sq += p[static_cast<std::size_t>(i) * 5 + o] * p[static_cast<std::size_t>(i) * 5 + o];
    EXPECT_NEAR(std::sqrt(sq), 0.01, 1e-12);
  }
  double bsq = 0;
  for (int o = 0; o < 5; ++o) bsq += p[200 + o] * p[200 + o];
  EXPECT_NEAR(std::sqrt(bsq), 0.01, 1e-12);
}

// The value head: weight column of norm 1 and a bias of exactly ±1.
TEST(Init, ValueBiasIsExactlyPlusOrMinusOne) {
  const MlpShape shape(40, {{1, Activation::kLinear}});
  int plus = 0, minus = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::vector<double> p(shape.parameter_count());
    Rng rng(seed);
    init_mlp<double>(shape, LayerInit::kNormalizedValue, rng, p);
    double sq = 0;
    for (int i = 0; i < 40; ++i) sq += p[i] * p[i];
    EXPECT_NEAR(std::sqrt(sq), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(p[40]), 1.0, 1e-15);
    (p[40] > 0 ? plus : minus)++;
  }
  EXPECT_GT(plus, 0);
  EXPECT_GT(minus, 0);
}

TEST(Rng, DrawsAreReproducibleAndDerivedStreamsDiffer) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.bits(), b.bits());
  EXPECT_NE(Rng::derive(1, 0).bits(), Rng::derive(1, 1).bits());
  EXPECT_NE(Rng::derive(1, 0, 0).bits(), Rng::derive(1, 0, 1).bits());
  Rng r(1);
  double sum = 0, sq = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    const double x = r.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.05);
  EXPECT_NEAR(sq / kN, 1.0, 0.05);
  const double probs[3] = {0.2, 0.0, 0.8};
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 10000; ++i) counts[r.categorical(probs, 3)]++;
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[0] / 10000.0, 0.2, 0.02);
}

}  // namespace
}  // namespace ssl::learning
