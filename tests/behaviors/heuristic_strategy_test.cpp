// The heuristic team's decisions from hand-made world states (3-player formation of the CI game:
// goalie 1, forward 2, midfielder 3).
#include <gtest/gtest.h>

#include "behaviors/team/heuristic_strategy.hpp"

namespace ssl::behaviors {
namespace {

using agent::BehaviourId;
using agent::TeamPlayMode;

class HeuristicStrategyTest : public ::testing::Test {
 protected:
  HeuristicStrategyTest() : formation_(load_formation(SSL_BEHAVIORS_TEST_DATA "/formation_3v3.xml")) {}

  // Player `unum` at `at`, the ball at `ball`, every teammate known where the formation puts it.
  agent::WorldState world(int unum, Eigen::Vector2d at, Eigen::Vector2d ball,
                          TeamPlayMode mode = TeamPlayMode::kPlayOn) const {
    agent::WorldState w;
    w.game.unum = unum;
    w.game.team_play_mode = mode;
    w.game.game_time_s = 10;
    w.self.pose = {at, 0};
    w.ball.known = true;
    w.ball.position = ball;
    for (int u = 1; u <= 3; ++u) {
      auto& t = w.teammates[static_cast<std::size_t>(u - 1)];
      t.position = u == unum ? at : formation_.slot(u).home;
      t.last_update_s = 10;
    }
    return w;
  }

