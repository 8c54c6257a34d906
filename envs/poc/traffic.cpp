#include "envs/poc/traffic.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ssl::envs::poc {
namespace {

constexpr float kDefaultReward = 0.1F;
constexpr float kStopReward = -0.5F;
constexpr float kBlockedReward = -1.0F;
constexpr float kBlockedStraightReward = -10.0F;
constexpr float kBlockedTurnReward = -5.0F;

EnvSpec make_spec(const TrafficConfig& c) {
  EnvSpec spec;
  spec.name = "poc/traffic";
  spec.observation_version = 1;
  spec.num_agents = c.num_cars;
  spec.observation_size = 4;  // [turn*2-1, before, after, crossing] as presence flags
  spec.num_actions = 2;
  spec.central_observation_size = 7;
  spec.num_senders = 3;
  spec.reward_kind = RewardKind::kPerAgent;
  spec.max_episode_steps = c.max_episode_steps;
  spec.metric_names = {"collisions", "stalls"};
  return spec;
}

// Coordinates along a lane that are crossings: 2, 5, 8, ... (and, through the same test,
// the map border 20 and the virtual -1, so that x = 19 is an approach to a phantom
// crossing, a3c3.md quirk 13).
bool is_crossing(int along) {
  const int m = along % Traffic::kRoadSize;
  return (m < 0 ? m + Traffic::kRoadSize : m) == 2;
}

float turn_sign(bool turn) { return turn ? 1.0F : -1.0F; }
float presence(int id) { return id >= 0 ? 1.0F : -1.0F; }

}  // namespace

int Traffic::lane_of(int car, int num_cars, int intersections) {
  const double per_lane = static_cast<double>(num_cars) / (2.0 * intersections);
  return static_cast<int>(std::floor(car / per_lane));
}

Traffic::Traffic(const TrafficConfig& config)
    : MultiAgentEnv(make_spec(config)),
      config_(config),
      border_(kRoadSize * config.intersections + 2),
      grid_(static_cast<std::size_t>(border_ * border_), -1),
      order_(static_cast<std::size_t>(config.num_cars)),
      lane_next_(static_cast<std::size_t>(2 * config.intersections), 0),
      moved_(static_cast<std::size_t>(config.num_cars)) {
  if (config.num_cars < 1 || config.intersections < 1) {
    throw std::invalid_argument("Traffic: num_cars and intersections must be positive");
  }
  state_.cars.resize(static_cast<std::size_t>(config.num_cars));
}

std::unique_ptr<MultiAgentEnv> Traffic::clone() const { return std::make_unique<Traffic>(*this); }

int Traffic::car_at(int x, int y) const {
  if (in_map(x, y)) return grid_[static_cast<std::size_t>(y * border_ + x)];
  // Off the map only the queues before the edge and the cars just past it live; few.
  for (std::size_t i = 0; i < state_.cars.size(); ++i) {
    const TrafficCar& c = state_.cars[i];
    if (c.x == x && c.y == y && !parked(c)) return static_cast<int>(i);
  }
  return -1;
}

void Traffic::move_car(int i, int x, int y) {
  TrafficCar& c = state_.cars[static_cast<std::size_t>(i)];
  if (in_map(c.x, c.y)) grid_[static_cast<std::size_t>(c.y * border_ + c.x)] = -1;
  c.x = x;
  c.y = y;
  if (in_map(x, y)) grid_[static_cast<std::size_t>(y * border_ + x)] = i;
}

