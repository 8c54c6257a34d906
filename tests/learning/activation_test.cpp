#include "learning/nn/activation.hpp"

#include <gtest/gtest.h>

#include "learning/nn/softmax.hpp"
#include "tests/learning/gradient_check.hpp"

namespace ssl::learning {
namespace {

using testing::expect_gradients_near;
using testing::numeric_gradient;

// A fixed pseudo-random matrix away from the ReLU/ELU kink at 0.
Mat<double> sample_inputs(int rows, int cols) {
  Mat<double> z(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      const double v = std::sin(1.7 * r + 3.1 * c + 0.3) * 2.0;
      z(r, c) = std::abs(v) < 0.05 ? v + 0.2 : v;
    }
  }
  return z;
}

// L = Σ w ⊙ f(z) with fixed weights w, so dL/da = w.
class ActivationGradient : public ::testing::TestWithParam<Activation> {};

TEST_P(ActivationGradient, MatchesFiniteDifferences) {
  const Activation f = GetParam();
  Mat<double> z = sample_inputs(4, 3);
  const Mat<double> w = sample_inputs(4, 3) * 0.5;
  Mat<double> a(4, 3);
  auto loss = [&] {
    activate<double>(f, z, a);
    return (a.array() * w.array()).sum();
  };
  activate<double>(f, z, a);
  Mat<double> d = w;
  activation_backward<double>(f, z, a, d);
  const auto numeric = numeric_gradient(loss, std::span<double>(z.data(), z.size()));
  expect_gradients_near(std::span<const double>(d.data(), d.size()), numeric, 1e-7, std::string(activation_name(f)));
}

INSTANTIATE_TEST_SUITE_P(All, ActivationGradient,
                         ::testing::Values(Activation::kLinear, Activation::kRelu, Activation::kElu,
                                           Activation::kSigmoid, Activation::kTanh),
                         [](const auto& p) { return std::string(activation_name(p.param)); });

TEST(Activation, ValuesAreTheTextbookFunctions) {
  Mat<double> z(1, 4);
  z << -2.0, -0.5, 0.0, 1.5;
  Mat<double> a(1, 4);
  activate<double>(Activation::kRelu, z, a);
  EXPECT_EQ(a(0, 0), 0.0);
  EXPECT_EQ(a(0, 3), 1.5);
  activate<double>(Activation::kElu, z, a);
  EXPECT_DOUBLE_EQ(a(0, 0), std::exp(-2.0) - 1.0);
  EXPECT_DOUBLE_EQ(a(0, 3), 1.5);
  activate<double>(Activation::kSigmoid, z, a);
  EXPECT_DOUBLE_EQ(a(0, 2), 0.5);
  activate<double>(Activation::kTanh, z, a);
  EXPECT_DOUBLE_EQ(a(0, 1), std::tanh(-0.5));
}

TEST(Activation, NamesRoundTrip) {
  for (auto f : {Activation::kLinear, Activation::kRelu, Activation::kElu, Activation::kSigmoid, Activation::kTanh}) {
    EXPECT_EQ(parse_activation(activation_name(f)), f);
  }
  EXPECT_FALSE(parse_activation("swish").has_value());
}

TEST(Softmax, ColumnsSumToOneAndSurviveLargeLogits) {
  Mat<double> z(3, 2);
  z << 1000.0, 1.0, 1001.0, 2.0, 999.0, 3.0;
  Mat<double> p(3, 2);
  softmax_forward<double>(z, p);
  EXPECT_NEAR(p.col(0).sum(), 1.0, 1e-12);
  EXPECT_NEAR(p.col(1).sum(), 1.0, 1e-12);
  EXPECT_TRUE(p.allFinite());
  EXPECT_GT(p(1, 0), p(0, 0));
}

TEST(Softmax, BackwardMatchesFiniteDifferences) {
  Mat<double> z = sample_inputs(5, 3);
  const Mat<double> w = sample_inputs(5, 3) * 0.3;
  Mat<double> p(5, 3);
  auto loss = [&] {
    softmax_forward<double>(z, p);
    return (p.array() * w.array()).sum();
  };
  softmax_forward<double>(z, p);
  Mat<double> dz(5, 3);
  softmax_backward<double>(p, w, dz);
  const auto numeric = numeric_gradient(loss, std::span<double>(z.data(), z.size()));
  expect_gradients_near(std::span<const double>(dz.data(), dz.size()), numeric, 1e-7, "softmax");
}

}  // namespace
}  // namespace ssl::learning
