#include "learning/a3c3/evaluation.hpp"

#include <cmath>

#include "learning/a3c3/team_actor.hpp"
#include "learning/nn/aligned_vector.hpp"

namespace ssl::learning {

MeanStd mean_std(std::span<const double> values) {
  MeanStd m;
  if (values.empty()) return m;
  double sum = 0.0;
  for (double x : values) sum += x;
  m.mean = sum / static_cast<double>(values.size());
  double sq = 0.0;
  for (double x : values) sq += (x - m.mean) * (x - m.mean);
  m.stddev = std::sqrt(sq / static_cast<double>(values.size()));
  return m;
}

void summarize(EvaluationResult& r) {
  if (r.returns.empty()) return;
  const MeanStd m = mean_std(r.returns);
  r.mean = m.mean;
  r.stddev = m.stddev;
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
    std::vector<double> metrics(env.spec().metric_names.size(), 0.0);
    while (true) {
      actor.act(local, *ts, rng, greedy, false);
      ts = &env.step(actor.actions());
      ret += static_cast<double>(ts->team_reward);
      for (std::size_t m = 0; m < metrics.size(); ++m) metrics[m] += ts->metrics(static_cast<Eigen::Index>(m));
      ++steps;
      if (ts->done()) break;
      actor.deliver(*ts, rng);
    }
    result.returns.push_back(ret);
    result.steps.push_back(steps);
    result.metrics.push_back(std::move(metrics));
  }
  summarize(result);
  return result;
}

}  // namespace ssl::learning
