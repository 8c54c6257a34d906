#pragma once
// Navigation (envs.md 3.2, the original's GymNavigation): N agents on a torus must cover N
// landmarks they all see; they do not see each other. The only reward comes at the end and
// scores every landmark by its nearest agent.
#include <span>
#include <vector>

#include "envs/api/multi_agent_env.hpp"
#include "envs/poc/grid.hpp"

namespace ssl::envs::poc {

struct NavigationConfig {
  int grid_size = 15;
  int num_agents = 2;  // the launcher's 2, not the constructor's 4 (envs.md 3.2)
  int max_episode_steps = 500;
};

struct NavigationState {
  std::vector<Cell> agents;
  std::vector<Cell> landmarks;
  int timer = 0;
};

class Navigation final : public MultiAgentEnv {
 public:
  explicit Navigation(const NavigationConfig& config = {});

  const NavigationConfig& config() const { return config_; }
  const NavigationState& state() const { return state_; }
  void set_state(const NavigationState& state);

  // The terminal reward of a placement (envs.md 3.2): the sum over landmarks of
  // (size/2 - d)/(size/2), d the non-wrapped Manhattan distance to the nearest agent.
  static double coverage_reward(const NavigationState& state, int grid_size);

  std::unique_ptr<MultiAgentEnv> clone() const override;

 private:
  void on_reset(TimeStep& out) override;
  void on_step(std::span<const int> actions, TimeStep& out) override;
  void write_observations(TimeStep& out) const;
  // A uniform cell in none of the three lists (rejection sampling, as the original draws).
  Cell draw_cell(std::span<const Cell> avoid_a, std::span<const Cell> avoid_b,
                 std::span<const Cell> avoid_c);

  NavigationConfig config_;
  NavigationState state_;
  DeliveryMap delivery_;
  // Where the agents stood when the episode before ended (envs.md 3.2 / a3c3.md quirk 18).
  std::vector<Cell> previous_agents_;
  bool started_ = false;  // an episode was reset before, so previous_agents_ applies
};

}  // namespace ssl::envs::poc
