#pragma once
// Scoring a policy over N test episodes (a3c3.md, "Decisions": evaluation of a checkpoint with
// greedy or sampled actions). Episode k is env.reset(seed + k)'s episode, so a score is
// reproducible and the same episodes can be given to a heuristic (envs::run_episode seeds the
// same way) for a like-for-like comparison.
#include <cstdint>
#include <span>
#include <vector>

#include "envs/api/multi_agent_env.hpp"
#include "learning/a3c3/a3c3_model.hpp"

namespace ssl::learning {

struct EvaluationResult {
  std::vector<double> returns;  // Σ team_reward of each episode
  std::vector<int> steps;
  // metrics[k][m]: episode k's sum of the env's counter EnvSpec::metric_names[m].
  std::vector<std::vector<double>> metrics;
  double mean = 0.0;
  double stddev = 0.0;  // population standard deviation over the episodes
};

EvaluationResult evaluate_policy(const A3c3Model& model, const A3c3Config& config, std::span<const float> params,
                                 envs::MultiAgentEnv& env, int episodes, std::uint64_t seed, bool greedy);

// Mean and population standard deviation of the returns.
void summarize(EvaluationResult& result);

struct MeanStd {
  double mean = 0.0;
  double stddev = 0.0;  // population
};
MeanStd mean_std(std::span<const double> values);

}  // namespace ssl::learning
