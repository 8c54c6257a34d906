#pragma once
// Plays whole episodes of a joint policy; the measure behind "the heuristic is the bar"
// (paper, POC results: average team reward over test runs).
#include <cstdint>
#include <vector>

#include "envs/api/joint_policy.hpp"
#include "envs/api/multi_agent_env.hpp"

namespace ssl::envs {

struct EpisodeResult {
  double episode_return = 0.0;  // sum of TimeStep::team_reward
  int steps = 0;
  bool terminated = false;
  bool truncated = false;
  std::vector<double> metrics;  // per EnvSpec::metric_names, summed over the episode
};

// One episode from env.reset(seed); the policy is reset with a seed derived from it.
EpisodeResult run_episode(MultiAgentEnv& env, JointPolicy& policy, std::uint64_t seed);

// Mean episode return over `episodes` episodes seeded first_seed, first_seed+1, ...
double mean_return(MultiAgentEnv& env, JointPolicy& policy, int episodes, std::uint64_t first_seed);

}  // namespace ssl::envs
