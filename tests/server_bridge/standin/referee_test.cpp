// One test per referee rule, driven by synthetic views (protocol.md 9).
#include "server_bridge/standin/rules/referee.hpp"

#include <gtest/gtest.h>

#include "referee_match.hpp"

namespace ssl::standin {
namespace {

using server_bridge::PlayMode;
using testing::Match;
using testing::robot;

TEST(Referee, BeforeKickOffHoldsTheBallPushesPlayersBackAndNeverKicksOffByItself) {
  Match m;
  m.get(Side::kLeft, 2).torso_m.x() = 3;  // in the opponents' half
  m.get(Side::kLeft, 2).bounds_m = Eigen::AlignedBox2d(Eigen::Vector2d(2.9, 0.9), Eigen::Vector2d(3.1, 1.1));
  m.ball(4, 4);
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kBeforeKickOff);
  ASSERT_TRUE(m.last.move_ball_m);
  EXPECT_TRUE(m.view.ball_m.isApprox(Eigen::Vector3d(0, 0, 0.042)));
  EXPECT_DOUBLE_EQ(m.get(Side::kLeft, 2).torso_m.x(), -2.5);
  EXPECT_TRUE(m.referee.paused());
  m.step(3000);  // a minute: no automatic kick-off in 0.7.3, and the game clock stands still
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kBeforeKickOff);
  EXPECT_DOUBLE_EQ(m.referee.game_time_s(), 0.0);
}

TEST(Referee, KickOffStartsOnTheFirstTouch) {
  Match m;
  m.step();
  m.trainer(trainer::KickOff{Side::kLeft});
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kKickOffLeft);
  m.step(10);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kKickOffLeft);
  EXPECT_NEAR(m.referee.game_time_s(), 0.2, 1e-9) << "game time runs in kick-off";
  m.touch(Side::kLeft, 2);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
}

TEST(Referee, KickOffClearsDefendersFromTheCircleAndTheirOpponentsHalf) {
  Match m;
  m.trainer(trainer::KickOff{Side::kLeft});
  m.get(Side::kRight, 1).torso_m = {1.0, 0.5, 0.385};
  m.get(Side::kRight, 1).bounds_m = Eigen::AlignedBox2d(Eigen::Vector2d(0.9, 0.4), Eigen::Vector2d(1.1, 0.6));
  m.step();
  EXPECT_DOUBLE_EQ(m.get(Side::kRight, 1).torso_m.x(), 2.5);
}

TEST(Referee, GoalIsNamedAfterTheScorerAndTheConcedingTeamKicksOffAfterThreeSeconds) {
  Match m;
  m.play_on();
  m.touch(Side::kLeft, 2);
  m.ball(15.05, 0.2, 0.042, {3, 0, 0});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalLeft);
  EXPECT_EQ(m.referee.score_left(), 1);
  EXPECT_EQ(m.referee.score_right(), 0);
  EXPECT_TRUE(beam_allowed(m.referee.play_mode()));
  const double t = m.referee.game_time_s();
  m.step(149);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalLeft);
  m.step(2);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kKickOffRight);
  EXPECT_TRUE(m.view.ball_m.isApprox(Eigen::Vector3d(0, 0, 0.042)));
  EXPECT_GT(m.referee.game_time_s(), t + 3.0) << "game time runs during Goal_*";
}

TEST(Referee, BallNotFullyOverTheLineOrBesideThePostsIsNoGoal) {
  Match m;
  m.play_on();
  m.touch(Side::kRight, 1);
  m.ball(15.03, 0, 0.042, {1, 0, 0});  // centre past the line, ball not fully over it
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
  m.ball(15.1, 1.2, 0.042, {1, 0, 0});  // beside the post
  m.step();
  EXPECT_EQ(m.referee.score_left(), 0);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kCornerKickLeft) << "right touched it last over its own line";
}

TEST(Referee, TheFallbackGoalTestLooksBackAlongThePathOnlyIntoTheRightGoal) {
  // Into the right goal, rising: crossed the line at z 0.69, under the bar.
  Match right;
  right.play_on();
  right.touch(Side::kLeft, 2);
  right.ball(15.1, 0, 0.75, {1, 0, 1});
  right.step();
  EXPECT_EQ(right.referee.play_mode(), PlayMode::kGoalLeft);
  // The mirror image into the left goal: the server takes the point as far ahead of the ball,
  // at z 0.81, over the bar.
  Match left;
  left.play_on();
  left.touch(Side::kRight, 1);
  left.ball(-15.1, 0, 0.75, {-1, 0, 1});
  left.step();
  EXPECT_NE(left.referee.play_mode(), PlayMode::kGoalRight);
  EXPECT_EQ(left.referee.score_right(), 0);
  // A ball at rest past the line, found there without the GoalBox, is no goal either.
  Match still;
  still.play_on();
  still.touch(Side::kLeft, 2);
  still.ball(15.1, 0, 0.042);
  still.step();
  EXPECT_EQ(still.referee.score_left(), 0);
}

