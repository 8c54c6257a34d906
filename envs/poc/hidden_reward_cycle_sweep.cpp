#include "envs/poc/hidden_reward_cycle_sweep.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

namespace ssl::envs::poc {

int cycle_sweep_move(Cell c, int size) {
  return c.x == wrap(-c.y, size) ? action_along_y(1) : action_along_x(1);
}

HiddenRewardCycleSweep::HiddenRewardCycleSweep(int grid_size, int num_agents, int message_delay)
    : size_(grid_size), num_agents_(num_agents), delay_(message_delay) {
  if (grid_size < 1 || num_agents < 1) throw std::invalid_argument("HiddenRewardCycleSweep: empty grid or team");
  if (message_delay < 0 || message_delay > kMaxMessageDelay) {
    throw std::invalid_argument("HiddenRewardCycleSweep: message delay " + std::to_string(message_delay) +
                                " outside 0.." + std::to_string(kMaxMessageDelay));
  }
  history_.assign(static_cast<std::size_t>(std::max(delay_, 1) * num_agents * 3), 0.0F);
}

void HiddenRewardCycleSweep::reset(std::uint64_t /*seed*/) { steps_seen_ = 0; }

std::unique_ptr<JointPolicy> HiddenRewardCycleSweep::clone() const {
  return std::make_unique<HiddenRewardCycleSweep>(*this);
}

void HiddenRewardCycleSweep::act(const TimeStep& step, std::span<int> actions) {
  auto cell = [&step](int i) {
    return Cell{static_cast<int>(step.observations(i, 1)), static_cast<int>(step.observations(i, 2))};
  };
  // The slot of the step delay_ steps back, which this step's observations then overwrite.
  const auto ring = static_cast<std::size_t>(delay_ > 0 ? steps_seen_ % delay_ : 0);
  const auto old = [&](int j, int k) {
    return history_[(ring * static_cast<std::size_t>(num_agents_) + static_cast<std::size_t>(j)) * 3 +
                    static_cast<std::size_t>(k)];
  };
  const bool have_old = delay_ > 0 && steps_seen_ >= delay_;
  std::optional<Cell> shared;  // a flag every agent reads (no delay)
  for (int i = 0; i < num_agents_ && !shared && delay_ == 0; ++i) {
    if (step.observations(i, 0) > 0.5F) shared = cell(i);
  }
  for (int i = 0; i < num_agents_; ++i) {
    const Cell c = cell(i);
    std::optional<Cell> target = shared;
    if (delay_ > 0) {
      if (step.observations(i, 0) > 0.5F) target = c;  // an agent knows its own flag at once
      for (int j = 0; j < num_agents_ && !target && have_old; ++j) {
        if (j != i && old(j, 0) > 0.5F) target = Cell{static_cast<int>(old(j, 1)), static_cast<int>(old(j, 2))};
      }
    }
    actions[static_cast<std::size_t>(i)] =
        target ? (c == *target ? kStay : step_toward(c, *target, size_)) : cycle_sweep_move(c, size_);
  }
  if (delay_ > 0) {
    for (int j = 0; j < num_agents_; ++j) {
      for (int k = 0; k < 3; ++k) {
        history_[(ring * static_cast<std::size_t>(num_agents_) + static_cast<std::size_t>(j)) * 3 +
                 static_cast<std::size_t>(k)] = step.observations(j, k);
      }
    }
  }
  ++steps_seen_;
}

}  // namespace ssl::envs::poc
