// The hand-written controllers are the bar A3C3 must reach (paper, POC results), so they
// must be clearly better than chance: mean team return over 200 seeded episodes each.
#include <gtest/gtest.h>

#include <array>

#include "envs/api/env_error.hpp"
#include "envs/api/episode_rollout.hpp"
#include "envs/api/random_policy.hpp"
#include "envs/poc/hidden_reward.hpp"
#include "envs/poc/hidden_reward_cycle_sweep.hpp"
#include "envs/poc/navigation_heuristic.hpp"
#include "envs/poc/poc_registry.hpp"
#include "envs/poc/pursuit.hpp"
#include "envs/poc/traffic_heuristic.hpp"

namespace ssl::envs::poc {
namespace {

constexpr int kEpisodes = 200;
constexpr std::uint64_t kFirstSeed = 1000;

struct Means {
  double heuristic;
  double random;
};

Means compare(const std::string& name) {
  const EnvRegistry registry = poc_registry();
  auto env = registry.make(name);
  auto heuristic = registry.make_heuristic(name);
  RandomPolicy random(env->spec().num_actions);
  return {mean_return(*env, *heuristic, kEpisodes, kFirstSeed),
          mean_return(*env, random, kEpisodes, kFirstSeed)};
}

TEST(Heuristics, HiddenRewardSweepAndGather) {
  const Means m = compare("poc/hidden_reward");
  // Gathering all 4 agents pays 16 a step; chance finds the target alone, late.
  EXPECT_GT(m.heuristic, 80.0);
  EXPECT_LT(m.random, 10.0);
}

// The memoryless sweep's moves form one cycle through every cell of the torus, for any size.
TEST(Heuristics, CycleSweepVisitsEveryCellOnce) {
  for (int n : {1, 2, 5, 7}) {
    std::vector<int> seen(static_cast<std::size_t>(n * n), 0);
    Cell c{0, 0};
    for (int k = 0; k < n * n; ++k) {
      ++seen[static_cast<std::size_t>(c.y * n + c.x)];
      c = moved(c, cycle_sweep_move(c, n), n);
    }
    EXPECT_EQ(c, (Cell{0, 0})) << n;
    for (int v : seen) EXPECT_EQ(v, 1) << n;
  }
}

// Without memory the team does well, but not as well as the sweep that remembers what it saw.
TEST(Heuristics, HiddenRewardMemorylessSweepTrailsTheOneWithMemory) {
  const EnvRegistry registry = poc_registry();
  auto env = registry.make("poc/hidden_reward");
  EnvParams p;
  p.set("memoryless_heuristic", true);
  auto sweep = registry.make_heuristic("poc/hidden_reward", p);
  auto memory = registry.make_heuristic("poc/hidden_reward");
  const double memoryless = mean_return(*env, *sweep, kEpisodes, kFirstSeed);
  const double with_memory = mean_return(*env, *memory, kEpisodes, kFirstSeed);
  EXPECT_GT(memoryless, 80.0);
  EXPECT_LT(memoryless, with_memory);
}

// With a message delay of 1 a teammate's flag reaches the others one step late, as an A3C3
// message does; the agent on the target knows its own flag at once.
TEST(Heuristics, DelayedSweepReadsTeammatesFlagsOneStepLate) {
  HiddenReward env;
  HiddenRewardCycleSweep now(5, 4, 0);
  HiddenRewardCycleSweep late(5, 4, 1);
  now.reset(0);
  late.reset(0);
  env.reset(1);
  // Agent 0 stands on the target; agent 1 is two cells to its +x side, where the sweep goes +x.
  env.set_state({Cell{2, 2}, {Cell{2, 2}, Cell{4, 2}, Cell{0, 0}, Cell{1, 3}}, 1, 0});
  std::array<int, 4> a_now{}, a_late{};
  now.act(env.last(), a_now);
  late.act(env.last(), a_late);
  EXPECT_EQ(a_now[0], kStay);
  EXPECT_EQ(a_late[0], kStay);
  EXPECT_EQ(a_now[1], action_along_x(-1));              // walks back to the flag
  EXPECT_EQ(a_late[1], cycle_sweep_move(Cell{4, 2}, 5));  // has not heard of it yet
  env.step(a_late);
  late.act(env.last(), a_late);
  const Cell one = env.state().agents[1];
  EXPECT_EQ(a_late[1], step_toward(one, Cell{2, 2}, 5));  // the flag of the last step arrived
}

TEST(Heuristics, HiddenRewardDelayedSweepScoresBelowTheUndelayedOne) {
  const EnvRegistry registry = poc_registry();
  auto env = registry.make("poc/hidden_reward");
  EnvParams p;
  p.set("memoryless_heuristic", true);
  auto undelayed = registry.make_heuristic("poc/hidden_reward", p);
  p.set("memoryless_message_delay", 1);
  auto delayed = registry.make_heuristic("poc/hidden_reward", p);
  const double with_delay = mean_return(*env, *delayed, kEpisodes, kFirstSeed);
  EXPECT_GT(with_delay, 80.0);
  EXPECT_LT(with_delay, mean_return(*env, *undelayed, kEpisodes, kFirstSeed));
  // The delay is an option of the memoryless sweep alone.
  EnvParams bad;
  bad.set("memoryless_message_delay", 1);
  EXPECT_THROW(registry.make_heuristic("poc/hidden_reward", bad), EnvError);
  EXPECT_THROW(HiddenRewardCycleSweep(5, 4, -1), std::invalid_argument);
}

TEST(Heuristics, NavigationAssignmentCoversEveryLandmarkEveryTime) {
  const EnvRegistry registry = poc_registry();
  auto env = registry.make("poc/navigation");
  auto heuristic = registry.make_heuristic("poc/navigation");
  for (int e = 0; e < kEpisodes; ++e) {
    const EpisodeResult r = run_episode(*env, *heuristic, kFirstSeed + static_cast<std::uint64_t>(e));
    ASSERT_DOUBLE_EQ(r.episode_return, 2.0) << "episode " << e;
    ASSERT_TRUE(r.terminated);
    ASSERT_LE(r.steps, 14);  // at most 7 + 7 torus steps away
  }
  const Means m = compare("poc/navigation");
  EXPECT_LT(m.random, 0.5);
}

TEST(Heuristics, NavigationAssignmentMinimisesTheLongestWalk) {
  // Agent 0 is next to landmark 1 and agent 1 next to landmark 0: the crossed assignment.
  const std::vector<int> goals = NavigationHeuristic::assign(
      {Cell{0, 0}, Cell{10, 10}}, {Cell{10, 11}, Cell{1, 0}}, 15);
  EXPECT_EQ(goals, (std::vector<int>{1, 0}));
}

TEST(Heuristics, PursuitCornersThePrey) {
  const EnvRegistry registry = poc_registry();
  auto env = registry.make("poc/pursuit");
  auto heuristic = registry.make_heuristic("poc/pursuit");
  RandomPolicy random(5);
  double h_steps = 0;
  double r_captures = 0;
  double h_return = 0;
  double r_return = 0;
  for (int e = 0; e < kEpisodes; ++e) {
    const auto seed = kFirstSeed + static_cast<std::uint64_t>(e);
    const EpisodeResult h = run_episode(*env, *heuristic, seed);
    const EpisodeResult r = run_episode(*env, random, seed);
    h_steps += h.steps;
    h_return += h.episode_return;
    r_return += r.episode_return;
    r_captures += r.metrics[Pursuit::kCaptures];
  }
  // Chance almost never clears the map within the 500-step cap; the heuristic usually does.
  EXPECT_LT(h_steps / kEpisodes, 260.0);
  EXPECT_GT(h_return / kEpisodes, r_return / kEpisodes + 100.0);
  EXPECT_LT(r_captures / kEpisodes, 4.0);
}

TEST(Heuristics, TrafficRuleAndQueueAwareness) {
  // The registry's baseline is the original's rule alone: good, far above chance.
  const Means m = compare("poc/traffic");
  EXPECT_GT(m.heuristic, 80.0);
  EXPECT_LT(m.random, -200.0);
  // Looking down the queue (same-step knowledge, queue_aware_heuristic) is better still.
  const EnvRegistry registry = poc_registry();
  auto env = registry.make("poc/traffic");
  TrafficHeuristic queue_aware(40, true);
  const double aware = mean_return(*env, queue_aware, kEpisodes, kFirstSeed);
  EXPECT_GT(aware, m.heuristic);
  EnvParams p;
  p.set("queue_aware_heuristic", true);
  auto from_registry = registry.make_heuristic("poc/traffic", p);
  EXPECT_DOUBLE_EQ(mean_return(*env, *from_registry, kEpisodes, kFirstSeed), aware);
}

}  // namespace
}  // namespace ssl::envs::poc