void Traffic::on_reset(TimeStep& out) {
  // envs.md 3.4: each lane's cars queue from coordinate 0 backwards, with a geometric gap
  // (one cell, plus one more while a draw exceeds 0.5). Per car, in index order, its intent
  // is drawn, then the gap behind it.
  const int lanes = 2 * config_.intersections;
  std::vector<int>& next = lane_next_;  // kept, so that a reset does not allocate
  std::fill(next.begin(), next.end(), 0);
  for (int i = 0; i < config_.num_cars; ++i) {
    const int lane = std::min(lane_of(i, config_.num_cars, config_.intersections), lanes - 1);
    TrafficCar& c = state_.cars[static_cast<std::size_t>(i)];
    int& along = next[static_cast<std::size_t>(lane)];
    c.horizontal = lane < config_.intersections;
    const int road = 2 + kRoadSize * (c.horizontal ? lane : lane - config_.intersections);
    c.x = c.horizontal ? along : road;
    c.y = c.horizontal ? road : along;
    c.turn = rng().uniform_int(2) == 1;
    along -= 1;
    while (rng().uniform01() > 0.5) along -= 1;
  }
  std::fill(grid_.begin(), grid_.end(), -1);
  for (int i = 0; i < config_.num_cars; ++i) {
    const TrafficCar& c = state_.cars[static_cast<std::size_t>(i)];
    if (in_map(c.x, c.y)) grid_[static_cast<std::size_t>(c.y * border_ + c.x)] = i;
  }
  write_observations(out);
}

void Traffic::on_step(std::span<const int> actions, TimeStep& out) {
  // envs.md 3.4: the episode ends when, as a step starts, every car has left (both
  // coordinates >= border, i.e. parked).
  out.terminated = std::all_of(state_.cars.begin(), state_.cars.end(),
                               [this](const TrafficCar& c) { return parked(c); });
  // Front-most first (by -(x+y), ties in index order), so a car that moves frees or takes a
  // cell before the cars behind it decide.
  // std::sort with the index as tie-break is that stable order without stable_sort's buffer
  // (an allocation every step).
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [this](int a, int b) {
    const TrafficCar& ca = state_.cars[static_cast<std::size_t>(a)];
    const TrafficCar& cb = state_.cars[static_cast<std::size_t>(b)];
    const int ka = ca.x + ca.y, kb = cb.x + cb.y;
    return ka != kb ? ka > kb : a < b;
  });
  std::fill(moved_.begin(), moved_.end(), std::uint8_t{0});
  float collisions = 0.0F;
  float stalls = 0.0F;
  for (int i : order_) {
    const auto k = static_cast<std::size_t>(i);
    TrafficCar& c = state_.cars[k];
    // Every car, entered, waiting or gone, earns the default; a stop or a blocked move replaces
    // it (the original assigns the penalty, so a stop is -0.5, not 0.1 - 0.5).
    float r = kDefaultReward;
    if (c.x >= border_ || c.y >= border_) {
      c.x = border_;
      c.y = border_;
      out.rewards(i) = r;
      continue;
    }
    const int along = c.horizontal ? c.x : c.y;
    const int fx = c.horizontal ? 1 : 0;  // one cell forward
    const int fy = c.horizontal ? 0 : 1;
    const bool approach = is_crossing(along + 1);
    if (along <= 0) {
      // Not yet on the road proper: it rolls forward when it can, whatever it chose.
      if (car_at(c.x + fx, c.y + fy) < 0) {
        move_car(i, c.x + fx, c.y + fy);
        moved_[k] = 1;
      }
    } else if (actions[k] == kStop) {
      r = kStopReward;
      if (approach) stalls += 1.0F;
    } else if (!approach) {
      if (car_at(c.x + fx, c.y + fy) < 0) {
        move_car(i, c.x + fx, c.y + fy);
        moved_[k] = 1;
      } else {
        r = kBlockedReward;
      }
    } else {
      // Straight jumps the crossing cell; a turn lands diagonally, just past the crossing on
      // the other road, and the car then drives along that road.
      const int tx = c.turn ? c.x + 1 : c.x + 2 * fx;
      const int ty = c.turn ? c.y + 1 : c.y + 2 * fy;
      const int blocker = car_at(tx, ty);
      if (blocker >= 0) {
        r = c.turn ? kBlockedTurnReward : kBlockedStraightReward;
        if (moved_[static_cast<std::size_t>(blocker)] != 0) collisions += 1.0F;
      } else {
        move_car(i, tx, ty);
        moved_[k] = 1;
        if (c.turn) c.horizontal = !c.horizontal;
        c.turn = rng().uniform_int(2) == 1;  // a new intent after every crossing passed
      }
    }
    out.rewards(i) = r;
  }
  out.metrics(kCollisions) = collisions;
  out.metrics(kStalls) = stalls;
  write_observations(out);
}

