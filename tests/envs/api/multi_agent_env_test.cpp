#include "envs/api/multi_agent_env.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>

#include "tests/envs/api/toy_env.hpp"

namespace ssl::envs {
namespace {

using testing::ToyEnv;

TEST(MultiAgentEnv, ResetSizesEveryBufferAndZeroesMessages) {
  ToyEnv env;
  const TimeStep& ts = env.reset(7, 3);
  EXPECT_EQ(ts.observations.rows(), 2);
  EXPECT_EQ(ts.observations.cols(), 1);
  EXPECT_EQ(ts.central_observations.cols(), 2);
  EXPECT_EQ(ts.delivery.rows(), 2);
  EXPECT_EQ(ts.delivery.cols(), 1);
  ASSERT_EQ(ts.received_messages.rows(), 2);
  ASSERT_EQ(ts.received_messages.cols(), 3);  // S * C
  EXPECT_TRUE(ts.received_messages.isZero());
  EXPECT_EQ(ts.step_index, 0);
  EXPECT_FALSE(ts.done());
  EXPECT_TRUE(env.episode_running());
}

TEST(MultiAgentEnv, MessagesSentAtTArriveAtTPlusOneAlongTheNewMap) {
  ToyEnv env;
  env.reset(1, 2);
  AgentMatrix sent(2, 2);
  sent << 1, 2, 3, 4;
  const std::array<int, 2> actions{1, 0};
  const TimeStep& ts = env.step(actions, sent);
  // The map after step 1 (odd): agent 0 hears agent 1, agent 1 hears no one.
  EXPECT_EQ(ts.delivery(0, 0), 1);
  EXPECT_EQ(ts.delivery(1, 0), kNoSender);
  EXPECT_FLOAT_EQ(ts.received_messages(0, 0), 3);
  EXPECT_FLOAT_EQ(ts.received_messages(0, 1), 4);
  EXPECT_FLOAT_EQ(ts.received_messages(1, 0), 0);
  EXPECT_FLOAT_EQ(ts.received_messages(1, 1), 0);
  sent << 5, 6, 7, 8;
  const TimeStep& ts2 = env.step(actions, sent);
  EXPECT_EQ(ts2.delivery(1, 0), 0);
  EXPECT_FLOAT_EQ(ts2.received_messages(1, 0), 5);
  EXPECT_FLOAT_EQ(ts2.received_messages(1, 1), 6);
}

TEST(MultiAgentEnv, TeamRewardIsCountedOnceAndMetricsPerStep) {
  ToyEnv env;
  env.reset(1);
  const std::array<int, 2> both{1, 1};
  const TimeStep& ts = env.step(both);
  EXPECT_FLOAT_EQ(ts.rewards(0), 2);
  EXPECT_FLOAT_EQ(ts.rewards(1), 2);
  EXPECT_FLOAT_EQ(ts.team_reward, 2);
  EXPECT_FLOAT_EQ(ts.metrics(0), 2);
  const std::array<int, 2> none{0, 0};
  const TimeStep& ts2 = env.step(none);
  EXPECT_FLOAT_EQ(ts2.team_reward, 0);
  EXPECT_FLOAT_EQ(ts2.metrics(0), 0);
  EXPECT_EQ(ts2.step_index, 2);
}

TEST(MultiAgentEnv, TerminationEndsTheEpisodeAndFurtherStepsAreRefused) {
  ToyEnv env;
  env.reset(1);
  const std::array<int, 2> both{1, 1};
  env.step(both);
  env.step(both);
  const TimeStep& ts = env.step(both);
  EXPECT_TRUE(ts.terminated);
  EXPECT_FALSE(ts.truncated);
  EXPECT_FALSE(env.episode_running());
  EXPECT_THROW(env.step(both), std::logic_error);
  env.reset(2);
  EXPECT_NO_THROW(env.step(both));
}

TEST(MultiAgentEnv, TheStepCapTruncatesButNeverOverridesTermination) {
  ToyEnv capped(2);
  capped.reset(1);
  const std::array<int, 2> none{0, 0};
  capped.step(none);
  const TimeStep& ts = capped.step(none);
  EXPECT_TRUE(ts.truncated);
  EXPECT_FALSE(ts.terminated);

  ToyEnv tight(3);
  tight.reset(1);
  const std::array<int, 2> both{1, 1};
  tight.step(both);
  tight.step(both);
  const TimeStep& end = tight.step(both);
  EXPECT_TRUE(end.terminated);
  EXPECT_FALSE(end.truncated);
}

TEST(MultiAgentEnv, RejectsBadInput) {
  ToyEnv env;
  const std::array<int, 2> ok{0, 1};
  EXPECT_THROW(env.step(ok), std::logic_error);  // before reset
  env.reset(1);
  const std::array<int, 1> too_few{0};
  EXPECT_THROW(env.step(too_few), std::invalid_argument);
  const std::array<int, 2> out_of_range{0, 2};
  EXPECT_THROW(env.step(out_of_range), std::invalid_argument);
  const std::array<int, 2> negative{-1, 0};
  EXPECT_THROW(env.step(negative), std::invalid_argument);
  AgentMatrix wrong_rows(3, 2);
  wrong_rows.setZero();
  EXPECT_THROW(env.step(ok, wrong_rows), std::invalid_argument);
  EXPECT_THROW(env.reset(1, -1), std::invalid_argument);
  EXPECT_NO_THROW(env.step(ok, AgentMatrix()));
}

TEST(MultiAgentEnv, SameSeedSameDrawsAndClonesAreIndependent) {
  ToyEnv a;
  ToyEnv b;
  a.reset(42);
  b.reset(42);
  EXPECT_EQ(a.draw, b.draw);
  std::unique_ptr<MultiAgentEnv> copy = a.clone();
  const std::array<int, 2> both{1, 1};
  a.step(both);
  EXPECT_EQ(a.last().step_index, 1);
  EXPECT_EQ(copy->last().step_index, 0);
  EXPECT_FLOAT_EQ(copy->last().observations(0, 0), 0);
  EXPECT_EQ(copy->spec(), a.spec());
}

}  // namespace
}  // namespace ssl::envs

