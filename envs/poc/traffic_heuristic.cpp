#include "envs/poc/traffic_heuristic.hpp"

#include "envs/poc/traffic.hpp"

namespace ssl::envs::poc {

TrafficHeuristic::TrafficHeuristic(int num_cars, bool queue_aware)
    : num_cars_(num_cars), queue_aware_(queue_aware), plan_(static_cast<std::size_t>(num_cars)) {}

void TrafficHeuristic::reset(std::uint64_t /*seed*/) {}

std::unique_ptr<JointPolicy> TrafficHeuristic::clone() const {
  return std::make_unique<TrafficHeuristic>(*this);
}

// Whether `car` will go and get through this step. A car's "after" neighbour is always
// processed before it (it is further along, larger x+y), so it moves first or not at all;
// the recursion follows "after" links, which only lead forward, and the crossing link only
// from a straight car to a turning one, never back.
bool TrafficHeuristic::moves(const TimeStep& step, int car) {
  Plan& plan = plan_[static_cast<std::size_t>(car)];
  if (plan == Plan::kMoves) return true;
  if (plan == Plan::kStays || plan == Plan::kDeciding) return false;
  plan = Plan::kDeciding;
  bool go = true;
  const bool straight = step.observations(car, 0) < 0.0F;
  const int crossing = step.delivery(car, Traffic::kCrossing);
  if (crossing >= 0 && straight && step.observations(crossing, 0) > 0.0F) {
    // The original rule: the turning car has priority.
    go = !queue_aware_ ? false : !moves(step, crossing);
  }
  const int after = step.delivery(car, Traffic::kAfter);
  if (go && queue_aware_ && after >= 0 && !moves(step, after)) go = false;
  plan_[static_cast<std::size_t>(car)] = go ? Plan::kMoves : Plan::kStays;
  return go;
}

void TrafficHeuristic::act(const TimeStep& step, std::span<int> actions) {
  std::fill(plan_.begin(), plan_.end(), Plan::kUnknown);
  for (int i = 0; i < num_cars_; ++i) {
    actions[static_cast<std::size_t>(i)] = moves(step, i) ? Traffic::kGo : Traffic::kStop;
  }
}

}  // namespace ssl::envs::poc