TEST(Referee, GoalBoxReportFromThePhysicsCountsToo) {
  Match m;
  m.play_on();
  m.touch(Side::kRight, 1);
  m.ball(-15.02, 0, 0.042, {-1, 0, 0});
  m.view.ball_in_goal_box = Side::kLeft;
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalRight);
  EXPECT_EQ(m.referee.score_right(), 1);
}

TEST(Referee, KickInForTheOpponentOfTheLastTouchAtTheCrossingPoint) {
  Match m;
  m.play_on();
  m.ball(5, 9.9);
  m.touch(Side::kRight, 1);
  m.ball(5.3, 10.1);
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kKickInLeft);
  // RuleKickInPauseTime: nothing is placed during the first second.
  m.get(Side::kRight, 1).torso_m = {5.5, 9.0, 0.385};
  m.get(Side::kRight, 1).bounds_m = Eigen::AlignedBox2d(Eigen::Vector2d(5.4, 8.9), Eigen::Vector2d(5.6, 9.1));
  m.step(49);
  EXPECT_FALSE(m.last.move_ball_m);
  m.step();
  ASSERT_TRUE(m.last.move_ball_m);
  // The last position inside the field, on the sideline.
  EXPECT_TRUE(m.view.ball_m.isApprox(Eigen::Vector3d(5, 10 - 0.042, 0.042)));
  EXPECT_DOUBLE_EQ(m.get(Side::kRight, 1).torso_m.x(), 7.5) << "opponents cleared to FreeKickMoveDist";
  m.touch(Side::kLeft, 2);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kKickInLeft) << "a touch counts from 1.03 s after the award";
  m.touch(Side::kLeft, 2);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
}

TEST(Referee, CornerKickAtTheRoboCup2012Spot) {
  Match m;
  m.play_on();
  m.touch(Side::kLeft, 1);
  m.ball(-15.1, 4);
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kCornerKickRight);
  m.step(51);
  EXPECT_NEAR(m.view.ball_m.x(), -(15 - 0.042), 1e-9);
  EXPECT_NEAR(m.view.ball_m.y(), (20 + 2.1) / 4 - 0.042, 1e-9);
}

TEST(Referee, GoalKickEndsWhenTheKickersTouchAndTheBallLeavesTheArea) {
  Match m;
  m.play_on();
  m.touch(Side::kLeft, 2);
  m.ball(15.1, 5);
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalKickRight);
  m.step(52);
  EXPECT_TRUE(m.view.ball_m.isApprox(Eigen::Vector3d(14, 0, 0.042)));
  m.touch(Side::kRight, 1);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalKickRight) << "still inside the area";
  m.ball(12.5, 0);
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
}

TEST(Referee, DropBallAfterFifteenSecondsWithoutATouch) {
  Match m;
  m.play_on();
  m.ball(5, 9.9);
  m.touch(Side::kRight, 1);
  m.ball(5, 10.2);
  m.step();
  ASSERT_EQ(m.referee.play_mode(), PlayMode::kKickInLeft);
  m.get(Side::kLeft, 2).torso_m = {4.5, 9.0, 0.385};
  m.get(Side::kLeft, 2).bounds_m = Eigen::AlignedBox2d(Eigen::Vector2d(4.4, 8.9), Eigen::Vector2d(4.6, 9.1));
  m.step(749);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kKickInLeft);
  m.step(2);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
  EXPECT_TRUE(m.view.ball_m.isApprox(Eigen::Vector3d(5, 10 - 0.042, 0.042)));
  EXPECT_DOUBLE_EQ(m.get(Side::kLeft, 2).torso_m.x(), 5 - 2.5) << "both teams cleared from the ball";
}

TEST(Referee, DoubleTouchByTheTakerGivesTheOpponentsAFreeKick) {
  Match m;
  m.play_on();
  m.ball(5, 9.9);
  m.touch(Side::kRight, 1);
  m.ball(5, 10.2);
  m.step();
  m.step(52);
  m.touch(Side::kLeft, 2);
  ASSERT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
  m.step(10);
  m.touch(Side::kLeft, 2);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kFreeKickRight);
}

