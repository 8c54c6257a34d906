#include "envs/api/episode_rollout.hpp"

#include <gtest/gtest.h>

#include <array>

#include "envs/api/random_policy.hpp"
#include "tests/envs/api/toy_env.hpp"

namespace ssl::envs {
namespace {

// Always chooses action 1: the toy episode then ends after 3 steps with return 6.
class AllOnes final : public JointPolicy {
 public:
  void reset(std::uint64_t) override {}
  void act(const TimeStep&, std::span<int> actions) override {
    for (int& a : actions) a = 1;
  }
  std::unique_ptr<JointPolicy> clone() const override { return std::make_unique<AllOnes>(*this); }
};

TEST(EpisodeRollout, PlaysToTheEndAndSumsRewardsAndMetrics) {
  testing::ToyEnv env;
  AllOnes policy;
  const EpisodeResult r = run_episode(env, policy, 3);
  EXPECT_EQ(r.steps, 3);
  EXPECT_DOUBLE_EQ(r.episode_return, 6.0);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  ASSERT_EQ(r.metrics.size(), 1U);
  EXPECT_DOUBLE_EQ(r.metrics[0], 6.0);
  EXPECT_DOUBLE_EQ(mean_return(env, policy, 4, 10), 6.0);
}

TEST(EpisodeRollout, RandomPolicyIsSeededAndInRange) {
  testing::ToyEnv env(50);
  RandomPolicy a(2);
  RandomPolicy b(2);
  const EpisodeResult ra = run_episode(env, a, 11);
  const EpisodeResult rb = run_episode(env, b, 11);
  EXPECT_EQ(ra.steps, rb.steps);
  EXPECT_DOUBLE_EQ(ra.episode_return, rb.episode_return);
  // Random choices take longer than the 3 steps of always-1, and each step pays 0, 1 or 2.
  EXPECT_GT(ra.steps, 3);
  EXPECT_LE(ra.episode_return, 2.0 * ra.steps);
  std::array<int, 2> actions{};
  a.reset(1);
  for (int i = 0; i < 100; ++i) {
    a.act(env.last(), actions);
    for (int x : actions) EXPECT_TRUE(x == 0 || x == 1);
  }
}

}  // namespace
}  // namespace ssl::envs