namespace ssl::envs {
namespace {

// An env that declares its own ends and decision points (the soccer matches): step 1 clears
// agent 1's active flag, step 2 truncates on a time limit of its own, or aborts on a fault.
class SelfEndingEnv final : public MultiAgentEnv {
 public:
  explicit SelfEndingEnv(bool fault) : MultiAgentEnv(EnvSpec{"test/self_ending", 2, 1, 2, 0, 0, RewardKind::kTeam, 0, {}}), fault_(fault) {}
  std::unique_ptr<MultiAgentEnv> clone() const override { return std::make_unique<SelfEndingEnv>(*this); }

 private:
  void on_reset(TimeStep&) override {}
  void on_step(std::span<const int>, TimeStep& out) override {
    if (out.step_index == 0) out.active[1] = 0;
    if (out.step_index == 1) (fault_ ? out.aborted : out.truncated) = true;
  }
  bool fault_;
};

TEST(MultiAgentEnv, AnEnvMayTruncateAbortAndMarkAgentsInactive) {
  for (const bool fault : {false, true}) {
    SelfEndingEnv env(fault);
    const int actions[2] = {0, 0};
    const TimeStep& s0 = env.reset(1);
    EXPECT_EQ(s0.active, (std::vector<std::uint8_t>{1, 1}));
    const TimeStep& s1 = env.step(actions);
    EXPECT_EQ(s1.active, (std::vector<std::uint8_t>{1, 0}));
    EXPECT_FALSE(s1.done());
    const TimeStep& s2 = env.step(actions);
    EXPECT_EQ(s2.active, (std::vector<std::uint8_t>{1, 1})) << "active is reset at every step";
    EXPECT_TRUE(s2.truncated);
    EXPECT_FALSE(s2.terminated);
    EXPECT_EQ(s2.aborted, fault);
    EXPECT_FALSE(env.episode_running());
    env.reset(2);
    EXPECT_FALSE(env.last().truncated);
    EXPECT_FALSE(env.last().aborted);
  }
}

}  // namespace
}  // namespace ssl::envs
