#pragma once
// One asynchronous A3C3 worker (a3c3.md §1.2-1.5): it owns an environment instance and a local
// copy of the parameters, acts for all agents of the team at once with that frozen copy, and at
// every n-step boundary computes the per-agent gradients on it, applies them to the shared
// global parameters, and re-syncs. Everything random in an episode (the env's reset, action
// sampling, channel noise and failures) is drawn from seeds derived from (run seed, worker,
// episode index), so an episode is a pure function of the global parameters it starts from:
// a single-worker run is bit-reproducible and resumes identically from a checkpoint taken
// between episodes.
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "envs/api/multi_agent_env.hpp"
#include "learning/a3c3/a3c3_net.hpp"
#include "learning/a3c3/segment.hpp"
#include "learning/a3c3/team_actor.hpp"
#include "learning/optim/shared_parameters.hpp"

namespace ssl::learning {

// Up to kMaxEnvMetrics sums, in EnvSpec::metric_names order.
inline constexpr std::size_t kMaxEnvMetrics = 16;
struct EnvMetricSums {
  std::array<double, kMaxEnvMetrics> values{};
  std::size_t count = 0;

  void reset(std::size_t n) {
    count = std::min(n, kMaxEnvMetrics);
    values.fill(0.0);
  }
  std::size_t size() const { return count; }
  double& operator[](std::size_t i) { return values[i]; }
  double operator[](std::size_t i) const { return values[i]; }
  const double* begin() const { return values.data(); }
  const double* end() const { return values.data() + count; }
};

struct EpisodeSummary {
  double episode_return = 0.0;  // Σ TimeStep::team_reward (a3c3.md §1.3, logged reward)
  int steps = 0;
  bool terminated = false;
  bool truncated = false;
  int updates = 0;  // segments trained
  // Sums over the episode's segments and agents.
  double policy_loss = 0.0;
  double value_loss = 0.0;
  double entropy = 0.0;
  double comm_loss = 0.0;
  double mean_value = 0.0;  // mean V at acting time over the episode's agent-steps
  // The env's own counters (EnvSpec::metric_names, e.g. a match's server restarts), summed over
  // the episode's steps. Fixed capacity: an episode of training allocates nothing.
  EnvMetricSums env_metrics;
};

// The seeds of episode `episode` of worker `worker` in a run seeded `seed`.
std::uint64_t episode_env_seed(std::uint64_t seed, int worker, std::int64_t episode);
Rng episode_rng(std::uint64_t seed, int worker, std::int64_t episode);

class A3c3Worker {
 public:
  A3c3Worker(const A3c3Model& model, const A3c3Config& config, std::unique_ptr<envs::MultiAgentEnv> env,
             SharedParameters& global, int worker_id, std::uint64_t seed);

  int id() const { return id_; }
  const envs::MultiAgentEnv& env() const { return *env_; }

  // Plays and trains one episode, `run_env_steps` into the run (which sets the entropy weight
  // when it is annealed). Throws TrainingDiverged (before applying anything) when a loss or
  // gradient is not finite.
  EpisodeSummary run_episode(std::int64_t episode, std::int64_t run_env_steps = 0);

 private:
  void record(int t, const envs::TimeStep& ts);
  void update(EpisodeSummary& summary, std::int64_t episode, int step);
  void apply(std::span<float> grad, ParamRange range, const char* what, int agent, std::int64_t episode, int step);

  A3c3Model model_;
  const A3c3Config schedule_;  // as given
  A3c3Config config_;          // as given, with this episode's entropy weight
  std::unique_ptr<envs::MultiAgentEnv> env_;
  SharedParameters& global_;
  int id_;
  std::uint64_t seed_;
  int agents_;
  AlignedFloats local_;
  AlignedFloats grad_;
  AlignedFloats pooled_;
  TeamActor actor_;
  A3c3Net<float> learner_;
  Segment<float> segment_;
  std::vector<Mat<float>> message_grads_;
  std::vector<Mat<float>> credit_;
  std::vector<int> credit_counts_;
};

}  // namespace ssl::learning