void Traffic::set_state(const TrafficState& state) {
  if (!episode_running()) throw std::logic_error("Traffic::set_state: no episode running");
  if (state.cars.size() != state_.cars.size()) {
    throw std::invalid_argument("Traffic::set_state: wrong number of cars");
  }
  state_ = state;
  std::fill(grid_.begin(), grid_.end(), -1);
  for (std::size_t i = 0; i < state_.cars.size(); ++i) {
    const TrafficCar& c = state_.cars[i];
    if (in_map(c.x, c.y)) grid_[static_cast<std::size_t>(c.y * border_ + c.x)] = static_cast<int>(i);
  }
  write_observations(current());
}

void Traffic::write_observations(TimeStep& out) {
  const int n = config_.num_cars;
  const auto turn_of = [this, n](int id) {
    // The original's lookup with id -1 reads the last car (quirk 12).
    return turn_sign(state_.cars[static_cast<std::size_t>(id >= 0 ? id : n - 1)].turn);
  };
  for (int i = 0; i < n; ++i) {
    const TrafficCar& c = state_.cars[static_cast<std::size_t>(i)];
    int before = -1;
    int after = -1;
    int crossing = -1;
    const bool seen = in_map(c.x, c.y);
    if (seen) {
      const int fx = c.horizontal ? 1 : 0;
      const int fy = c.horizontal ? 0 : 1;
      const int along = c.horizontal ? c.x : c.y;
      // Just past a crossing the car before is two cells back: the crossing cell is empty.
      const int back = is_crossing(along - 1) ? 2 : 1;
      before = neighbour_at(c.x - back * fx, c.y - back * fy);
      if (is_crossing(along + 1)) {
        after = c.turn ? neighbour_at(c.x + 1, c.y + 1) : neighbour_at(c.x + 2 * fx, c.y + 2 * fy);
        // The approach cell of the other road at the same crossing.
        crossing = c.horizontal ? neighbour_at(c.x + 1, c.y - 1) : neighbour_at(c.x - 1, c.y + 1);
      } else {
        after = neighbour_at(c.x + fx, c.y + fy);
      }
    }
    // The worker's view (envs.md 3.4): ids become presence flags; cars off the map see
    // [0, -1, -1, -1].
    out.observations(i, 0) = seen ? turn_sign(c.turn) : 0.0F;
    out.observations(i, 1) = presence(before);
    out.observations(i, 2) = presence(after);
    out.observations(i, 3) = presence(crossing);
    out.delivery(i, kBefore) = before;
    out.delivery(i, kAfter) = after;
    out.delivery(i, kCrossing) = crossing;
    auto central = out.central_observations.row(i);
    central(0) = out.observations(i, 0);
    if (config_.original_central_state) {
      // Raw ids as numbers; the three turn flags read only when "before" exists.
      const bool guard = before >= 0;
      central(1) = static_cast<float>(before);
      central(2) = guard ? turn_of(before) : 0.0F;
      central(3) = static_cast<float>(after);
      central(4) = guard ? turn_of(after) : 0.0F;
      central(5) = static_cast<float>(crossing);
      central(6) = guard ? turn_of(crossing) : 0.0F;
    } else {
      central(1) = presence(before);
      central(2) = before >= 0 ? turn_of(before) : 0.0F;
      central(3) = presence(after);
      central(4) = after >= 0 ? turn_of(after) : 0.0F;
      central(5) = presence(crossing);
      central(6) = crossing >= 0 ? turn_of(crossing) : 0.0F;
    }
  }
}

}  // namespace ssl::envs::poc
