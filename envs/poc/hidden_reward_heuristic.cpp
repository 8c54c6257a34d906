#include "envs/poc/hidden_reward_heuristic.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>

namespace ssl::envs::poc {

HiddenRewardHeuristic::HiddenRewardHeuristic(int grid_size, int num_agents)
    : size_(grid_size),
      num_agents_(num_agents),
      visited_(static_cast<std::size_t>(grid_size * grid_size), false),
      positions_(static_cast<std::size_t>(num_agents)),
      goals_(static_cast<std::size_t>(num_agents)),
      cell_taken_(static_cast<std::size_t>(grid_size * grid_size), false) {
  // The assignment marks agents in a 32-bit mask.
  if (num_agents < 1 || num_agents > 32 || grid_size < 1) {
    throw std::invalid_argument("HiddenRewardHeuristic: 1..32 agents on a positive grid");
  }
}

void HiddenRewardHeuristic::reset(std::uint64_t /*seed*/) {
  visited_.assign(visited_.size(), false);
  target_known_ = false;
}

std::unique_ptr<JointPolicy> HiddenRewardHeuristic::clone() const {
  return std::make_unique<HiddenRewardHeuristic>(*this);
}

void HiddenRewardHeuristic::act(const TimeStep& step, std::span<int> actions) {
  for (int i = 0; i < num_agents_; ++i) {
    const Cell c{static_cast<int>(step.observations(i, 1)), static_cast<int>(step.observations(i, 2))};
    positions_[static_cast<std::size_t>(i)] = c;
    if (step.observations(i, 0) > 0.5F) {
      target_known_ = true;
      target_ = c;
    }
    visited_[static_cast<std::size_t>(c.y * size_ + c.x)] = true;
  }
  if (target_known_) {
    for (int i = 0; i < num_agents_; ++i) {
      actions[static_cast<std::size_t>(i)] = step_toward(positions_[static_cast<std::size_t>(i)], target_, size_);
    }
    return;
  }
  // Greedy assignment: repeatedly take the closest (agent, unexplored cell) pair, so agents
  // fan out to different cells instead of chasing the same one.
  cell_taken_.assign(cell_taken_.size(), false);
  int assigned = 0;
  std::uint32_t agent_done = 0;  // bit i: agent i has a goal
  while (assigned < num_agents_) {
    int best = std::numeric_limits<int>::max();
    int best_agent = -1;
    Cell best_cell;
    for (int i = 0; i < num_agents_; ++i) {
      if ((agent_done >> i) & 1U) continue;
      for (int y = 0; y < size_; ++y) {
        for (int x = 0; x < size_; ++x) {
          const Cell c{x, y};
          const auto idx = static_cast<std::size_t>(y * size_ + x);
          if (visited_[idx] || cell_taken_[idx]) continue;
          const int d = torus_manhattan(positions_[static_cast<std::size_t>(i)], c, size_);
          if (d < best) {
            best = d;
            best_agent = i;
            best_cell = c;
          }
        }
      }
    }
    if (best_agent < 0) break;  // fewer unexplored cells than agents: the rest stay put below
    goals_[static_cast<std::size_t>(best_agent)] = best_cell;
    cell_taken_[static_cast<std::size_t>(best_cell.y * size_ + best_cell.x)] = true;
    agent_done |= 1U << best_agent;
    ++assigned;
  }
  for (int i = 0; i < num_agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    actions[k] = ((agent_done >> i) & 1U) ? explore_move(positions_[k], goals_[k]) : kStay;
  }
}

// A shortest-path step towards `goal` that, where two axes both shorten the path, passes
// through an unexplored cell.
int HiddenRewardHeuristic::explore_move(Cell from, Cell goal) const {
  const int dx = torus_delta(from.x, goal.x, size_);
  const int dy = torus_delta(from.y, goal.y, size_);
  if (dx != 0 && dy != 0) {
    const int ax = action_along_x(dx);
    if (!visited(moved(from, ax, size_))) return ax;
    return action_along_y(dy);
  }
  return step_toward(from, goal, size_);
}

}  // namespace ssl::envs::poc
