#pragma once
// A controller that picks the joint action of the whole team: the paper's baselines are
// centralized controllers with access to all agents' observations (paper, section on the POC
// results). A policy reads TimeStep::observations and TimeStep::delivery (the neighbourhood
// agents could talk over), never the critic's central_observations.
#include <cstdint>
#include <memory>
#include <span>

#include "envs/api/time_step.hpp"

namespace ssl::envs {

class JointPolicy {
 public:
  virtual ~JointPolicy() = default;
  JointPolicy& operator=(const JointPolicy&) = delete;

  // Called at the start of every episode, with a seed for the policy's own draws.
  virtual void reset(std::uint64_t seed) = 0;
  // Writes one action per agent for the state in `step`.
  virtual void act(const TimeStep& step, std::span<int> actions) = 0;
  virtual std::unique_ptr<JointPolicy> clone() const = 0;

 protected:
  JointPolicy() = default;
  JointPolicy(const JointPolicy&) = default;
};

}  // namespace ssl::envs
