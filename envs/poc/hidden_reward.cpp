#include "envs/poc/hidden_reward.hpp"

#include <stdexcept>

#include "envs/api/message_routing.hpp"

namespace ssl::envs::poc {
namespace {

// Counters that say what a return is made of (the return alone mixes a late find with a slow
// gathering): 1 on the step the target is first stood on, and the agents on it after each step.
constexpr Eigen::Index kFound = 0;
constexpr Eigen::Index kOnTarget = 1;

EnvSpec make_spec(const HiddenRewardConfig& c) {
  EnvSpec spec;
  spec.name = "poc/hidden_reward";
  spec.observation_version = 1;
  spec.num_agents = c.num_agents;
  spec.observation_size = 3;                     // [on target, x, y]
  spec.num_actions = kNumGridActions;
  spec.central_observation_size = 3 * c.num_agents;  // N flags, then N (x, y)
  spec.num_senders = c.num_agents - 1;           // all-to-all
  spec.reward_kind = RewardKind::kPerAgent;      // spread_rewards (a3c3.md 1.3)
  spec.max_episode_steps = c.max_episode_steps;
  spec.metric_names = {"found", "on_target"};
  return spec;
}

// envs.md 3.1: never found, the last step is timer 15 (16 steps); found at timer f, the
// last is the first timer >= f + 7.5, i.e. f + 8 (9 steps counting the finding one).
bool is_last_step(const HiddenRewardState& s) {
  return s.found_at < 0 ? s.timer >= 15 : 2 * s.timer >= 2 * s.found_at + 15;
}

}  // namespace

HiddenReward::HiddenReward(const HiddenRewardConfig& config)
    : MultiAgentEnv(make_spec(config)),
      config_(config),
      delivery_(all_to_all_delivery(config.num_agents)) {
  if (config.grid_size < 1 || config.num_agents < 1) {
    throw std::invalid_argument("HiddenReward: grid_size and num_agents must be positive");
  }
  state_.agents.resize(static_cast<std::size_t>(config.num_agents));
}

std::unique_ptr<MultiAgentEnv> HiddenReward::clone() const {
  return std::make_unique<HiddenReward>(*this);
}

void HiddenReward::on_reset(TimeStep& out) {
  // envs.md 3.1: target and agents uniform, overlaps allowed; the target is drawn first.
  const int n = config_.grid_size;
  state_.target = Cell{rng().uniform_int(n), rng().uniform_int(n)};
  for (Cell& a : state_.agents) a = Cell{rng().uniform_int(n), rng().uniform_int(n)};
  state_.timer = 0;
  state_.found_at = -1;
  out.delivery = delivery_;
  write_observations(out);
}

void HiddenReward::on_step(std::span<const int> actions, TimeStep& out) {
  for (std::size_t i = 0; i < state_.agents.size(); ++i) {
    state_.agents[i] = moved(state_.agents[i], actions[i], config_.grid_size);
  }
  int on_target = 0;
  for (const Cell& a : state_.agents) on_target += a == state_.target ? 1 : 0;
  for (std::size_t i = 0; i < state_.agents.size(); ++i) {
    out.rewards(static_cast<Eigen::Index>(i)) =
        state_.agents[i] == state_.target ? static_cast<float>(on_target) : 0.0F;
  }
  if (on_target > 0 && state_.found_at < 0) {
    state_.found_at = state_.timer;
    out.metrics(kFound) = 1.0F;
  }
  out.metrics(kOnTarget) = static_cast<float>(on_target);
  out.terminated = is_last_step(state_);
  ++state_.timer;
  write_observations(out);
}

void HiddenReward::set_state(const HiddenRewardState& state) {
  if (!episode_running()) throw std::logic_error("HiddenReward::set_state: no episode running");
  if (state.agents.size() != state_.agents.size()) {
    throw std::invalid_argument("HiddenReward::set_state: wrong number of agents");
  }
  state_ = state;
  write_observations(current());
}

void HiddenReward::write_observations(TimeStep& out) const {
  const int n = config_.num_agents;
  for (int i = 0; i < n; ++i) {
    const Cell a = state_.agents[static_cast<std::size_t>(i)];
    const float flag = a == state_.target ? 1.0F : 0.0F;
    out.observations(i, 0) = flag;
    out.observations(i, 1) = static_cast<float>(a.x);
    out.observations(i, 2) = static_cast<float>(a.y);
    // The critic sees what the agents see, all of it, and not the target (envs.md 3.1).
    out.central_observations(0, i) = flag;
    out.central_observations(0, n + 2 * i) = static_cast<float>(a.x);
    out.central_observations(0, n + 2 * i + 1) = static_cast<float>(a.y);
  }
  for (int i = 1; i < n; ++i) out.central_observations.row(i) = out.central_observations.row(0);
}

}  // namespace ssl::envs::poc
