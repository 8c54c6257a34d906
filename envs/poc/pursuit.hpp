#pragma once
// Predator/Prey, also called Pursuit (envs.md 3.3, the original's GymPursuit): predators that
// see a small window around themselves hunt prey that flee the nearest predator, on a torus.
// One team reward: -0.5 a step, +1 a capture, -0.5 a predator collision.
#include <cstdint>
#include <vector>

#include "envs/api/multi_agent_env.hpp"
#include "envs/poc/grid.hpp"

namespace ssl::envs::poc {

struct PursuitConfig {
  int grid_size = 17;
  int num_predators = 4;
  int num_prey = 4;
  // The original's obs_radius=5 is the window's width, so the half-width is 2 (envs.md 3.3).
  int window = 5;
  // The worker's cap: 500 in LocalThreads, 100 in the Distributed script (envs.md 3.3).
  int max_episode_steps = 500;
};

struct PursuitState {
  std::vector<Cell> predators;
  std::vector<Cell> prey;  // the remaining ones; a capture shifts the rest left
};

class Pursuit final : public MultiAgentEnv {
 public:
  // Counters in TimeStep::metrics.
  static constexpr int kTimeChasing = 0;  // envs.md 3.3: a prey in a window, <= 2 prey left
  static constexpr int kCaptures = 1;
  static constexpr int kCollisions = 2;

  explicit Pursuit(const PursuitConfig& config = {});

  const PursuitConfig& config() const { return config_; }
  const PursuitState& state() const { return state_; }
  void set_state(const PursuitState& state);

  std::unique_ptr<MultiAgentEnv> clone() const override;

 private:
  void on_reset(TimeStep& out) override;
  void on_step(std::span<const int> actions, TimeStep& out) override;
  void write_observations(TimeStep& out);
  bool occupied(Cell c) const;
  Cell random_free_cell();
  bool prey_in_some_window() const;

  PursuitConfig config_;
  PursuitState state_;
  DeliveryMap delivery_;
  // Per-cell counts, rebuilt for the observations (kept to avoid allocating per step).
  std::vector<std::uint8_t> predator_grid_;
  std::vector<std::uint8_t> prey_grid_;
};

}  // namespace ssl::envs::poc
