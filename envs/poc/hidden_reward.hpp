#pragma once
// Hidden Reward (envs.md 3.1, the original's GymBlindGroupUp): agents on a small torus look
// for a target cell they cannot see; an agent standing on it earns the number of agents
// standing on it. Found or not, the episode is short, so finding it fast and gathering
// there is the task.
#include <vector>

#include "envs/api/multi_agent_env.hpp"
#include "envs/poc/grid.hpp"

namespace ssl::envs::poc {

struct HiddenRewardConfig {
  int grid_size = 5;
  int num_agents = 4;  // the launcher's 4, not the constructor's 11 (envs.md 3.1)
  int max_episode_steps = 500;
};

struct HiddenRewardState {
  Cell target;
  std::vector<Cell> agents;
  int timer = 0;     // steps taken, counted as the original does (checked before ++)
  int found_at = -1;  // the timer at which the target was first stood on, -1 until then
};

class HiddenReward final : public MultiAgentEnv {
 public:
  explicit HiddenReward(const HiddenRewardConfig& config = {});

  const HiddenRewardConfig& config() const { return config_; }
  const HiddenRewardState& state() const { return state_; }
  // Replaces the state of the running episode (after reset) and rewrites its observations.
  void set_state(const HiddenRewardState& state);

  std::unique_ptr<MultiAgentEnv> clone() const override;

 private:
  void on_reset(TimeStep& out) override;
  void on_step(std::span<const int> actions, TimeStep& out) override;
  void write_observations(TimeStep& out) const;

  HiddenRewardConfig config_;
  HiddenRewardState state_;
  DeliveryMap delivery_;  // all-to-all, built once
};

}  // namespace ssl::envs::poc