  Formation formation_;
  const HeuristicStrategy strategy_{formation_};
};

TEST_F(HeuristicStrategyTest, BeamsToTheKickOffSpotBeforeKickOff) {
  const auto d = strategy_.decide(world(3, {-8, 0}, {0, 0}, TeamPlayMode::kBeforeKickOff));
  EXPECT_EQ(d.behaviour, BehaviourId::kBeam);
  EXPECT_NEAR(d.target.position.x(), -4, 1e-9);
  EXPECT_NEAR(d.target.position.y(), 2, 1e-9);
}

TEST_F(HeuristicStrategyTest, TheBestPlacedPlayerKicksAndEveryKickDecisionIsFresh) {
  // The forward stands next to the ball: it is the one to play it.
  const auto d = strategy_.decide(world(2, {-0.6, 0}, {0, 0}));
  EXPECT_EQ(d.behaviour, BehaviourId::kKickTo);
  // Decided anew every cycle: once a kick has finished, the registry starts the next one
  // instead of holding the finished behaviour (the player would stand beside the ball).
  EXPECT_TRUE(d.fresh);
  // The midfielder, further away, holds its formation position.
  const auto m = strategy_.decide(world(3, {-4, 2}, {0, 0}));
  EXPECT_EQ(m.behaviour, BehaviourId::kWalkTo);
}

TEST_F(HeuristicStrategyTest, WaitsBetweenTheBallAndItsGoalWhileAnOpponentIsAtTheBallFirst) {
  auto w = world(2, {-1.5, 0}, {0, 0});
  auto& opponent = w.opponents[0];
  opponent.position = {0.35, 0.1};
  opponent.last_update_s = 10;
  const auto d = strategy_.decide(w);
  ASSERT_EQ(d.behaviour, BehaviourId::kWalkTo);
  EXPECT_NEAR(d.target.position.x(), -1.2, 1e-9);
  EXPECT_NEAR(d.target.position.y(), 0, 1e-9);
  EXPECT_NEAR(d.target.heading_rad, 0, 1e-9) << "facing the ball";
  // As near the ball as the opponent, it contests it.
  w.self.pose.position = {-0.4, 0};
  EXPECT_EQ(strategy_.decide(w).behaviour, BehaviourId::kKickTo);
  // An opponent lying there, or one not seen for a while, has not got the ball.
  w.self.pose.position = {-1.5, 0};
  opponent.fallen = true;
  EXPECT_EQ(strategy_.decide(w).behaviour, BehaviourId::kKickTo);
  opponent.fallen = false;
  opponent.last_update_s = 8;
  EXPECT_EQ(strategy_.decide(w).behaviour, BehaviourId::kKickTo);
  // In a set play of ours the opponents must keep away anyway: the kick goes on.
  opponent.last_update_s = 10;
  w.game.team_play_mode = TeamPlayMode::kOurKickIn;
  EXPECT_EQ(strategy_.decide(w).behaviour, BehaviourId::kKickTo);
}

TEST_F(HeuristicStrategyTest, APassOnlyFormationPassesToTheNearestFreeTeammateInAnyDirection) {
  // The Passing layout: teammates 18-20 m from the ball, one behind it; no shot at goal.
  Formation drill = formation_;
  drill.pass_only = true;
  drill.slots[0].home = {0, -9};
  drill.slots[1].home = {-9, 9};
  drill.slots[2].home = {9, 9};
  for (int i = 0; i < 3; ++i) drill.slots[static_cast<std::size_t>(i)].role = Role::kMidfielder;
  const HeuristicStrategy strategy{drill};
  auto w = world(1, {-0.3, -9}, {0, -8.7});
  for (int u = 1; u <= 3; ++u) w.teammates[static_cast<std::size_t>(u - 1)].position = drill.slot(u).home;
  w.teammates[1].position = {-8, 8};  // nearer than unum 3, and behind the ball
  const auto d = strategy.decide(w);
  ASSERT_EQ(d.behaviour, BehaviourId::kKickTo);
  EXPECT_TRUE(d.target.position.isApprox(Eigen::Vector2d(-8, 8))) << d.target.position.transpose();
  EXPECT_DOUBLE_EQ(d.strength, 1.0) << "a long kick for a far teammate";
  // A marked teammate is passed over for a free one.
  w.opponents[0].position = {-8.5, 8};
  w.opponents[0].last_update_s = 10;
  EXPECT_TRUE(strategy.kick_target(w).isApprox(Eigen::Vector2d(9, 9)));
  // With no teammate known, toward the nearest teammate's spot of a three-player drill; no shot.
  Formation three = drill;
  for (std::size_t i = 3; i < three.slots.size(); ++i) three.slots[i].defined = false;
  three.ball_attraction_x = three.ball_attraction_y = 0;
  auto alone = world(1, {-0.8, -9}, {-0.5, -8.7});
  for (auto& t : alone.teammates) t = {};
  const Eigen::Vector2d spot = HeuristicStrategy{three}.kick_target(alone);
  EXPECT_TRUE(spot.isApprox(Eigen::Vector2d(-9, 9))) << spot.transpose();
  // The formation of a match still shoots from in front of the goal.
  auto near_goal = world(2, {10, 0}, {11, 0});
  EXPECT_TRUE(strategy_.kick_target(near_goal).isApprox(Eigen::Vector2d(15, 0)));
}

TEST_F(HeuristicStrategyTest, APassOnlyFormationIgnoresTheSideOfTheBallWhenChoosingWhoPlaysIt) {
  // Unum 2 is 1 m past the ball (the wrong side in a match), unum 3 is 1.6 m behind it: in a
  // match unum 3 goes, in a drill the nearer one does.
  auto w = world(2, {1, 0}, {0, 0});
  w.teammates[2].position = {-1.6, 0};
  w.teammates[0].position = {-14, 0};
  EXPECT_FALSE(strategy_.is_best_placed(w));
  Formation drill = formation_;
  drill.pass_only = true;
  drill.slots[0].role = Role::kMidfielder;
  EXPECT_TRUE(HeuristicStrategy{drill}.is_best_placed(w));
}

TEST_F(HeuristicStrategyTest, KeepsAwayFromTheBallInTheirSetPlays) {
  const auto d = strategy_.decide(world(2, {-0.6, 0}, {0, 0}, TeamPlayMode::kTheirKickIn));
  ASSERT_EQ(d.behaviour, BehaviourId::kWalkTo);
  EXPECT_GE(d.target.position.norm(), formation_.set_play_distance_m);
}

TEST_F(HeuristicStrategyTest, TheGoalieClearsABallNearItsGoalWithAFreshKick) {
  const auto d = strategy_.decide(world(1, {-14, 0}, {-13, 0.5}));
  EXPECT_EQ(d.behaviour, BehaviourId::kKickTo);
  EXPECT_TRUE(d.fresh);
  // Far from its goal, it keeps between the ball and the goal centre.
  const auto g = strategy_.decide(world(1, {-14, 0}, {0, 0}));
  ASSERT_EQ(g.behaviour, BehaviourId::kWalkTo);
  EXPECT_NEAR(g.target.position.x(), -14, 1e-9);
}

}  // namespace
}  // namespace ssl::behaviors