TEST(Referee, IllegalDefenceRepositionsTheLastToEnterButNotTheGoalie) {
  Match m;
  m.view.robots = {robot(Side::kLeft, 1, -14.5, 0), robot(Side::kLeft, 2, -14, 1), robot(Side::kLeft, 3, -14, -1),
                   robot(Side::kLeft, 4, -10, 0), robot(Side::kRight, 1, 10, 0)};
  m.view.agent_count = 5;
  m.play_on();
  m.step(5);
  EXPECT_TRUE(m.last.move_robots.empty()) << "three in the area is allowed";
  m.get(Side::kLeft, 4).torso_m = {-13.5, 0.5, 0.385};
  m.step();
  ASSERT_EQ(m.last.move_robots.size(), 1u);
  EXPECT_EQ(m.last.move_robots[0].unum, 4);
  // Nearest edge is the front line x = -13.2, plus AgentRadius.
  EXPECT_NEAR(m.get(Side::kLeft, 4).torso_m.x(), -13.2 + 0.4, 1e-9);
  EXPECT_NEAR(m.get(Side::kLeft, 4).torso_m.y(), 0.5, 1e-9);
}

TEST(Referee, FallenFieldPlayerIsHeldThenPutBesideTheFieldAfterFifteenSecondsOnTheGround) {
  Match m;
  m.play_on();
  m.get(Side::kLeft, 2).torso_m.z() = 0.1;
  m.step(750);
  EXPECT_TRUE(m.last.move_robots.empty());
  m.step();
  ASSERT_EQ(m.last.move_robots.size(), 1u);
  EXPECT_NEAR(m.get(Side::kLeft, 2).torso_m.z(), 1.02, 1e-9) << "held in the air (FoulHoldTime)";
  m.step(24);
  EXPECT_NEAR(m.get(Side::kLeft, 2).torso_m.z(), 1.26, 1e-9);
  m.step();
  EXPECT_TRUE(m.get(Side::kLeft, 2).torso_m.isApprox(Eigen::Vector3d(-0.6 * 5, -10.5, 0.4)))
      << m.get(Side::kLeft, 2).torso_m.transpose();
}

TEST(Referee, NotStandingLimitIsThirtySecondsAndStandingHalfASecondResetsIt) {
  Match m;
  m.play_on();
  RobotView& r = m.get(Side::kLeft, 2);
  r.torso_m.z() = 0.2;  // sitting: not standing, not on the ground
  m.step(1400);
  r.torso_m.z() = 0.385;
  m.step(30);  // more than 0.5 s upright
  r.torso_m.z() = 0.2;
  m.step(1400);
  EXPECT_TRUE(m.last.move_robots.empty());
  m.step(101);
  EXPECT_FALSE(m.last.move_robots.empty()) << "1501 cycles not standing";
}

TEST(Referee, GoalieMayLieTwiceAsLong) {
  Match m;
  m.play_on();
  m.get(Side::kLeft, 1).torso_m.z() = 0.1;
  m.step(1500);
  EXPECT_TRUE(m.last.move_robots.empty());
  m.step();
  EXPECT_FALSE(m.last.move_robots.empty());
}

TEST(Referee, FoulCountersResetWhileThePlayIsPaused) {
  Match m;
  m.get(Side::kLeft, 2).torso_m.z() = 0.1;
  m.step(2000);  // BeforeKickOff
  EXPECT_TRUE(m.last.move_robots.empty());
}

TEST(Referee, HalvesAndGameOver) {
  Match m;
  m.play_on();
  m.trainer(trainer::SetTime{299.99});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kBeforeKickOff);
  EXPECT_EQ(m.referee.half(), 2);
  const double t = m.referee.game_time_s();
  m.step(100);
  EXPECT_DOUBLE_EQ(m.referee.game_time_s(), t) << "the clock stops before the kick-off";
  m.trainer(trainer::KickOff{Side::kUnknown});
  EXPECT_TRUE(m.referee.play_mode() == PlayMode::kKickOffLeft || m.referee.play_mode() == PlayMode::kKickOffRight);
  m.trainer(trainer::SetTime{599.99});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGameOver);
  const double end = m.referee.game_time_s();
  m.step(100);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGameOver);
  EXPECT_DOUBLE_EQ(m.referee.game_time_s(), end);
}

TEST(Referee, CoinTossedSecondHalfKickOffGoesToTheOtherTeam) {
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    Referee r({}, seed);
    RefereeView v;
    r.apply(trainer::KickOff{Side::kUnknown}, v);
    const PlayMode first = r.play_mode();
    r.apply(trainer::SetPlayMode{PlayMode::kPlayOn}, v);
    r.apply(trainer::SetTime{299.99}, v);
    r.step(v);
    ASSERT_EQ(r.half(), 2);
    r.apply(trainer::KickOff{Side::kUnknown}, v);
    EXPECT_NE(r.play_mode(), first) << "seed " << seed;
  }
}

TEST(Referee, KickOffTeamCannotScoreDirectly) {
  Match m;
  m.ball(0, 0);
  m.trainer(trainer::KickOff{Side::kLeft});
  m.step();
  m.touch(Side::kLeft, 2);
  ASSERT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
  m.step(20);
  m.ball(15.1, 0, 0.042, {5, 0, 0});
  m.step();
  EXPECT_EQ(m.referee.score_left(), 0);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalKickRight);
}

