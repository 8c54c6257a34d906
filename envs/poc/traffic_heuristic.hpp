#pragma once
// The centralized controller for Traffic: the original's hand-made rule (envs.md 5), the
// baseline the paper compares with. A car going straight that has a turning car waiting on the
// crossing road stops, so turning cars have priority; every other car goes.
// `queue_aware` (the env parameter queue_aware_heuristic) adds a look down the queue: a car
// stops rather than drive into a car that will not move this step (front-most cars move first,
// envs.md 3.4), which trades a -1 or -10 for a -0.5. That uses what the other cars do in the
// same step, which no car can know (a message arrives a step late), so it bounds what a
// decentralized team could reach rather than being its baseline.
#include <cstdint>
#include <vector>

#include "envs/api/joint_policy.hpp"

namespace ssl::envs::poc {

class TrafficHeuristic final : public JointPolicy {
 public:
  explicit TrafficHeuristic(int num_cars, bool queue_aware = false);

  void reset(std::uint64_t seed) override;
  void act(const TimeStep& step, std::span<int> actions) override;
  std::unique_ptr<JointPolicy> clone() const override;

 private:
  enum class Plan : std::uint8_t { kUnknown, kDeciding, kMoves, kStays };
  bool moves(const TimeStep& step, int car);

  int num_cars_;
  bool queue_aware_;
  std::vector<Plan> plan_;  // per car, this step
};

}  // namespace ssl::envs::poc
