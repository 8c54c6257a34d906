// The way to a kick's spot behind the ball (behaviors/skills/ball_approach.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/skills/ball_approach.hpp"

namespace ssl::behaviors {
namespace {

const Eigen::Vector2d kBall(0, 0);

TEST(RoundTheBall, AClearWayGoesStraightToTheGoal) {
  // From behind the ball to a point behind it, and from the side to a point clear of the ball.
  EXPECT_EQ(round_the_ball({-2, 0.1}, kBall, {-0.4, 0}), Eigen::Vector2d(-0.4, 0));
  EXPECT_EQ(round_the_ball({0, 2}, kBall, {-0.4, 0.5}), Eigen::Vector2d(-0.4, 0.5));
}

TEST(RoundTheBall, TheBallInTheWayIsWalkedRoundOnTheGoalsSide) {
  // In front of the ball, the goal behind it: a point on the circle round the ball, on the side
  // the robot is already a little to (left), leading toward the goal.
  const Eigen::Vector2d via = round_the_ball({1.5, 0.05}, kBall, {-0.4, 0});
  EXPECT_NEAR(via.norm(), 0.45, 1e-9);
  EXPECT_GT(via.y(), 0.2);
  // Mirrored start, mirrored way round.
  const Eigen::Vector2d other = round_the_ball({1.5, -0.05}, kBall, {-0.4, 0});
  EXPECT_LT(other.y(), -0.2);
  // The way to the waypoint passes beside the ball, not through it.
  const Eigen::Vector2d self(1.5, 0.05), way = via - self;
  const double t = std::clamp((kBall - self).dot(way) / way.squaredNorm(), 0.0, 1.0);
  EXPECT_GT((self + t * way - kBall).norm(), 0.3);
  // Close beside the ball: the next point is further round, never where the robot stands.
  const Eigen::Vector2d near = round_the_ball({0, 0.4}, kBall, {-0.4, 0});
  EXPECT_GT((near - Eigen::Vector2d(0, 0.4)).norm(), 0.15);
  EXPECT_LT(near.x(), 0);
}

TEST(LinedUp, BehindTheSpotFacingTheKickOnly) {
  const Eigen::Vector2d facing(1, 0), spot(-0.16, -0.05);
  EXPECT_TRUE(lined_up({-0.5, -0.05}, facing, spot, 0.0, 1.0));
  EXPECT_TRUE(lined_up({-0.4, 0.02}, facing, spot, 0.2, 1.0));
  EXPECT_FALSE(lined_up({-0.5, -0.05}, facing, spot, 0.6, 1.0)) << "facing away";
  EXPECT_FALSE(lined_up({0.2, -0.05}, facing, spot, 0.0, 1.0)) << "in front of the ball";
  EXPECT_FALSE(lined_up({-0.2, 0.3}, facing, spot, 0.0, 1.0)) << "beside the ball";
  EXPECT_FALSE(lined_up({-1.5, -0.05}, facing, spot, 0.0, 1.0)) << "too far";
  // Slack keeps a robot on the line that the sway has moved a little off it.
  EXPECT_FALSE(lined_up({-0.3, 0.1}, facing, spot, 0.0, 1.0));
  EXPECT_TRUE(lined_up({-0.3, 0.1}, facing, spot, 0.0, 1.5));
}

SteerLimits limits() { return {{1.0, 0.07, 1.5}, {0.18, 0.07, 1.5}, 0.5, 1.0, 0.35}; }

ApproachParams params() {
  ApproachParams p;
  p.slow_down_m = 0.4;
  p.slow_down_speed_m_s = 0.4;
  p.turn_gain = 1.2;
  return p;
}

TEST(SteerTo, WalksForwardTowardAGoalAhead) {
  SteerState s;
  const WalkCommand c = steer_to({{0, 0}, 0}, {3, 0.1}, std::nullopt, params(), limits(), true, s);
  EXPECT_NEAR(c.forward_m_s, 1.0, 0.01);
  EXPECT_GT(c.turn_rad_s, 0);
  EXPECT_LE(c.turn_rad_s, 0.5);
  EXPECT_FALSE(s.turning);
  // A speed cap holds (near the ball).
  SteerLimits capped = limits();
  capped.speed_cap_m_s = 0.3;
  EXPECT_LE(steer_to({{0, 0}, 0}, {3, 0}, std::nullopt, params(), capped, true, s).forward_m_s, 0.3 + 1e-9);
}

TEST(SteerTo, TurnsOnTheSpotTowardAGoalBehindAndKeepsTheWayItTurns) {
  SteerState s;
  const WalkCommand c = steer_to({{0, 0}, 0}, {-2, 0.3}, std::nullopt, params(), limits(), true, s);
  EXPECT_TRUE(s.turning);
  EXPECT_EQ(c.forward_m_s, 0);
  EXPECT_NEAR(c.turn_rad_s, 1.5, 1e-9) << "at the top rate, left (the goal is a little left)";
  // The goal slips to just right of straight behind: the turn goes on the same way.
  const WalkCommand again = steer_to({{0, 0}, 0}, {-2, -0.1}, std::nullopt, params(), limits(), true, s);
  EXPECT_GT(again.turn_rad_s, 0);
  // What is left fits in one step (0.35 rad here): the step asks for what is left.
  const WalkCommand near = steer_to({{0, 0}, 2.85}, {-2, 0.3}, std::nullopt, params(), limits(), true, s);
  EXPECT_TRUE(s.turning);
  const double left = agent::wrap_angle(std::atan2(0.3, -2.0) - 2.85);
  EXPECT_NEAR(near.turn_rad_s, 1.5 * left / 0.35, 1e-9);
  // Nearly facing it: walking again.
  steer_to({{0, 0}, 3.0}, {-2, 0.3}, std::nullopt, params(), limits(), true, s);
  EXPECT_FALSE(s.turning);
}

TEST(SteerTo, ArrivingTurnsToTheFinalHeadingAndStepsIntoPlace) {
  SteerState s;
  // 10 cm short of the goal, facing it, the final heading a quarter turn left: turn first.
  WalkCommand c = steer_to({{0, 0}, 0}, {0.1, 0}, 1.57, params(), limits(), true, s);
  EXPECT_TRUE(s.turning);
  EXPECT_GT(c.turn_rad_s, 1.0);
  // Facing it: small steps in the slow gait toward the goal (now to the right).
  c = steer_to({{0, 0}, 1.5}, {0.1, 0}, 1.57, params(), limits(), true, s);
  EXPECT_FALSE(s.turning);
  EXPECT_LT(c.left_m_s, 0);
  EXPECT_LE(std::abs(c.forward_m_s), 0.18);
}

TEST(NearBallSpeed, SlowNearTheBallFullFarFromIt) {
  const WalkCommand max{1.0, 0.07, 1.5};
  EXPECT_NEAR(near_ball_speed(0.4, max), 0.3, 1e-9);
  EXPECT_NEAR(near_ball_speed(5.0, max), 1.0, 1e-9);
  EXPECT_LT(near_ball_speed(0.8, max), near_ball_speed(1.0, max));
}

}  // namespace
}  // namespace ssl::behaviors
