#pragma once
// Uniformly random actions for every agent: the floor any controller must beat.
#include "envs/api/joint_policy.hpp"
#include "envs/api/rng.hpp"

namespace ssl::envs {

class RandomPolicy final : public JointPolicy {
 public:
  explicit RandomPolicy(int num_actions) : num_actions_(num_actions) {}

  void reset(std::uint64_t seed) override { rng_.seed_with(seed); }
  void act(const TimeStep& step, std::span<int> actions) override;
  std::unique_ptr<JointPolicy> clone() const override;

 private:
  int num_actions_;
  Rng rng_;
};

}  // namespace ssl::envs
