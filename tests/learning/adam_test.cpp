#include "learning/optim/adam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ssl::learning {
namespace {

// Three steps of one parameter, worked by hand from the TF formulas (a3c3.md §1.5):
// t=1, g=0.5:  m=0.05, v=2.5e-4, lr_1=0.1·sqrt(0.001)/0.1, θ = 1 - 0.1·(0.05/0.0158114) ≈ 0.9
// t=2, g=-1:   m=-0.055, v=1.24975e-3, lr_2=0.1·sqrt(1-0.999²)/(1-0.9²) ≈ 0.0235317
// t=3, g=0.25: (values printed by the same recurrence in double precision)
TEST(Adam, MatchesHandComputedSteps) {
  const AdamConfig config{0.1, 0.9, 0.999, 1e-8};
  std::vector<float> p = {1.0f}, m = {0.0f}, v = {0.0f};
  const float grads[3] = {0.5f, -1.0f, 0.25f};
  const double expected[3] = {0.9000000632455132, 0.9366104055930933, 0.9502794681229986};
  for (int t = 1; t <= 3; ++t) {
    adam_update(config, t, std::span<const float>(&grads[t - 1], 1), {0, 1}, p, m, v);
    EXPECT_NEAR(p[0], expected[t - 1], 2e-6) << "step " << t;
  }
  EXPECT_NEAR(m[0], 0.9 * -0.055 + 0.1 * 0.25, 1e-7);
  EXPECT_NEAR(adam_step_size(config, 1), 0.1 * std::sqrt(0.001) / 0.1, 1e-15);
}

// An update of a slice leaves every other parameter and moment alone (TF applies only to the
// variables that have a gradient).
TEST(Adam, UpdatesOnlyTheGivenRange) {
  const AdamConfig config{0.01, 0.9, 0.999, 1e-8};
  std::vector<float> p = {1, 2, 3, 4}, m(4, 0.0f), v(4, 0.0f);
  const std::vector<float> g = {1.0f, -1.0f};
  adam_update(config, 1, g, {1, 2}, p, m, v);
  EXPECT_EQ(p[0], 1.0f);
  EXPECT_EQ(p[3], 4.0f);
  EXPECT_NEAR(p[1], 2.0f - 0.01f, 1e-6);
  EXPECT_NEAR(p[2], 3.0f + 0.01f, 1e-6);
  EXPECT_EQ(m[0], 0.0f);
  EXPECT_EQ(v[3], 0.0f);
}

}  // namespace
}  // namespace ssl::learning
