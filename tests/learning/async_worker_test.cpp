// The worker with an environment of asynchronous decisions (TimeStep::active) that ends in a
// fault (TimeStep::aborted), as the soccer matches do.
#include <gtest/gtest.h>

#include <cmath>

#include "learning/a3c3/worker.hpp"
#include "learning/nn/rng.hpp"

namespace ssl::learning {
namespace {

// Two agents; agent 1 decides only on even steps; the team is rewarded 1 per step; step
// `abort_at` fails (aborted, counted in the env's "faults" metric) and the episode is over.
class AsyncFaultEnv final : public envs::MultiAgentEnv {
 public:
  explicit AsyncFaultEnv(int abort_at)
      : MultiAgentEnv(envs::EnvSpec{"test/async_fault", 2, 3, 2, 4, 1, envs::RewardKind::kTeam, 0, {"faults"}}),
        abort_at_(abort_at) {}
  std::unique_ptr<envs::MultiAgentEnv> clone() const override { return std::make_unique<AsyncFaultEnv>(*this); }
  int steps_taken = 0;

 private:
  void on_reset(envs::TimeStep& out) override {
    steps_taken = 0;
    write(out, 0);
  }
  void on_step(std::span<const int>, envs::TimeStep& out) override {
    ++steps_taken;
    if (steps_taken == abort_at_) {
      out.aborted = true;
      out.metrics(0) = 1.0F;
      return;
    }
    out.rewards.setConstant(1.0F);
    out.active[1] = steps_taken % 2 == 0 ? 1 : 0;
    write(out, steps_taken);
  }
  void write(envs::TimeStep& out, int t) const {
    out.observations.setConstant(0.1F * static_cast<float>(t));
    out.central_observations.setConstant(0.05F * static_cast<float>(t));
    out.delivery(0, 0) = 1;
    out.delivery(1, 0) = 0;
  }
  int abort_at_;
};

TEST(AsyncWorker, TrainsThroughInactiveAgentsAndStopsAtAnAbortedStep) {
  for (const int abort_at : {1, 7, 26, 30}) {
    A3c3Config config;
    config.hidden1 = 8;
    config.hidden2 = 8;
    config.n_step = 25;
    auto env = std::make_unique<AsyncFaultEnv>(abort_at);
    const A3c3Model model({3, 4, 2, 1}, config);
    std::vector<float> initial(model.parameter_count());
    Rng rng(5);
    model.initialize<float>(rng, initial);
    SharedParameters global(initial, config.adam, SharingMode::kLocked);
    A3c3Worker worker(model, config, std::move(env), global, 0, 1);
    const EpisodeSummary s = worker.run_episode(0);
    EXPECT_EQ(s.steps, abort_at);
    EXPECT_TRUE(s.truncated);
    EXPECT_FALSE(s.terminated);
    EXPECT_DOUBLE_EQ(s.episode_return, abort_at - 1.0) << "the aborted step earns nothing";
    // One update per full segment of 25, plus the last partial one unless the abort left it empty.
    const int completed = abort_at - 1;
    EXPECT_EQ(s.updates, completed / 25 + (completed % 25 > 0 ? 1 : 0)) << "abort at " << abort_at;
    EXPECT_TRUE(std::isfinite(s.policy_loss));
    ASSERT_EQ(s.env_metrics.size(), 1u);
    EXPECT_EQ(s.env_metrics[0], 1.0) << "the env's counters, summed over the episode";
  }
}

}  // namespace
}  // namespace ssl::learning
