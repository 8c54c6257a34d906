#include "envs/poc/hidden_reward_cycle_sweep.hpp"

#include <optional>
#include <stdexcept>

namespace ssl::envs::poc {

int cycle_sweep_move(Cell c, int size) {
  return c.x == wrap(-c.y, size) ? action_along_y(1) : action_along_x(1);
}

HiddenRewardCycleSweep::HiddenRewardCycleSweep(int grid_size, int num_agents)
    : size_(grid_size), num_agents_(num_agents) {
  if (grid_size < 1 || num_agents < 1) throw std::invalid_argument("HiddenRewardCycleSweep: empty grid or team");
}

void HiddenRewardCycleSweep::reset(std::uint64_t /*seed*/) {}

std::unique_ptr<JointPolicy> HiddenRewardCycleSweep::clone() const {
  return std::make_unique<HiddenRewardCycleSweep>(*this);
}

void HiddenRewardCycleSweep::act(const TimeStep& step, std::span<int> actions) {
  auto cell = [&step](int i) {
    return Cell{static_cast<int>(step.observations(i, 1)), static_cast<int>(step.observations(i, 2))};
  };
  std::optional<Cell> target;
  for (int i = 0; i < num_agents_ && !target; ++i) {
    if (step.observations(i, 0) > 0.5F) target = cell(i);
  }
  for (int i = 0; i < num_agents_; ++i) {
    const Cell c = cell(i);
    actions[static_cast<std::size_t>(i)] =
        target ? (c == *target ? kStay : step_toward(c, *target, size_)) : cycle_sweep_move(c, size_);
  }
}

}  // namespace ssl::envs::poc
