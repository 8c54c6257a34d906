#include "learning/nn/mlp.hpp"

#include <gtest/gtest.h>

#include "learning/nn/init.hpp"
#include "learning/nn/softmax.hpp"
#include "tests/learning/gradient_check.hpp"

namespace ssl::learning {
namespace {

using testing::expect_gradients_near;
using testing::numeric_gradient;

struct Case {
  const char* name;
  int input;
  std::vector<LayerSpec> layers;
};

std::vector<double> initial_params(const MlpShape& shape, std::uint64_t seed) {
  std::vector<double> p(shape.parameter_count());
  Rng rng(seed);
  init_mlp<double>(shape, LayerInit::kXavier, rng, p);
  return p;
}

// L = Σ w ⊙ net(x) for fixed w; checks dL/dθ and dL/dx of a batch of 7 in a buffer of 9.
class MlpGradient : public ::testing::TestWithParam<Case> {};

TEST_P(MlpGradient, ParameterAndInputGradientsMatchFiniteDifferences) {
  const Case& c = GetParam();
  const MlpShape shape(c.input, c.layers);
  constexpr int kBatch = 7;
  MlpWorkspace<double> ws(shape, 9);
  auto params = initial_params(shape, 11);
  Rng rng(5);
  Mat<double> x(c.input, kBatch);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = rng.uniform(-1.5, 1.5);
  Mat<double> w(shape.output_size(), kBatch);
  for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = rng.uniform(-1.0, 1.0);

  auto loss = [&] {
    ws.input().leftCols(kBatch) = x;
    mlp_forward<double>(shape, params, ws, kBatch);
    return (ws.output().leftCols(kBatch).array() * w.array()).sum();
  };
  loss();
  ws.output_grad().leftCols(kBatch) = w;
  std::vector<double> grad(shape.parameter_count(), 0.0);
  mlp_backward<double>(shape, params, ws, kBatch, grad, true);
  const Mat<double> dx = ws.input_grad().leftCols(kBatch);

  expect_gradients_near(grad, numeric_gradient(loss, params), 1e-6, std::string(c.name) + " dθ");
  expect_gradients_near(std::span<const double>(dx.data(), dx.size()),
                        numeric_gradient(loss, std::span<double>(x.data(), x.size())), 1e-6,
                        std::string(c.name) + " dx");
}

INSTANTIATE_TEST_SUITE_P(
    Layers, MlpGradient,
    ::testing::Values(Case{"linear", 5, {{3, Activation::kLinear}}}, Case{"relu", 4, {{6, Activation::kRelu}}},
                      Case{"elu", 4, {{6, Activation::kElu}}}, Case{"sigmoid", 4, {{6, Activation::kSigmoid}}},
                      Case{"tanh", 4, {{6, Activation::kTanh}}},
                      Case{"actor_like",
                           9,
                           {{12, Activation::kRelu}, {8, Activation::kRelu}, {5, Activation::kLinear}}},
                      Case{"mixed", 6, {{10, Activation::kElu}, {7, Activation::kTanh}, {3, Activation::kSigmoid}}}),
    [](const auto& p) { return std::string(p.param.name); });

// A softmax policy head on a ReLU trunk: L = Σ_t -log π(a_t), the shape of the policy loss.
TEST(MlpGradient, SoftmaxPolicyHeadMatchesFiniteDifferences) {
  const MlpShape shape(4, {{10, Activation::kRelu}, {3, Activation::kLinear}});
  constexpr int kBatch = 6;
  MlpWorkspace<double> ws(shape, kBatch);
  auto params = initial_params(shape, 3);
  Rng rng(9);
  for (Eigen::Index i = 0; i < ws.input().size(); ++i) ws.input().data()[i] = rng.uniform(-1, 1);
  const int actions[kBatch] = {0, 2, 1, 1, 0, 2};
  Mat<double> p(3, kBatch);
  auto loss = [&] {
    mlp_forward<double>(shape, params, ws, kBatch);
    softmax_forward<double>(ws.output(), p);
    double l = 0;
    for (int t = 0; t < kBatch; ++t) l -= std::log(p(actions[t], t));
    return l;
  };
  loss();
  Mat<double> dp = Mat<double>::Zero(3, kBatch);
  for (int t = 0; t < kBatch; ++t) dp(actions[t], t) = -1.0 / p(actions[t], t);
  softmax_backward<double>(p, dp, ws.output_grad());
  std::vector<double> grad(shape.parameter_count(), 0.0);
  mlp_backward<double>(shape, params, ws, kBatch, grad, false);
  expect_gradients_near(grad, numeric_gradient(loss, params), 1e-6, "policy head");
}

TEST(MlpBackward, AccumulatesIntoTheGradient) {
  const MlpShape shape(3, {{4, Activation::kTanh}, {2, Activation::kLinear}});
  MlpWorkspace<float> ws(shape, 2);
  std::vector<float> params(shape.parameter_count());
  Rng rng(1);
  init_mlp<float>(shape, LayerInit::kXavier, rng, params);
  ws.input().setConstant(0.5f);
  mlp_forward<float>(shape, params, ws, 2);
  std::vector<float> once(shape.parameter_count(), 0.0f);
  ws.output_grad().setOnes();
  mlp_backward<float>(shape, params, ws, 2, once, false);
  std::vector<float> twice(shape.parameter_count(), 0.0f);
  for (int k = 0; k < 2; ++k) {
    ws.output_grad().setOnes();
    mlp_backward<float>(shape, params, ws, 2, twice, false);
  }
  for (std::size_t i = 0; i < once.size(); ++i) EXPECT_FLOAT_EQ(twice[i], 2 * once[i]);
}

TEST(MlpShape, CountsParametersAndRejectsBadSizes) {
  const MlpShape shape(19, {{80, Activation::kRelu}, {40, Activation::kRelu}, {2, Activation::kLinear}});
  EXPECT_EQ(shape.parameter_count(), 19u * 80 + 80 + 80 * 40 + 40 + 40 * 2 + 2);
  EXPECT_EQ(shape.macs_per_sample(), 19u * 80 + 80 * 40 + 40 * 2);
  EXPECT_EQ(shape.offset(1), 19u * 80 + 80);
  EXPECT_THROW(MlpShape(0, {{3, Activation::kRelu}}), std::invalid_argument);
  EXPECT_THROW(MlpShape(3, {}), std::invalid_argument);
  EXPECT_THROW(MlpShape(3, {{0, Activation::kRelu}}), std::invalid_argument);
}

}  // namespace
}  // namespace ssl::learning
