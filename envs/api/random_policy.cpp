#include "envs/api/random_policy.hpp"

namespace ssl::envs {

void RandomPolicy::act(const TimeStep& /*step*/, std::span<int> actions) {
  for (int& a : actions) a = rng_.uniform_int(num_actions_);
}

std::unique_ptr<JointPolicy> RandomPolicy::clone() const {
  return std::make_unique<RandomPolicy>(*this);
}

}  // namespace ssl::envs
