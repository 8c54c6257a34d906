#pragma once
// The centralized controller for Navigation: an assignment. At the start of an episode every
// agent is given its own landmark so that the longest torus walk is as short as possible (then
// the total walk); each agent then walks there and waits. Every landmark is then covered
// within 2*(size/2) steps, before the 31-step limit, so the episode ends with the full reward
// N (envs.md 3.2). Reads only the observations: own (x, y) and the landmarks.
#include <vector>

#include "envs/api/joint_policy.hpp"
#include "envs/poc/grid.hpp"

namespace ssl::envs::poc {

class NavigationHeuristic final : public JointPolicy {
 public:
  NavigationHeuristic(int grid_size, int num_agents);

  void reset(std::uint64_t seed) override;
  void act(const TimeStep& step, std::span<int> actions) override;
  std::unique_ptr<JointPolicy> clone() const override;

  // The landmark index of every agent, minimizing the longest then the total torus distance
  // (exhaustive over permutations; N is small).
  static std::vector<int> assign(const std::vector<Cell>& agents, const std::vector<Cell>& landmarks,
                                 int grid_size);

 private:
  int size_;
  int num_agents_;
  bool assigned_ = false;
  std::vector<int> goal_of_agent_;
  std::vector<Cell> agents_;
  std::vector<Cell> landmarks_;
};

}  // namespace ssl::envs::poc
