#pragma once
// Traffic Intersection (envs.md 3.4, the original's GymTraffic): cars on a grid of one-way
// roads (horizontal lanes drive +x, vertical +y) choose each step to stop or go; at an
// intersection a car goes straight (jumping the crossing cell) or turns onto the crossing
// road, as its random intent says. Rewards are per car; messages come only from the car
// before, the car after and the car waiting on the crossing road.
#include <cstdint>
#include <vector>

#include "envs/api/multi_agent_env.hpp"

namespace ssl::envs::poc {

struct TrafficConfig {
  int num_cars = 40;     // the launcher's 40, not the constructor's 10 (envs.md 3.4)
  int intersections = 6;  // per axis; with road_size 3 the map is 3*6+2 = 20 cells wide
  int max_episode_steps = 500;
  // a3c3.md Decision 12: the critic input with presence flags and each neighbour guarded
  // (default), or the original's raw ids and its guard bug (quirk 12).
  bool original_central_state = false;
};

struct TrafficCar {
  int x = 0;
  int y = 0;
  bool horizontal = true;  // drives +x on a horizontal lane, else +y on a vertical one
  bool turn = false;       // the intent for the next intersection
  friend bool operator==(const TrafficCar&, const TrafficCar&) = default;
};

struct TrafficState {
  std::vector<TrafficCar> cars;
};

class Traffic final : public MultiAgentEnv {
 public:
  static constexpr int kRoadSize = 3;
  static constexpr int kStop = 0;
  static constexpr int kGo = 1;
  // Delivery slots, the same as the raw neighbour ids (envs.md 3.4).
  static constexpr int kBefore = 0;
  static constexpr int kAfter = 1;
  static constexpr int kCrossing = 2;
  // Counters in TimeStep::metrics.
  static constexpr int kCollisions = 0;
  static constexpr int kStalls = 1;

  explicit Traffic(const TrafficConfig& config = {});

  const TrafficConfig& config() const { return config_; }
  const TrafficState& state() const { return state_; }
  void set_state(const TrafficState& state);
  int border() const { return border_; }  // cars at >= border in x or y have left the map

  // The lane index of car i: floor(i / (N / (2*intersections))) in floating point, which gives
  // 4,3,3,4,... cars for N = 40 (a3c3.md quirk 14, replicated).
  static int lane_of(int car, int num_cars, int intersections);

  std::unique_ptr<MultiAgentEnv> clone() const override;

 private:
  void on_reset(TimeStep& out) override;
  void on_step(std::span<const int> actions, TimeStep& out) override;
  void write_observations(TimeStep& out);

  bool in_map(int x, int y) const { return x >= 0 && y >= 0 && x < border_ && y < border_; }
  bool parked(const TrafficCar& c) const { return c.x >= border_ && c.y >= border_; }
  int car_at(int x, int y) const;  // the index of the car on that cell, or -1
  // Neighbours are looked up on the map only: queued or departed cars are nobody's neighbour.
  int neighbour_at(int x, int y) const {
    return in_map(x, y) ? grid_[static_cast<std::size_t>(y * border_ + x)] : -1;
  }
  void move_car(int i, int x, int y);

  TrafficConfig config_;
  int border_;
  TrafficState state_;
  // Car index per in-map cell, -1 when empty; kept in step with state_.cars.
  std::vector<int> grid_;
  // Scratch, kept to avoid allocating per step.
  std::vector<int> order_;
  std::vector<int> lane_next_;  // reset: the next free coordinate of each lane's queue
  std::vector<std::uint8_t> moved_;
};

}  // namespace ssl::envs::poc
