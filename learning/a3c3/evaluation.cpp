#include "learning/a3c3/evaluation.hpp"

#include <cmath>

#include "learning/a3c3/team_actor.hpp"
#include "learning/nn/aligned_vector.hpp"

namespace ssl::learning {

void summarize(EvaluationResult& r) {
  if (r.returns.empty()) return;
  double sum = 0.0;
  for (double x : r.returns) sum += x;
  r.mean = sum / static_cast<double>(r.returns.size());
  double sq = 0.0;
  for (double x : r.returns) sq += (x - r.mean) * (x - r.mean);
  r.stddev = std::sqrt(sq / static_cast<double>(r.returns.size()));
}

EvaluationResult evaluate_policy(const A3c3Model& model, const A3c3Config& config, std::span<const float> params,
                                 envs::MultiAgentEnv& env, int episodes, std::uint64_t seed, bool greedy) {
  const AlignedFloats local(params.begin(), params.end());  // a fixed alignment: see aligned_vector.hpp
  TeamActor actor(model, env.spec().num_agents, {config.comm_noise, config.delivery_failure, config.jumble});
  EvaluationResult result;
  for (int k = 0; k < episodes; ++k) {
    const std::uint64_t episode_seed = seed + static_cast<std::uint64_t>(k);
    Rng rng = Rng::derive(episode_seed, 0xe7a1);
    const envs::TimeStep* ts = &env.reset(episode_seed, model.comm_size());
    actor.begin_episode();
    double ret = 0.0;
    int steps = 0;
    while (true) {
      actor.act(local, *ts, rng, greedy, false);
      ts = &env.step(actor.actions());
      ret += static_cast<double>(ts->team_reward);
      ++steps;
      if (ts->done()) break;
      actor.deliver(*ts, rng);
    }
    result.returns.push_back(ret);
    result.steps.push_back(steps);
  }
  summarize(result);
  return result;
}

}  // namespace ssl::learning
