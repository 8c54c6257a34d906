#pragma once
// A memoryless controller for Hidden Reward, beside the sweep-and-gather heuristic: what a
// team can do that remembers nothing, as the A3C3 actor remembers nothing (a3c3.md §1.1). Every
// agent walks one fixed Hamiltonian cycle of the torus (along +x, stepping +y where x = -y mod
// n), so the team uncovers new cells without knowing which were seen; once an on-target flag
// shows, every other agent walks the shortest torus path to that cell. It reads only the
// current observations, or, with a message delay d, its own current observation and its
// teammates' observations of d steps before: A3C3 messages are computed from o_t and received
// at t+1 (a3c3.md §1.2), so d = 1 gives the rule exactly the information a learned actor has.
#include <vector>

#include "envs/api/joint_policy.hpp"
#include "envs/poc/grid.hpp"

namespace ssl::envs::poc {

// The cycle's next move from `c` on an n×n torus: +y where c.x = -c.y (mod n), else +x.
int cycle_sweep_move(Cell c, int size);

class HiddenRewardCycleSweep final : public JointPolicy {
 public:
  // message_delay: 0 (every agent reads every flag of this step) to kMaxMessageDelay.
  HiddenRewardCycleSweep(int grid_size, int num_agents, int message_delay = 0);
  static constexpr int kMaxMessageDelay = 16;

  void reset(std::uint64_t seed) override;
  void act(const TimeStep& step, std::span<int> actions) override;
  std::unique_ptr<JointPolicy> clone() const override;

 private:
  int size_;
  int num_agents_;
  int delay_;
  int steps_seen_ = 0;
  // The last delay_ observations [flag, x, y] of every agent, a ring indexed by step.
  std::vector<float> history_;
};

}  // namespace ssl::envs::poc
