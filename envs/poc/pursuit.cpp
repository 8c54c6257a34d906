#include "envs/poc/pursuit.hpp"

#include <algorithm>
#include <stdexcept>

#include "envs/api/message_routing.hpp"
#include "envs/poc/pursuit_prey.hpp"

namespace ssl::envs::poc {
namespace {

EnvSpec make_spec(const PursuitConfig& c) {
  EnvSpec spec;
  spec.name = "poc/pursuit";
  spec.observation_version = 1;
  spec.num_agents = c.num_predators;
  spec.observation_size = c.window * c.window * 2 + 2;
  spec.num_actions = kNumGridActions;
  spec.central_observation_size = 2 * c.num_predators + 2 * c.num_prey;
  spec.num_senders = c.num_predators - 1;
  spec.reward_kind = RewardKind::kTeam;
  spec.max_episode_steps = c.max_episode_steps;
  spec.metric_names = {"time_chasing", "captures", "collisions"};
  return spec;
}

constexpr float kStepReward = -0.5F;
constexpr float kCaptureReward = 1.0F;
constexpr float kCollisionReward = -0.5F;

bool holds(const std::vector<Cell>& cells, Cell c) {
  return std::find(cells.begin(), cells.end(), c) != cells.end();
}

// Whether another entry than `self` of `cells` is at cells[self].
bool shared(const std::vector<Cell>& cells, std::size_t self) {
  for (std::size_t j = 0; j < cells.size(); ++j) {
    if (j != self && cells[j] == cells[self]) return true;
  }
  return false;
}

}  // namespace

Pursuit::Pursuit(const PursuitConfig& config)
    : MultiAgentEnv(make_spec(config)),
      config_(config),
      delivery_(all_to_all_delivery(config.num_predators)),
      predator_grid_(static_cast<std::size_t>(config.grid_size * config.grid_size)),
      prey_grid_(predator_grid_.size()) {
  if (config.grid_size < 1 || config.num_predators < 1 || config.num_prey < 1 ||
      config.window < 1 || config.window % 2 == 0 || config.window > config.grid_size ||
      config.num_predators + config.num_prey >= config.grid_size * config.grid_size) {
    throw std::invalid_argument("Pursuit: inconsistent grid, window or team sizes");
  }
  state_.predators.resize(static_cast<std::size_t>(config.num_predators));
  state_.prey.reserve(static_cast<std::size_t>(config.num_prey));
}

std::unique_ptr<MultiAgentEnv> Pursuit::clone() const { return std::make_unique<Pursuit>(*this); }

bool Pursuit::occupied(Cell c) const { return holds(state_.predators, c) || holds(state_.prey, c); }

Cell Pursuit::random_free_cell() {
  const int n = config_.grid_size;
  for (;;) {
    const Cell c{rng().uniform_int(n), rng().uniform_int(n)};
    if (!occupied(c)) return c;
  }
}

void Pursuit::on_reset(TimeStep& out) {
  // envs.md 3.3: predators on distinct cells, then prey on distinct cells off the predators.
  const int n = config_.grid_size;
  state_.prey.clear();
  for (std::size_t i = 0; i < state_.predators.size(); ++i) {
    Cell c;
    do {
      c = Cell{rng().uniform_int(n), rng().uniform_int(n)};
    } while (std::find(state_.predators.begin(), state_.predators.begin() + static_cast<std::ptrdiff_t>(i), c) !=
             state_.predators.begin() + static_cast<std::ptrdiff_t>(i));
    state_.predators[i] = c;
  }
  for (int i = 0; i < config_.num_prey; ++i) state_.prey.push_back(random_free_cell());
  out.delivery = delivery_;
  write_observations(out);
}

void Pursuit::on_step(std::span<const int> actions, TimeStep& out) {
  const int n = config_.grid_size;
  float reward = kStepReward;
  float captures = 0.0F;
  float collisions = 0.0F;
  // 1. Every predator moves.
  for (std::size_t i = 0; i < state_.predators.size(); ++i) {
    state_.predators[i] = moved(state_.predators[i], actions[i], n);
  }
  // 2. In index order: a predator on a prey eats it; a predator sharing its cell with another
  //    is teleported to a free cell (so k stacked predators cost 0.5*(k-1)).
  for (std::size_t i = 0; i < state_.predators.size(); ++i) {
    const auto eaten = std::find(state_.prey.begin(), state_.prey.end(), state_.predators[i]);
    if (eaten != state_.prey.end()) {
      state_.prey.erase(eaten);
      reward += kCaptureReward;
      captures += 1.0F;
    }
    if (shared(state_.predators, i)) {
      state_.predators[i] = random_free_cell();
      reward += kCollisionReward;
      collisions += 1.0F;
    }
  }
  // 3. Terminal is decided before the prey move (a3c3.md quirk 16, replicated): a last prey
  //    that walks into a predator ends the episode one step (and -0.5) later.
  out.terminated = state_.prey.empty();
  // 4. Every prey flees one cell.
  for (Cell& p : state_.prey) p = prey_move(p, state_.predators, n, rng());
  // 5. A prey that stepped onto a predator is caught; then prey sharing a cell with another
  //    prey are teleported, in index order, to free cells.
  for (std::size_t i = 0; i < state_.prey.size();) {
    if (holds(state_.predators, state_.prey[i])) {
      state_.prey.erase(state_.prey.begin() + static_cast<std::ptrdiff_t>(i));
      reward += kCaptureReward;
      captures += 1.0F;
    } else {
      ++i;
    }
  }
  for (std::size_t i = 0; i < state_.prey.size(); ++i) {
    if (shared(state_.prey, i)) state_.prey[i] = random_free_cell();
  }
  out.rewards.setConstant(reward);
  out.metrics(kCaptures) = captures;
  out.metrics(kCollisions) = collisions;
  write_observations(out);
  out.metrics(kTimeChasing) =
      state_.prey.size() <= 2 && prey_in_some_window() ? 1.0F : 0.0F;
}

bool Pursuit::prey_in_some_window() const {
  const int h = config_.window / 2;
  for (const Cell& q : state_.prey) {
    for (const Cell& p : state_.predators) {
      if (std::abs(torus_delta(p.x, q.x, config_.grid_size)) <= h &&
          std::abs(torus_delta(p.y, q.y, config_.grid_size)) <= h) {
        return true;
      }
    }
  }
  return false;
}

void Pursuit::set_state(const PursuitState& state) {
  if (!episode_running()) throw std::logic_error("Pursuit::set_state: no episode running");
  if (state.predators.size() != state_.predators.size() ||
      state.prey.size() > static_cast<std::size_t>(config_.num_prey)) {
    throw std::invalid_argument("Pursuit::set_state: wrong number of predators or prey");
  }
  state_.predators = state.predators;
  state_.prey.assign(state.prey.begin(), state.prey.end());
  write_observations(current());
}

void Pursuit::write_observations(TimeStep& out) {
  const int n = config_.grid_size;
  const int w = config_.window;
  const int h = w / 2;
  std::fill(predator_grid_.begin(), predator_grid_.end(), std::uint8_t{0});
  std::fill(prey_grid_.begin(), prey_grid_.end(), std::uint8_t{0});
  for (const Cell& p : state_.predators) predator_grid_[static_cast<std::size_t>(p.y * n + p.x)] = 1;
  for (const Cell& q : state_.prey) prey_grid_[static_cast<std::size_t>(q.y * n + q.x)] = 1;
  const int np = config_.num_predators;
  for (int i = 0; i < np; ++i) {
    const Cell p = state_.predators[static_cast<std::size_t>(i)];
    // x-major, then y, then channel (envs.md 3.3); channel 0 includes the predator itself.
    int k = 0;
    for (int ox = -h; ox <= h; ++ox) {
      for (int oy = -h; oy <= h; ++oy) {
        const auto cell = static_cast<std::size_t>(wrap(p.y + oy, n) * n + wrap(p.x + ox, n));
        out.observations(i, k++) = predator_grid_[cell];
        out.observations(i, k++) = prey_grid_[cell];
      }
    }
    out.observations(i, k++) = static_cast<float>(p.x - n / 2);
    out.observations(i, k) = static_cast<float>(p.y - n / 2);
    out.central_observations(0, 2 * i) = static_cast<float>(p.x);
    out.central_observations(0, 2 * i + 1) = static_cast<float>(p.y);
  }
  // The remaining prey, shifted left, then (-1, -1) for each one caught (envs.md 3.3).
  for (int j = 0; j < config_.num_prey; ++j) {
    const bool alive = j < static_cast<int>(state_.prey.size());
    const Cell q = alive ? state_.prey[static_cast<std::size_t>(j)] : Cell{-1, -1};
    out.central_observations(0, 2 * np + 2 * j) = static_cast<float>(q.x);
    out.central_observations(0, 2 * np + 2 * j + 1) = static_cast<float>(q.y);
  }
  for (int i = 1; i < np; ++i) out.central_observations.row(i) = out.central_observations.row(0);
}

}  // namespace ssl::envs::poc
