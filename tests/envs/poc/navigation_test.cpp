#include "envs/poc/navigation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

namespace ssl::envs::poc {
namespace {

constexpr std::array<int, 2> kBothStay = {kStay, kStay};

TEST(Navigation, SpecFollowsEnvsMd) {
  Navigation env;
  const EnvSpec& s = env.spec();
  EXPECT_EQ(s.num_agents, 2);
  EXPECT_EQ(s.observation_size, 6);
  EXPECT_EQ(s.central_observation_size, 8);
  EXPECT_EQ(s.num_senders, 1);
  EXPECT_EQ(s.reward_kind, RewardKind::kTeam);
}

TEST(Navigation, ObservationsAreOwnCellThenLandmarks) {
  Navigation env;
  env.reset(5);
  env.set_state({{Cell{1, 2}, Cell{3, 4}}, {Cell{5, 6}, Cell{7, 8}}, 0});
  const TimeStep& ts = env.last();
  Eigen::RowVectorXf own0(6), own1(6), central(8);
  own0 << 1, 2, 5, 6, 7, 8;
  own1 << 3, 4, 5, 6, 7, 8;
  central << 1, 2, 3, 4, 5, 6, 7, 8;
  EXPECT_EQ(Eigen::RowVectorXf(ts.observations.row(0)), own0);
  EXPECT_EQ(Eigen::RowVectorXf(ts.observations.row(1)), own1);
  EXPECT_EQ(Eigen::RowVectorXf(ts.central_observations.row(1)), central);
}

TEST(Navigation, CoveringEveryLandmarkEndsWithTheFullReward) {
  Navigation env;
  env.reset(5);
  env.set_state({{Cell{1, 0}, Cell{13, 14}}, {Cell{0, 0}, Cell{14, 14}}, 0});
  const std::array<int, 2> actions = {3, 2};  // -x, +x
  const TimeStep& ts = env.step(actions);
  EXPECT_TRUE(ts.terminated);
  EXPECT_FLOAT_EQ(ts.team_reward, 2.0F);
  EXPECT_FLOAT_EQ(ts.rewards(1), 2.0F);
}

// The reward is paid once, on the 31st step, and measures distance without wrapping: an
// agent one torus step from a landmark but 14 cells away in plain coordinates scores
// (7.5 - 14)/7.5 for it.
TEST(Navigation, SparseRewardWithUnwrappedDistance) {
  Navigation env;
  env.reset(5);
  env.set_state({{Cell{14, 0}, Cell{10, 10}}, {Cell{0, 0}, Cell{10, 10}}, 0});
  for (int t = 1; t <= 30; ++t) {
    const TimeStep& ts = env.step(kBothStay);
    ASSERT_FALSE(ts.done()) << "step " << t;
    EXPECT_FLOAT_EQ(ts.team_reward, 0.0F);
  }
  const TimeStep& last = env.step(kBothStay);
  EXPECT_TRUE(last.terminated);
  EXPECT_EQ(last.step_index, 31);
  EXPECT_NEAR(last.team_reward, (7.5 - 14) / 7.5 + 1.0, 1e-6);
}

TEST(Navigation, ResetKeepsCellsDistinctAndAvoidsTheLastEpisodesAgents) {
  // 3x3 map: 2 landmarks, 2 agents and 2 previous agent cells leave 3 cells to choose from,
  // so a reset that ignored the previous cells would soon be caught.
  Navigation env(NavigationConfig{3, 2, 500});
  env.reset(0);
  for (std::uint64_t seed = 1; seed < 300; ++seed) {
    const std::vector<Cell> previous = env.state().agents;
    env.reset(seed);
    const NavigationState& s = env.state();
    EXPECT_NE(s.landmarks[0], s.landmarks[1]);
    EXPECT_NE(s.agents[0], s.agents[1]);
    for (const Cell& a : s.agents) {
      EXPECT_EQ(std::count(s.landmarks.begin(), s.landmarks.end(), a), 0);
      EXPECT_EQ(std::count(previous.begin(), previous.end(), a), 0) << "seed " << seed;
    }
  }
}

TEST(Navigation, ResetDependsOnTheEnvsHistoryAsTheOriginalDoes) {
  // Same seed sequence, same episodes; but seed 9 after another episode avoids other cells.
  Navigation a;
  Navigation b;
  a.reset(1);
  b.reset(1);
  a.reset(9);
  b.reset(9);
  EXPECT_EQ(a.state().agents, b.state().agents);
  EXPECT_EQ(a.state().landmarks, b.state().landmarks);
}

TEST(Navigation, CoverageRewardFormula) {
  const NavigationState s{{Cell{0, 0}, Cell{10, 10}}, {Cell{0, 3}, Cell{10, 10}}, 0};
  EXPECT_NEAR(Navigation::coverage_reward(s, 15), (7.5 - 3) / 7.5 + 1.0, 1e-12);
}

}  // namespace
}  // namespace ssl::envs::poc
