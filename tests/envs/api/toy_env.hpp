#pragma once
// A two-agent environment small enough to work by hand, for testing the base class:
// each agent's observation is the number of steps in which it chose action 1; the team is
// rewarded 1 per such choice; the episode ends when both have chosen 1 three times. The
// delivery map swaps the two agents, and on odd steps agent 1 hears no one.
#include "envs/api/multi_agent_env.hpp"

namespace ssl::envs::testing {

class ToyEnv final : public MultiAgentEnv {
 public:
  explicit ToyEnv(int max_steps = 0)
      : MultiAgentEnv(EnvSpec{"test/toy", 2, 1, 2, 2, 1, RewardKind::kTeam, max_steps, {"ones"}}) {}

  std::unique_ptr<MultiAgentEnv> clone() const override { return std::make_unique<ToyEnv>(*this); }

  int draw = 0;  // one draw from the env's generator at reset, to test seeding

 private:
  void on_reset(TimeStep& out) override {
    counts_[0] = counts_[1] = 0;
    draw = rng().uniform_int(1000);
    write(out, 0);
  }
  void on_step(std::span<const int> actions, TimeStep& out) override {
    int ones = 0;
    for (int i = 0; i < 2; ++i) {
      counts_[i] += actions[static_cast<std::size_t>(i)];
      ones += actions[static_cast<std::size_t>(i)];
    }
    out.rewards.setConstant(static_cast<float>(ones));
    out.metrics(0) = static_cast<float>(ones);
    out.terminated = counts_[0] >= 3 && counts_[1] >= 3;
    write(out, out.step_index + 1);
  }
  void write(TimeStep& out, int next_step) const {
    for (int i = 0; i < 2; ++i) {
      out.observations(i, 0) = static_cast<float>(counts_[i]);
      out.central_observations(i, 0) = static_cast<float>(counts_[0]);
      out.central_observations(i, 1) = static_cast<float>(counts_[1]);
    }
    out.delivery(0, 0) = 1;
    out.delivery(1, 0) = next_step % 2 == 1 ? kNoSender : 0;
  }

  int counts_[2] = {0, 0};
};

}  // namespace ssl::envs::testing
