#include "envs/api/multi_agent_env.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "envs/api/message_routing.hpp"

namespace ssl::envs {

MultiAgentEnv::MultiAgentEnv(EnvSpec spec) : spec_(std::move(spec)) {
  if (spec_.num_agents <= 0 || spec_.observation_size < 0 || spec_.num_actions <= 0 ||
      spec_.central_observation_size < 0 || spec_.num_senders < 0 || spec_.max_episode_steps < 0) {
    throw std::invalid_argument("MultiAgentEnv '" + spec_.name + "': inconsistent sizes in its spec");
  }
  const int n = spec_.num_agents;
  current_.observations.setZero(n, spec_.observation_size);
  current_.central_observations.setZero(n, spec_.central_observation_size);
  current_.rewards.setZero(n);
  current_.active.assign(static_cast<std::size_t>(n), 1);
  current_.delivery.setConstant(n, spec_.num_senders, kNoSender);
  current_.received_messages.setZero(n, 0);
  current_.metrics.setZero(static_cast<Eigen::Index>(spec_.metric_names.size()));
}

const TimeStep& MultiAgentEnv::reset(std::uint64_t seed, int message_size) {
  if (message_size < 0) throw std::invalid_argument("reset: message_size must be >= 0");
  rng_.seed_with(seed);
  current_.rewards.setZero();
  current_.metrics.setZero();
  current_.team_reward = 0.0F;
  current_.terminated = false;
  current_.truncated = false;
  current_.aborted = false;
  current_.duration = 1.0F;
  std::fill(current_.active.begin(), current_.active.end(), std::uint8_t{1});
  current_.step_index = 0;
  current_.delivery.setConstant(kNoSender);
  on_reset(current_);
  // a3c3.md 1.2 step 5: nothing has been sent before step 0.
  current_.received_messages.setZero(spec_.num_agents, spec_.num_senders * message_size);
  running_ = true;
  return current_;
}

const TimeStep& MultiAgentEnv::step(std::span<const int> actions, const AgentMatrix& messages) {
  if (messages.cols() > 0 && messages.rows() != spec_.num_agents) {
    throw std::invalid_argument("step '" + spec_.name + "': messages have " +
                                std::to_string(messages.rows()) + " rows for " +
                                std::to_string(spec_.num_agents) + " agents");
  }
  check_actions(actions);
  begin_step();
  on_step(actions, current_);
  return finish_step(&messages);
}

const TimeStep& MultiAgentEnv::step(std::span<const int> actions) {
  check_actions(actions);
  begin_step();
  on_step(actions, current_);
  return finish_step(nullptr);
}

void MultiAgentEnv::check_actions(std::span<const int> actions) const {
  if (!running_) {
    throw std::logic_error("step '" + spec_.name + "': no episode running (call reset first)");
  }
  if (actions.size() != static_cast<std::size_t>(spec_.num_agents)) {
    throw std::invalid_argument("step '" + spec_.name + "': " + std::to_string(actions.size()) +
                                " actions for " + std::to_string(spec_.num_agents) + " agents");
  }
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (actions[i] < 0 || actions[i] >= spec_.num_actions) {
      throw std::invalid_argument("step '" + spec_.name + "': action " +
                                  std::to_string(actions[i]) + " of agent " + std::to_string(i) +
                                  " outside 0.." + std::to_string(spec_.num_actions - 1));
    }
  }
}

void MultiAgentEnv::begin_step() {
  // Cleared here rather than by each env, so an env writes only what its step produces.
  current_.rewards.setZero();
  current_.metrics.setZero();
  current_.terminated = false;
  current_.truncated = false;
  current_.aborted = false;
  current_.duration = 1.0F;
  std::fill(current_.active.begin(), current_.active.end(), std::uint8_t{1});
}

const TimeStep& MultiAgentEnv::finish_step(const AgentMatrix* messages) {
  ++current_.step_index;
  current_.team_reward = spec_.reward_kind == RewardKind::kPerAgent ? current_.rewards.sum()
                                                                     : current_.rewards(0);
  current_.truncated = !current_.terminated &&
                       (current_.truncated || (spec_.max_episode_steps > 0 && current_.step_index >= spec_.max_episode_steps));
  if (current_.aborted) current_.truncated = true;
  if (messages != nullptr && messages->cols() > 0) {
    route_messages(current_.delivery, *messages, current_.received_messages);
  } else {
    current_.received_messages.resize(spec_.num_agents, 0);
  }
  running_ = !current_.done();
  return current_;
}

}  // namespace ssl::envs
