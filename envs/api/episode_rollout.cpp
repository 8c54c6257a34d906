#include "envs/api/episode_rollout.hpp"

#include <stdexcept>

namespace ssl::envs {

EpisodeResult run_episode(MultiAgentEnv& env, JointPolicy& policy, std::uint64_t seed) {
  const EnvSpec& spec = env.spec();
  // A fixed odd offset keeps the policy's stream apart from the env's for the same seed.
  policy.reset(seed ^ 0x5bd1e9955bd1e995ULL);
  EpisodeResult result;
  result.metrics.assign(spec.metric_names.size(), 0.0);
  std::vector<int> actions(static_cast<std::size_t>(spec.num_agents), 0);
  const TimeStep* step = &env.reset(seed);
  while (!step->done()) {
    policy.act(*step, actions);
    step = &env.step(actions);
    result.episode_return += step->team_reward;
    for (std::size_t m = 0; m < result.metrics.size(); ++m) {
      result.metrics[m] += step->metrics(static_cast<Eigen::Index>(m));
    }
    if (spec.max_episode_steps == 0 && step->step_index > 1'000'000) {
      throw std::runtime_error("run_episode '" + spec.name + "': no end after 1e6 steps");
    }
  }
  result.steps = step->step_index;
  result.terminated = step->terminated;
  result.truncated = step->truncated;
  return result;
}

double mean_return(MultiAgentEnv& env, JointPolicy& policy, int episodes, std::uint64_t first_seed) {
  if (episodes <= 0) throw std::invalid_argument("mean_return: episodes must be positive");
  double total = 0.0;
  for (int e = 0; e < episodes; ++e) {
    total += run_episode(env, policy, first_seed + static_cast<std::uint64_t>(e)).episode_return;
  }
  return total / episodes;
}

}  // namespace ssl::envs
