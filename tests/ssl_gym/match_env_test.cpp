#include "ssl_gym/match/match_env.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include "agent/decision/observation.hpp"
#include "behaviors/skills/kick_to.hpp"
#include "tests/ssl_gym/match_helpers.hpp"

namespace ssl::gym {
namespace {

using testing::kKickToFirstTeammate;
using testing::kStand;
using testing::quick;

TEST(PassingMatch, AnEpisodeWithScriptedActionsRunsWithObservationsOfTheRightSize) {
  MatchEnv env(quick(passing_task(), 4.0));
  ASSERT_EQ(env.spec().num_agents, 3);
  ASSERT_EQ(env.spec().num_actions, 5);
  ASSERT_EQ(env.spec().observation_size, agent::kObservationSize);
  ASSERT_EQ(env.spec().central_observation_size, 8);
  const envs::TimeStep* ts = &env.reset(1);
  std::printf("reset (start, join, place) %.3f s\n", env.last_reset_s());
  EXPECT_EQ(ts->observations.rows(), 3);
  EXPECT_EQ(ts->observations.cols(), agent::kObservationSize);
  EXPECT_EQ(ts->central_observations.cols(), 8);
  EXPECT_EQ(ts->active, (std::vector<std::uint8_t>{1, 1, 1}));
  // Ground truth, normalised: learner 0 at (0, -9), the ball at (0, -8.7).
  EXPECT_NEAR(ts->central_observations(0, 1), -0.9F, 0.03F);
  EXPECT_NEAR(ts->central_observations(0, 7), -0.87F, 0.02F);
  const std::vector<int> actions{kStand, 4, kStand};  // learner 1 walks to its formation spot
  int steps = 0, decisions = 0;
  while (!ts->done()) {
    ts = &env.step(actions);
    ++steps;
    for (auto a : ts->active) decisions += a;
    ASSERT_TRUE(ts->observations.allFinite());
    EXPECT_EQ(ts->team_reward, 0.0F);
  }
  EXPECT_TRUE(ts->truncated) << "the 4 s time limit";
  EXPECT_FALSE(ts->terminated);
  EXPECT_FALSE(ts->aborted);
  EXPECT_NEAR(env.sim_time_s(), 4.0, 0.03);
  // Decisions last 10 to 100 cycles: 2 to 20 steps in 4 s.
  EXPECT_GE(steps, 2);
  EXPECT_LE(steps, 20);
  std::printf("%d steps, %d decisions in %.1f s of game time\n", steps, decisions, env.sim_time_s());
  // The player's own estimate of itself, not ground truth: near (0, -9) / (15, 10).
  EXPECT_NEAR(ts->observations(0, 0), 0.0F, 0.05F);
  EXPECT_NEAR(ts->observations(0, 1), -0.9F, 0.05F);
  // The next episode starts again from the layout.
  ts = &env.reset(2);
  EXPECT_NEAR(ts->central_observations(0, 7), -0.87F, 0.02F);
  EXPECT_EQ(env.restarts(), 0);
}

// Passing with learner 0 0.6 m behind the ball at the centre spot, learner 1 3.2 m beyond it
// facing back, learner 2 off to the side: a kick and its pass within seconds.
SoccerTask kick_layout() {
  SoccerTask task = passing_task();
  task.ball = {0.0, 0.0};
  task.learners = {{{-0.6, 0.1}, 0.0}, {{3.2, 0.0}, std::numbers::pi}, {{0.0, 6.0}, -std::numbers::pi / 2}};
  return task;
}

// A pass made by actions: learner 0 stands behind the ball and kicks it toward learner 1,
// who then walks up to the ball; each pass is rewarded exactly once, under the 2 m rules of
// envs.md 3.6 (the short kick moves the ball about 3.5 m on the stand-in). When learner 1's
// first touch is its own kick back, the pass is credited in mid-kick, a kick cannot be left
// then, and the ball going back to learner 0 is a second pass, rewarded once as well.
TEST(PassingMatch, APassMadeByAKickToATeammateIsRewardedOnce) {
  MatchEnv env(quick(kick_layout(), 40.0));
  const envs::TimeStep* ts = &env.reset(1);
  std::vector<int> actions{kStand, kStand, kStand};
  float total = 0;
  int passes = 0, rewarded_steps = 0;
  bool kicked = false;
  while (!ts->done()) {
    ts = &env.step(actions);
    total += ts->team_reward;
    passes += static_cast<int>(ts->metrics(0));
    rewarded_steps += ts->team_reward != 0.0F ? 1 : 0;
    kicked = kicked || (env.truth().ball && env.truth().ball->norm() > 0.5);
    // Two seconds standing first (the kicker's ball filter and localization settle), then the
    // kick; once the ball has gone, learner 1 goes to it (a kick back toward learner 0, which
    // it stops before making once the pass is in).
    actions[0] = !kicked && env.sim_time_s() >= 2.0 ? kKickToFirstTeammate : kStand;
    actions[1] = kicked && passes == 0 ? kKickToFirstTeammate : kStand;
  }
  const Eigen::Vector2d ball = *env.truth().ball;
  std::printf("ball at (%.2f, %.2f) after the kick; passes %d, return %.1f, %.1f s of game time\n", ball.x(), ball.y(),
              passes, total, env.sim_time_s());
  EXPECT_TRUE(kicked);
  EXPECT_GE(passes, 1);
  EXPECT_LE(passes, 2);
  EXPECT_EQ(rewarded_steps, passes);
  EXPECT_FLOAT_EQ(total, static_cast<float>(passes));
}

// A policy is asked only where its player's behaviour can be left, as ssl-agent asks it: with
// a clock far shorter than a kick's motion, the kicker is still not asked until the motion ends.
// Each step's length in discount units is its game time over discount_cycles.
TEST(PassingMatch, APlayerIsNotAskedInTheMiddleOfAKick) {
  MatchConfig config = quick(kick_layout(), 40.0);
  config.min_decision_cycles = 5;
  config.max_decision_cycles = 5;
  config.discount_cycles = 5;
  MatchEnv env(config);
  const envs::TimeStep* ts = &env.reset(1);
  const auto* kick = dynamic_cast<const behaviors::KickTo*>(
      env.session()->player(0).registry().find(agent::BehaviourId::kKickTo));
  ASSERT_NE(kick, nullptr);
  std::vector<int> actions{kStand, kStand, kStand};
  int longest_unasked = 0, unasked = 0;
  bool kicked = false;  // the motion started and is over: the kicker is asked again
  while (!ts->done() && !kicked) {
    actions[0] = env.sim_time_s() >= 2.0 ? kKickToFirstTeammate : kStand;
    const std::uint64_t before = env.cycles();
    ts = &env.step(actions);
    for (int i = 0; i < 3; ++i) {
      if (ts->active[static_cast<std::size_t>(i)]) {
        EXPECT_TRUE(env.session()->player(i).registry().decision_point())
            << "learner " << i << " asked mid-motion";
      }
    }
    EXPECT_FLOAT_EQ(ts->duration, static_cast<float>(env.cycles() - before) / 5.0F);
    unasked = ts->active[0] ? 0 : unasked + static_cast<int>(env.cycles() - before);
    longest_unasked = std::max(longest_unasked, unasked);
    kicked = kick->kicks_started() > 0 && ts->active[0];
  }
  std::printf("kicker unasked for up to %d cycles (clock 5..5); asked again after its kick at %.1f s\n",
              longest_unasked, env.sim_time_s());
  EXPECT_TRUE(kicked);
  EXPECT_GT(longest_unasked, config.max_decision_cycles) << "the kick's motion outlasts the clock";
}

// Each learner's own estimate of itself against the ground truth of the last cycle.
double worst_localization_m(MatchEnv& env) {
  double worst = 0;
  for (int i = 0; i < env.spec().num_agents; ++i) {
    const auto& self = env.session()->player(i).world().self;
    worst = std::max(worst, (self.pose.position - *env.truth().robots[static_cast<std::size_t>(i)]).norm());
  }
  return worst;
}

// The first reset moves the players 9 to 20 m from where they joined. Untold (the default, as
// for an ssl-agent process), they find themselves from vision while settling; told, they start
// where they were put.
TEST(PassingMatch, APlayerMovedByAResetFindsItselfWhetherToldOrNot) {
  for (const bool notify : {false, true}) {
    MatchConfig config = quick(passing_task(), 4.0);
    config.notify_moved = notify;
    MatchEnv env(config);
    env.reset(1);
    const double at_reset_m = worst_localization_m(env);
    env.step(std::vector<int>{kStand, kStand, kStand});
    const double after_m = worst_localization_m(env);
    std::printf("notify_moved=%d: worst localization error %.2f m at the reset's end, %.2f m %.2f s later\n", notify,
                at_reset_m, after_m, env.sim_time_s());
    EXPECT_LT(at_reset_m, notify ? 0.2 : 1.0) << notify;
    EXPECT_LT(after_m, 0.5) << notify;
  }
}

TEST(KeepAwayMatch, EndsWithMinusTenWhenTheTakerReachesTheBall) {
  MatchEnv env(quick(keepaway_task({1.3, -8.7}), 40.0));
  ASSERT_EQ(env.spec().central_observation_size, 10);
  const envs::TimeStep* ts = &env.reset(1);
  const std::vector<int> actions{kStand, kStand, kStand};
  float total = 0;
  while (!ts->done()) {
    ts = &env.step(actions);
    total += ts->team_reward;
  }
  std::printf("the taker reached the ball after %.2f s of game time\n", env.sim_time_s());
  EXPECT_TRUE(ts->terminated);
  EXPECT_FLOAT_EQ(ts->team_reward, -10.0F);
  EXPECT_FLOAT_EQ(total, -10.0F);
  EXPECT_EQ(ts->metrics(2), 1.0F) << "opponent_at_ball";
  EXPECT_LT(env.sim_time_s(), 40.0);
}

TEST(SoccerRegistry, RegistersBothScenariosWithTheirParameters) {
  envs::EnvRegistry registry;
  register_soccer_envs(registry);
  EXPECT_TRUE(registry.contains("soccer/passing"));
  EXPECT_TRUE(registry.contains("soccer/keepaway"));
  auto env = registry.make("soccer/keepaway", envs::EnvParams{}.set("time_limit_s", 30.0).set("taker_x", 2.0));
  auto* match = dynamic_cast<MatchEnv*>(env.get());
  ASSERT_NE(match, nullptr);
  EXPECT_DOUBLE_EQ(match->config().task.time_limit_s, 30.0);
  EXPECT_DOUBLE_EQ(match->config().task.opponents.at(0).position.x(), 2.0);
  EXPECT_EQ(env->spec().max_episode_steps, 500);
  EXPECT_EQ(match->config().discount_cycles, 0) << "once per step unless asked";
  EXPECT_EQ(match->config().max_decision_cycles, behaviors::DecisionClock{}.max_cycles);
  auto timed = registry.make("soccer/passing", envs::EnvParams{}.set("discount_cycles", 100));
  EXPECT_EQ(dynamic_cast<MatchEnv&>(*timed).config().discount_cycles, 100);
  EXPECT_THROW(registry.make("soccer/passing", envs::EnvParams{}.set("server", 2)), std::exception);
}

}  // namespace
}  // namespace ssl::gym