TEST(Referee, KickOffTeamScoresAfterATouchOutsideTheCircle) {
  Match m;
  m.ball(0, 0);
  m.trainer(trainer::KickOff{Side::kLeft});
  m.step();
  m.touch(Side::kLeft, 2);
  m.step(20);
  m.ball(5, 0);
  m.touch(Side::kLeft, 1);  // a teammate, outside the centre circle
  m.ball(15.1, 0, 0.042, {5, 0, 0});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalLeft);
  EXPECT_EQ(m.referee.score_left(), 1);
}

TEST(Referee, KickOffTeamMayScoreDirectlyWithTwoAgents) {
  Match m;
  m.view.agent_count = 2;
  m.ball(0, 0);
  m.trainer(trainer::KickOff{Side::kLeft});
  m.step();
  m.touch(Side::kLeft, 2);
  m.step(20);
  m.ball(15.1, 0, 0.042, {5, 0, 0});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalLeft);
}

TEST(Referee, PassModeKeepsOpponentsAwayAndDelaysScoring) {
  Match m;
  m.play_on();
  m.step();
  m.ball(5, 0);
  m.get(Side::kLeft, 2).torso_m = {4.7, 0, 0.385};
  m.get(Side::kRight, 1).torso_m = {6.2, 0, 0.385};
  m.view.pass_requests.push_back({Side::kLeft, 2});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPassLeft);
  m.get(Side::kRight, 1).torso_m = {5.5, 0, 0.385};
  m.step();
  EXPECT_NEAR(m.get(Side::kRight, 1).torso_m.x(), 5 + 1.1, 1e-9) << "kept PassModeMinOppBallDist + 0.1 away";
  m.step(200);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn) << "ends after 4 s";
  // A goal straight away, without a pass, becomes a goal kick.
  m.touch(Side::kLeft, 2);
  m.ball(15.1, 0, 0.042, {5, 0, 0});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kGoalKickRight);
}

TEST(Referee, PassModeIsRefusedNearAnOpponentOrAMovingBall) {
  Match m;
  m.play_on();
  m.step();
  m.ball(5, 0);
  m.get(Side::kLeft, 2).torso_m = {4.7, 0, 0.385};
  m.get(Side::kRight, 1).torso_m = {5.9, 0, 0.385};
  m.view.pass_requests.push_back({Side::kLeft, 2});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
  m.get(Side::kRight, 1).torso_m = {9, 0, 0.385};
  m.view.ball_velocity_m_s = {0.1, 0, 0};
  m.view.pass_requests.push_back({Side::kLeft, 2});
  m.step();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
}

TEST(Referee, TrainerCommandsSetModeTimeScoreAndDropTheBall) {
  Match m;
  m.trainer(trainer::SetPlayMode{PlayMode::kCornerKickLeft});
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kCornerKickLeft);
  m.trainer(trainer::SetTime{42});
  EXPECT_DOUBLE_EQ(m.referee.game_time_s(), 42);
  m.trainer(trainer::SetScore{2, 1});
  EXPECT_EQ(m.referee.score_left(), 2);
  EXPECT_EQ(m.referee.score_right(), 1);
  m.ball(-14, 1);  // inside the left penalty area: dropped at its front corner
  RobotView& near = m.get(Side::kLeft, 1);
  near.torso_m = {-13.5, 2.5, 0.385};
  near.bounds_m = Eigen::AlignedBox2d(Eigen::Vector2d(-13.6, 2.4), Eigen::Vector2d(-13.4, 2.6));
  m.trainer(trainer::DropBall{});
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
  EXPECT_TRUE(m.view.ball_m.isApprox(Eigen::Vector3d(-13.2, 3, 0.042)));
  // Clearing towards the own goal would leave the field, so the player is moved sideways.
  EXPECT_TRUE(near.torso_m.isApprox(Eigen::Vector3d(-13.5, 3 - 2.5, 0.385)));
}

TEST(Referee, OffModeHoldsWhatTheTrainerSets) {
  Match m(RefereeMode::kOff);
  m.play_on();
  m.touch(Side::kLeft, 2);
  m.ball(15.1, 0, 0.042, {5, 0, 0});
  m.step(10);
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
  EXPECT_EQ(m.referee.score_left(), 0);
  EXPECT_TRUE(m.last.empty());
  EXPECT_NEAR(m.referee.game_time_s(), 0.22, 1e-9);
  m.trainer(trainer::SetPlayMode{PlayMode::kBeforeKickOff});
  m.step(10);
  EXPECT_TRUE(m.last.empty()) << "no ball holding either";
}

}  // namespace
}  // namespace ssl::standin
