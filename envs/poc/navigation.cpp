#include "envs/poc/navigation.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "envs/api/message_routing.hpp"

namespace ssl::envs::poc {
namespace {

EnvSpec make_spec(const NavigationConfig& c) {
  EnvSpec spec;
  spec.name = "poc/navigation";
  spec.observation_version = 1;
  spec.num_agents = c.num_agents;
  spec.observation_size = 2 + 2 * c.num_agents;  // own (x, y), then every landmark
  spec.num_actions = kNumGridActions;
  spec.central_observation_size = 4 * c.num_agents;  // all agents, then all landmarks
  spec.num_senders = c.num_agents - 1;
  spec.reward_kind = RewardKind::kTeam;
  spec.max_episode_steps = c.max_episode_steps;
  return spec;
}

bool contains(std::span<const Cell> cells, Cell c) {
  return std::find(cells.begin(), cells.end(), c) != cells.end();
}

}  // namespace

Navigation::Navigation(const NavigationConfig& config)
    : MultiAgentEnv(make_spec(config)),
      config_(config),
      delivery_(all_to_all_delivery(config.num_agents)) {
  // Landmarks, agents and the previous agents must all fit as distinct cells.
  if (config.grid_size < 1 || config.num_agents < 1 ||
      3 * config.num_agents > config.grid_size * config.grid_size) {
    throw std::invalid_argument("Navigation: the grid is too small for the agents and landmarks");
  }
  const auto n = static_cast<std::size_t>(config.num_agents);
  state_.agents.resize(n);
  state_.landmarks.resize(n);
  previous_agents_.resize(n);
}

std::unique_ptr<MultiAgentEnv> Navigation::clone() const {
  return std::make_unique<Navigation>(*this);
}

Cell Navigation::draw_cell(std::span<const Cell> avoid_a, std::span<const Cell> avoid_b,
                           std::span<const Cell> avoid_c) {
  const int n = config_.grid_size;
  for (;;) {
    const Cell c{rng().uniform_int(n), rng().uniform_int(n)};
    if (!contains(avoid_a, c) && !contains(avoid_b, c) && !contains(avoid_c, c)) return c;
  }
}

void Navigation::on_reset(TimeStep& out) {
  // envs.md 3.2: landmarks are distinct; agents are distinct, off the landmarks, and - the
  // original's reset not clearing the old positions first (quirk 18, replicated) - off the
  // cells the agents held when the previous episode ended. A fresh env has no previous cells.
  std::span<const Cell> previous;
  if (started_) {
    previous_agents_ = state_.agents;
    previous = previous_agents_;
  }
  started_ = true;
  const std::span<const Cell> landmarks = state_.landmarks;
  const std::span<const Cell> agents = state_.agents;
  for (std::size_t i = 0; i < state_.landmarks.size(); ++i) {
    state_.landmarks[i] = draw_cell(landmarks.first(i), {}, {});
  }
  for (std::size_t i = 0; i < state_.agents.size(); ++i) {
    state_.agents[i] = draw_cell(landmarks, agents.first(i), previous);
  }
  state_.timer = 0;
  out.delivery = delivery_;
  write_observations(out);
}

double Navigation::coverage_reward(const NavigationState& state, int grid_size) {
  const double half = grid_size / 2.0;  // the original's 7.5 on its 15x15 map
  double total = 0.0;
  for (const Cell& l : state.landmarks) {
    int d_min = std::numeric_limits<int>::max();
    for (const Cell& a : state.agents) d_min = std::min(d_min, manhattan(l, a));
    total += (half - d_min) / half;
  }
  return total;
}

void Navigation::on_step(std::span<const int> actions, TimeStep& out) {
  for (std::size_t i = 0; i < state_.agents.size(); ++i) {
    state_.agents[i] = moved(state_.agents[i], actions[i], config_.grid_size);
  }
  // envs.md 3.2: the end comes at timer 30 (checked before the increment, so 31 steps) or
  // when every landmark is covered (the reward then equals N exactly); the reward is paid
  // only on that last step.
  bool all_covered = true;
  for (const Cell& l : state_.landmarks) {
    all_covered = all_covered && contains(state_.agents, l);
  }
  out.terminated = state_.timer >= 30 || all_covered;
  if (out.terminated) {
    out.rewards.setConstant(static_cast<float>(coverage_reward(state_, config_.grid_size)));
  }
  ++state_.timer;
  write_observations(out);
}

void Navigation::set_state(const NavigationState& state) {
  if (!episode_running()) throw std::logic_error("Navigation::set_state: no episode running");
  if (state.agents.size() != state_.agents.size() ||
      state.landmarks.size() != state_.landmarks.size()) {
    throw std::invalid_argument("Navigation::set_state: wrong number of agents or landmarks");
  }
  state_ = state;
  write_observations(current());
}

void Navigation::write_observations(TimeStep& out) const {
  const int n = config_.num_agents;
  for (int i = 0; i < n; ++i) {
    const Cell a = state_.agents[static_cast<std::size_t>(i)];
    const Cell l = state_.landmarks[static_cast<std::size_t>(i)];
    out.central_observations(0, 2 * i) = static_cast<float>(a.x);
    out.central_observations(0, 2 * i + 1) = static_cast<float>(a.y);
    out.central_observations(0, 2 * n + 2 * i) = static_cast<float>(l.x);
    out.central_observations(0, 2 * n + 2 * i + 1) = static_cast<float>(l.y);
  }
  for (int i = 0; i < n; ++i) {
    out.observations.row(i).head(2) = out.central_observations.row(0).segment(2 * i, 2);
    out.observations.row(i).tail(2 * n) = out.central_observations.row(0).tail(2 * n);
    if (i > 0) out.central_observations.row(i) = out.central_observations.row(0);
  }
}

}  // namespace ssl::envs::poc
