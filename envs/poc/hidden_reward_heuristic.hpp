#pragma once
// The centralized controller for Hidden Reward: sweep, then gather. Until someone stands on
// the target, agents are sent to distinct unexplored cells (nearest pairs first), so the
// team uncovers up to N new cells a step; once an on-target flag shows, every agent walks the
// shortest torus path to that cell and stays. It sees only the observations ([flag, x, y]
// per agent), never the target.
#include <vector>

#include "envs/api/joint_policy.hpp"
#include "envs/poc/grid.hpp"

namespace ssl::envs::poc {

class HiddenRewardHeuristic final : public JointPolicy {
 public:
  HiddenRewardHeuristic(int grid_size, int num_agents);

  void reset(std::uint64_t seed) override;
  void act(const TimeStep& step, std::span<int> actions) override;
  std::unique_ptr<JointPolicy> clone() const override;

 private:
  bool visited(Cell c) const { return visited_[static_cast<std::size_t>(c.y * size_ + c.x)]; }
  int explore_move(Cell from, Cell goal) const;

  int size_;
  int num_agents_;
  std::vector<bool> visited_;  // cells some agent has stood on without the flag showing
  bool target_known_ = false;
  Cell target_;
  // Scratch for the assignment, kept to avoid allocating per step.
  std::vector<Cell> positions_;
  std::vector<Cell> goals_;
  std::vector<bool> cell_taken_;
};

}  // namespace ssl::envs::poc
