#include "envs/poc/navigation_heuristic.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace ssl::envs::poc {

NavigationHeuristic::NavigationHeuristic(int grid_size, int num_agents)
    : size_(grid_size),
      num_agents_(num_agents),
      goal_of_agent_(static_cast<std::size_t>(num_agents)),
      agents_(static_cast<std::size_t>(num_agents)),
      landmarks_(static_cast<std::size_t>(num_agents)) {}

void NavigationHeuristic::reset(std::uint64_t /*seed*/) { assigned_ = false; }

std::unique_ptr<JointPolicy> NavigationHeuristic::clone() const {
  return std::make_unique<NavigationHeuristic>(*this);
}

std::vector<int> NavigationHeuristic::assign(const std::vector<Cell>& agents,
                                             const std::vector<Cell>& landmarks, int grid_size) {
  std::vector<int> perm(agents.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<int> best = perm;
  int best_max = std::numeric_limits<int>::max();
  int best_sum = std::numeric_limits<int>::max();
  do {
    int worst = 0;
    int sum = 0;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const int d = torus_manhattan(agents[i], landmarks[static_cast<std::size_t>(perm[i])], grid_size);
      worst = std::max(worst, d);
      sum += d;
    }
    if (worst < best_max || (worst == best_max && sum < best_sum)) {
      best_max = worst;
      best_sum = sum;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

void NavigationHeuristic::act(const TimeStep& step, std::span<int> actions) {
  for (int i = 0; i < num_agents_; ++i) {
    agents_[static_cast<std::size_t>(i)] =
        Cell{static_cast<int>(step.observations(i, 0)), static_cast<int>(step.observations(i, 1))};
  }
  if (!assigned_) {
    // Every agent sees the same landmark list; read it from agent 0.
    for (int l = 0; l < num_agents_; ++l) {
      landmarks_[static_cast<std::size_t>(l)] = Cell{static_cast<int>(step.observations(0, 2 + 2 * l)),
                                                     static_cast<int>(step.observations(0, 3 + 2 * l))};
    }
    goal_of_agent_ = assign(agents_, landmarks_, size_);
    assigned_ = true;
  }
  for (int i = 0; i < num_agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    actions[k] = step_toward(agents_[k], landmarks_[static_cast<std::size_t>(goal_of_agent_[k])], size_);
  }
}

}  // namespace ssl::envs::poc
