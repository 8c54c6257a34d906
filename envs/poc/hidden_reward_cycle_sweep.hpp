#pragma once
// A memoryless controller for Hidden Reward, beside the sweep-and-gather heuristic: what a
// team can do that remembers nothing, as the A3C3 actor remembers nothing (a3c3.md §1.1). Every
// agent walks one fixed Hamiltonian cycle of the torus (along +x, stepping +y where x = -y mod
// n), so the team uncovers new cells without knowing which were seen; once an on-target flag
// shows, every other agent walks the shortest torus path to that cell. It reads only the
// current observations.
#include "envs/api/joint_policy.hpp"
#include "envs/poc/grid.hpp"

namespace ssl::envs::poc {

// The cycle's next move from `c` on an n×n torus: +y where c.x = -c.y (mod n), else +x.
int cycle_sweep_move(Cell c, int size);

class HiddenRewardCycleSweep final : public JointPolicy {
 public:
  HiddenRewardCycleSweep(int grid_size, int num_agents);

  void reset(std::uint64_t seed) override;
  void act(const TimeStep& step, std::span<int> actions) override;
  std::unique_ptr<JointPolicy> clone() const override;

 private:
  int size_;
  int num_agents_;
};

}  // namespace ssl::envs::poc
