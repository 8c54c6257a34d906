#include "envs/poc/hidden_reward.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "envs/api/message_routing.hpp"

namespace ssl::envs::poc {
namespace {

constexpr std::array<int, 4> kAllStay = {kStay, kStay, kStay, kStay};

TEST(HiddenReward, SpecFollowsEnvsMd) {
  HiddenReward env;
  const EnvSpec& s = env.spec();
  EXPECT_EQ(s.name, "poc/hidden_reward");
  EXPECT_EQ(s.num_agents, 4);
  EXPECT_EQ(s.observation_size, 3);
  EXPECT_EQ(s.central_observation_size, 12);
  EXPECT_EQ(s.num_actions, 5);
  EXPECT_EQ(s.num_senders, 3);
  EXPECT_EQ(s.reward_kind, RewardKind::kPerAgent);
  EXPECT_EQ(s.metric_names, (std::vector<std::string>{"found", "on_target"}));
}

TEST(HiddenReward, ResetObservesPositionsAndFlagsButNeverTheTarget) {
  HiddenReward env;
  const TimeStep& ts = env.reset(3);
  const HiddenRewardState& st = env.state();
  EXPECT_EQ(ts.delivery, all_to_all_delivery(4));
  for (int i = 0; i < 4; ++i) {
    const Cell a = st.agents[static_cast<std::size_t>(i)];
    EXPECT_GE(a.x, 0);
    EXPECT_LT(a.x, 5);
    EXPECT_FLOAT_EQ(ts.observations(i, 0), a == st.target ? 1.0F : 0.0F);
    EXPECT_FLOAT_EQ(ts.observations(i, 1), a.x);
    EXPECT_FLOAT_EQ(ts.observations(i, 2), a.y);
    // Central: N flags, then N (x, y); the same row for every agent.
    EXPECT_FLOAT_EQ(ts.central_observations(2, i), ts.observations(i, 0));
    EXPECT_FLOAT_EQ(ts.central_observations(0, 4 + 2 * i), a.x);
    EXPECT_FLOAT_EQ(ts.central_observations(3, 5 + 2 * i), a.y);
  }
}

// Two agents step onto the target together at the first step: each earns 2 (the number on
// it), the team 4; found at timer 0, the episode ends at timer 8, the 9th step.
TEST(HiddenReward, HandWorkedFoundAtOnce) {
  HiddenReward env;
  env.reset(1);
  env.set_state({Cell{2, 2}, {Cell{0, 0}, Cell{2, 1}, Cell{2, 3}, Cell{4, 4}}, 0, -1});
  const std::array<int, 4> actions = {3, 0, 1, 2};  // -x, +y, -y, +x
  const TimeStep& ts = env.step(actions);
  EXPECT_EQ(env.state().agents[0], (Cell{4, 0}));  // wrapped
  EXPECT_EQ(env.state().agents[3], (Cell{0, 4}));  // wrapped
  EXPECT_FLOAT_EQ(ts.rewards(0), 0);
  EXPECT_FLOAT_EQ(ts.rewards(1), 2);
  EXPECT_FLOAT_EQ(ts.rewards(2), 2);
  EXPECT_FLOAT_EQ(ts.rewards(3), 0);
  EXPECT_FLOAT_EQ(ts.team_reward, 4);
  EXPECT_FLOAT_EQ(ts.observations(1, 0), 1);
  EXPECT_FLOAT_EQ(ts.observations(0, 0), 0);
  EXPECT_FALSE(ts.done());
  EXPECT_FLOAT_EQ(ts.metrics(0), 1);  // found at this step
  EXPECT_FLOAT_EQ(ts.metrics(1), 2);  // two agents on the target
  for (int t = 2; t <= 8; ++t) {
    const TimeStep& mid = env.step(kAllStay);
    EXPECT_FALSE(mid.done()) << "step " << t;
    EXPECT_FLOAT_EQ(mid.team_reward, 4);
    EXPECT_FLOAT_EQ(mid.metrics(0), 0) << "found once only";
    EXPECT_FLOAT_EQ(mid.metrics(1), 2);
  }
  const TimeStep& last = env.step(kAllStay);
  EXPECT_TRUE(last.terminated);
  EXPECT_EQ(last.step_index, 9);
}

TEST(HiddenReward, NeverFoundEndsAfterSixteenSteps) {
  HiddenReward env;
  env.reset(1);
  env.set_state({Cell{0, 0}, {Cell{3, 3}, Cell{3, 3}, Cell{2, 2}, Cell{1, 3}}, 0, -1});
  for (int t = 1; t <= 15; ++t) {
    const TimeStep& ts = env.step(kAllStay);
    ASSERT_FALSE(ts.done()) << "step " << t;
    EXPECT_FLOAT_EQ(ts.team_reward, 0);
    EXPECT_FLOAT_EQ(ts.metrics(0), 0);
    EXPECT_FLOAT_EQ(ts.metrics(1), 0);
  }
  const TimeStep& last = env.step(kAllStay);
  EXPECT_TRUE(last.terminated);
  EXPECT_FALSE(last.truncated);
  EXPECT_EQ(last.step_index, 16);
}

// Found at the 16th step (timer 15): the found rule (timer >= 15 + 7.5) replaces the
// never-found one, so the episode runs to the 24th step.
TEST(HiddenReward, FindingLateExtendsTheEpisode) {
  HiddenReward env;
  env.reset(1);
  env.set_state({Cell{0, 0}, {Cell{1, 0}, Cell{3, 3}, Cell{3, 3}, Cell{3, 3}}, 0, -1});
  for (int t = 1; t <= 15; ++t) ASSERT_FALSE(env.step(kAllStay).done());
  const std::array<int, 4> find = {3, kStay, kStay, kStay};
  const TimeStep& found = env.step(find);
  EXPECT_FALSE(found.done());
  EXPECT_FLOAT_EQ(found.rewards(0), 1);
  EXPECT_EQ(env.state().found_at, 15);
  int steps = 16;
  while (!env.step(kAllStay).done()) ++steps;
  EXPECT_EQ(steps + 1, 24);
}

TEST(HiddenReward, SameSeedSameEpisode) {
  HiddenReward a;
  HiddenReward b;
  a.reset(77);
  b.reset(77);
  EXPECT_EQ(a.state().target, b.state().target);
  EXPECT_EQ(a.state().agents, b.state().agents);
  HiddenReward c;
  int differ = 0;
  for (std::uint64_t s = 0; s < 20; ++s) {
    c.reset(s);
    a.reset(s + 100);
    differ += c.state().agents == a.state().agents ? 0 : 1;
  }
  EXPECT_GT(differ, 15);
}

}  // namespace
}  // namespace ssl::envs::poc
