// Faults in a running match: each is detected, truncates the episode with the in-flight
// transition discarded, replaces the server through the pool, and the next episode runs.
#include <signal.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "ssl_gym/match/match_env.hpp"
#include "tests/ssl_gym/match_helpers.hpp"

namespace ssl::gym {
namespace {

using testing::kStand;
using testing::quick;

enum class Fault { kKill, kStop, kDrop };

void inject(MatchEnv& env, Fault f) {
  switch (f) {
    case Fault::kKill: ASSERT_EQ(::kill(env.server_pid(), SIGKILL), 0); break;
    case Fault::kStop: ASSERT_EQ(::kill(env.server_pid(), SIGSTOP), 0); break;
    case Fault::kDrop: env.session()->drop_connection(1); break;
  }
}

void fault_truncates_and_the_next_episode_runs(Fault fault, const char* what) {
  MatchEnv env(quick(passing_task(), 60.0));
  const std::vector<int> actions{kStand, 4, kStand};
  const envs::TimeStep* ts = &env.reset(1);
  for (int k = 0; k < 2; ++k) ASSERT_FALSE(env.step(actions).done());
  const pid_t before = env.server_pid();
  const Eigen::MatrixXf obs_before = env.last().observations;
  const int active_before = env.last().active[0] + env.last().active[1] + env.last().active[2];
  inject(env, fault);
  const auto t0 = std::chrono::steady_clock::now();
  ts = &env.step(actions);
  const double detect_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: detected and the server replaced in %.2f s (%s)\n", what, detect_s, env.last_fault().c_str());
  EXPECT_TRUE(ts->aborted);
  EXPECT_TRUE(ts->truncated);
  EXPECT_FALSE(ts->terminated);
  EXPECT_EQ(ts->team_reward, 0.0F);
  EXPECT_TRUE(ts->observations.isApprox(obs_before)) << "the observations the actions were chosen from";
  EXPECT_LT(detect_s, 5.0);
  // At least the injected fault; on a loaded machine a server slow past the receive deadline
  // also counts as hung and is replaced, so the counts are bounds, and they must agree.
  EXPECT_GE(env.restarts(), 1);
  EXPECT_EQ(env.faults(), env.restarts());
  EXPECT_GE(env.discarded_transitions(), active_before);
  EXPECT_GE(ts->metrics(4), 1.0F) << "restarts";
  EXPECT_GE(ts->metrics(5), static_cast<float>(active_before)) << "discarded_transitions";
  EXPECT_NE(env.server_pid(), before);
  const int restarts_after_fault = env.restarts();

  ts = &env.reset(2);
  EXPECT_FALSE(ts->done());
  for (int k = 0; k < 2; ++k) {
    ts = &env.step(actions);
    if (ts->aborted) std::printf("  a further step aborted: %s\n", env.last_fault().c_str());
  }
  EXPECT_LE(env.restarts(), restarts_after_fault + 1) << "the replaced server keeps running";
}

TEST(MatchFaults, KilledServer) { fault_truncates_and_the_next_episode_runs(Fault::kKill, "kill -9"); }
TEST(MatchFaults, StoppedServer) { fault_truncates_and_the_next_episode_runs(Fault::kStop, "SIGSTOP"); }
TEST(MatchFaults, DroppedAgentConnection) {
  fault_truncates_and_the_next_episode_runs(Fault::kDrop, "dropped connection");
}

}  // namespace
}  // namespace ssl::gym
