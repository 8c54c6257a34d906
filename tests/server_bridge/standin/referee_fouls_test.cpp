// The referee's fouls and how it moves offenders (protocol.md 9 "Fouls and penalties"; the
// parameters of naosoccersim.rb): the foul record, touching groups, charging and the
// safe-reposition search, driven by synthetic views.
#include <gtest/gtest.h>

#include <algorithm>

#include "referee_match.hpp"

namespace ssl::standin {
namespace {

using server_bridge::PlayMode;
using testing::Match;
using testing::robot;

int count(const std::vector<CommittedFoul>& fouls, FoulType type) {
  return static_cast<int>(std::count_if(fouls.begin(), fouls.end(), [&](const CommittedFoul& f) { return f.type == type; }));
}

RobotContact contact(Side side_a, int unum_a, Side side_b, int unum_b, Eigen::Vector3d point = {0, 0, 0.3}) {
  return {side_a, unum_a, side_b, unum_b, point, 2};
}

// ---- the record -------------------------------------------------------------------------

TEST(RefereeFouls, FallenPlayerIsRecordedInEveryCycleOfItsHold) {
  Match m;
  m.play_on();
  m.get(Side::kLeft, 2).torso_m.z() = 0.1;
  m.step(750);
  EXPECT_TRUE(m.fouls.empty());
  m.step(26);  // detected, held in the air 25 cycles, then put beside the field
  ASSERT_EQ(m.fouls.size(), 26u);
  for (const CommittedFoul& f : m.fouls) {
    EXPECT_EQ(f.type, FoulType::kIncapable);
    EXPECT_EQ(f.side, Side::kLeft);
    EXPECT_EQ(f.unum, 2);
  }
  EXPECT_NEAR(m.get(Side::kLeft, 2).torso_m.y(), -10.5, 1e-9);
  m.step(10);
  EXPECT_EQ(m.fouls.size(), 26u) << "forgiven once repositioned";
}

TEST(RefereeFouls, IllegalDefenceIsRecordedOnce) {
  Match m;
  m.view.robots = {robot(Side::kLeft, 1, -14.5, 0), robot(Side::kLeft, 2, -14, 1), robot(Side::kLeft, 3, -14, -1),
                   robot(Side::kLeft, 4, -10, 0), robot(Side::kRight, 1, 10, 0)};
  m.play_on();
  m.step(5);
  m.get(Side::kLeft, 4).torso_m = {-13.5, 0.5, 0.385};
  m.step(5);
  ASSERT_EQ(m.fouls.size(), 1u);
  EXPECT_EQ(m.fouls[0].type, FoulType::kIllegalDefence);
  EXPECT_EQ(m.fouls[0].unum, 4);
}

// ---- touching groups --------------------------------------------------------------------

struct TouchScene : Match {
  TouchScene() {
    view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, 1, 1),   robot(Side::kLeft, 3, 1, 1.3),
                   robot(Side::kRight, 1, 14, 0), robot(Side::kRight, 2, 1.3, 1), robot(Side::kRight, 3, 1.3, 1.3)};
    view.agent_count = 6;
    play_on();
    step(2);
  }
};

TEST(RefereeFouls, ATouchingPairIsAllowed) {
  TouchScene m;
  for (int i = 0; i < 20; ++i) {
    m.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2)};
    m.step();
  }
  EXPECT_TRUE(m.fouls.empty());
}

TEST(RefereeFouls, ThirdPlayerJoiningAPairIsMovedAwayFromTheGroup) {
  TouchScene m;
  m.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2)};
  m.step();
  // The left team has two of the three: one of its players is the offender (the newcomer when
  // the left team is judged first; either, once the right team's look at the group found it
  // too big).
  m.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2), contact(Side::kLeft, 3, Side::kLeft, 2)};
  const Eigen::Vector3d centre = (m.get(Side::kLeft, 2).torso_m + m.get(Side::kLeft, 3).torso_m + m.get(Side::kRight, 2).torso_m) / 3;
  const RobotView l2 = m.get(Side::kLeft, 2);
  const RobotView l3 = m.get(Side::kLeft, 3);
  m.step();
  ASSERT_EQ(m.fouls.size(), 1u);
  const CommittedFoul f = m.fouls[0];
  EXPECT_EQ(f.type, FoulType::kTouching);
  EXPECT_EQ(f.side, Side::kLeft);
  ASSERT_TRUE(f.unum == 2 || f.unum == 3);
  const RobotView& before = f.unum == 2 ? l2 : l3;
  // AgentRadius straight away from the group's centre (no other robot or the ball in the way).
  const Eigen::Vector2d away = (before.torso_m - centre).head<2>().normalized();
  const Eigen::Vector2d expected = before.torso_m.head<2>() + 0.4 * away;
  EXPECT_TRUE(m.get(Side::kLeft, f.unum).torso_m.head<2>().isApprox(expected, 1e-9))
      << m.get(Side::kLeft, f.unum).torso_m.transpose();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn) << "play goes on";
}

TEST(RefereeFouls, OpponentsWithTheMajorityInTheGroupCommitTheTouchingFoul) {
  TouchScene m;
  m.view.robot_contacts = {contact(Side::kRight, 2, Side::kRight, 3)};
  m.step();
  m.view.robot_contacts = {contact(Side::kRight, 2, Side::kRight, 3), contact(Side::kLeft, 2, Side::kRight, 2)};
  m.step();
  ASSERT_EQ(m.fouls.size(), 1u);
  EXPECT_EQ(m.fouls[0].type, FoulType::kTouching);
  EXPECT_EQ(m.fouls[0].side, Side::kRight);
}

TEST(RefereeFouls, AGoalieJoiningHandsTheTouchingFoulToATeammate) {
  TouchScene m;
  m.get(Side::kLeft, 1).torso_m = {1, 0.7, 0.385};
  m.get(Side::kLeft, 1).bounds_m = Eigen::AlignedBox2d(Eigen::Vector2d(0.9, 0.6), Eigen::Vector2d(1.1, 0.8));
  m.step();
  m.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2)};
  m.step();
  m.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2), contact(Side::kLeft, 1, Side::kLeft, 2)};
  m.step();
  ASSERT_EQ(m.fouls.size(), 1u);
  EXPECT_EQ(m.fouls[0].type, FoulType::kTouching);
  EXPECT_EQ(m.fouls[0].side, Side::kLeft);
  EXPECT_EQ(m.fouls[0].unum, 2) << "goalies are never picked";
}

TEST(RefereeFouls, TouchingGroupsGrowWhilePausedAndAreJudgedWhenPlayResumes) {
  // Separate contacts never make a group of three while the game runs: groups start afresh
  // each cycle.
  TouchScene running;
  running.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2)};
  running.step();
  running.view.robot_contacts = {contact(Side::kLeft, 3, Side::kRight, 2)};
  running.step();
  running.step(5);
  EXPECT_TRUE(running.fouls.empty());

  // While it is paused nothing is reset, so the same two contacts join three robots, and the
  // first cycle of play judges the group.
  TouchScene paused;
  paused.trainer(trainer::SetPlayMode{PlayMode::kGoalLeft});
  paused.step();
  paused.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2)};
  paused.step();
  paused.view.robot_contacts = {contact(Side::kLeft, 3, Side::kRight, 2)};
  paused.step();
  EXPECT_TRUE(paused.fouls.empty());
  paused.play_on();
  paused.step();
  ASSERT_EQ(paused.fouls.size(), 1u);
  EXPECT_EQ(paused.fouls[0].type, FoulType::kTouching);
  EXPECT_EQ(paused.fouls[0].side, Side::kLeft) << "the left team has two of the three";
}

// ---- charging ---------------------------------------------------------------------------

// L2 runs along +x at `speed` into R2, who stands; the ball is at the centre spot.
struct ChargeScene : Match {
  explicit ChargeScene(Eigen::Vector2d at = {5, 5}) {
    view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, at.x(), at.y()), robot(Side::kRight, 1, 14, 0),
                   robot(Side::kRight, 2, at.x() + 0.3, at.y())};
    view.agent_count = 4;
    play_on();
  }
  void run(double speed, int cycles) {
    for (int i = 0; i < cycles; ++i) {
      get(Side::kLeft, 2).velocity_m_s = {speed, 0, 0};
      step();
    }
  }
  void collide() {
    get(Side::kLeft, 2).velocity_m_s = {1, 0, 0};
    const Eigen::Vector3d l = get(Side::kLeft, 2).torso_m;
    const Eigen::Vector3d r = get(Side::kRight, 2).torso_m;
    view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2, (l + r) / 2)};
    step();
  }
};

TEST(RefereeFouls, RunningIntoAStandingOpponentAwayFromTheBallIsCharging) {
  ChargeScene m;
  m.run(1.0, 5);
  m.collide();
  ASSERT_EQ(m.fouls.size(), 1u);
  EXPECT_EQ(m.fouls[0].type, FoulType::kCharging);
  EXPECT_EQ(m.fouls[0].side, Side::kLeft);
  EXPECT_EQ(m.fouls[0].unum, 2);
  // Held in the air for FoulHoldTime, then beside the field away from the ball, like a fallen
  // robot.
  EXPECT_NEAR(m.get(Side::kLeft, 2).torso_m.z(), 1.02, 1e-9);
  m.run(0.0, 25);
  EXPECT_EQ(count(m.fouls, FoulType::kCharging), 26);
  EXPECT_TRUE(m.get(Side::kLeft, 2).torso_m.isApprox(Eigen::Vector3d(-0.6 * 5, -10.5, 0.4)))
      << m.get(Side::kLeft, 2).torso_m.transpose();
  EXPECT_EQ(m.referee.play_mode(), PlayMode::kPlayOn);
}

TEST(RefereeFouls, TooSlowOrJustStartingIsNotCharging) {
  ChargeScene slow;
  slow.run(0.3, 5);  // below ChargingMinSpeed 0.4
  slow.get(Side::kLeft, 2).velocity_m_s = {0.3, 0, 0};
  slow.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2, {5.15, 5, 0.3})};
  slow.step();
  EXPECT_TRUE(slow.fouls.empty());

  // The speed is the mean of the last three cycles: one fast cycle is not enough.
  ChargeScene starting;
  starting.run(0.0, 5);
  starting.collide();
  EXPECT_TRUE(starting.fouls.empty());
}

TEST(RefereeFouls, TouchingTheBallGivesASecondOfImmunityFromCharging) {
  ChargeScene m;
  m.run(1.0, 5);
  m.get(Side::kLeft, 2).touches_ball = true;
  m.run(1.0, 30);
  m.collide();
  EXPECT_TRUE(m.fouls.empty()) << "touched the ball 0.62 s before";
  ChargeScene later;
  later.run(1.0, 5);
  later.get(Side::kLeft, 2).touches_ball = true;
  later.run(1.0, 50);
  later.collide();
  EXPECT_EQ(count(later.fouls, FoulType::kCharging), 1) << "1.02 s after";
}

TEST(RefereeFouls, AGoalieInItsOwnAreaIsNeverCalledForCharging) {
  Match m;
  m.view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kRight, 1, 14, 0), robot(Side::kRight, 2, -13.7, 0)};
  m.play_on();
  for (int i = 0; i < 6; ++i) {
    m.get(Side::kLeft, 1).velocity_m_s = {1, 0, 0};
    if (i == 5) m.view.robot_contacts = {contact(Side::kLeft, 1, Side::kRight, 2, {-13.85, 0, 0.3})};
    m.step();
  }
  EXPECT_TRUE(m.fouls.empty());
}

TEST(RefereeFouls, NearTheBallThePlayerNearerToItHeadingForItIsNotCharging) {
  Match m;
  m.view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, 0, 0), robot(Side::kRight, 1, 14, 0),
                   robot(Side::kRight, 2, 0.1, 0.3)};
  m.ball(-0.6, 0);
  m.play_on();
  for (int i = 0; i < 6; ++i) {
    m.get(Side::kLeft, 2).velocity_m_s = {-1, 0, 0};
    if (i == 5) m.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2, {0.05, 0.15, 0.3})};
    m.step();
  }
  EXPECT_TRUE(m.fouls.empty());
  // The same run from behind the opponent, who is nearer the ball, is charging: the one further
  // from the ball runs into an opponent who stands.
  Match behind;
  behind.view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, 0, 0), robot(Side::kRight, 1, 14, 0),
                        robot(Side::kRight, 2, -0.3, 0)};
  behind.ball(-0.9, 0.3);
  behind.play_on();
  for (int i = 0; i < 6; ++i) {
    behind.get(Side::kLeft, 2).velocity_m_s = {-1, 0, 0};
    if (i == 5) behind.view.robot_contacts = {contact(Side::kLeft, 2, Side::kRight, 2, {-0.15, 0, 0.3})};
    behind.step();
  }
  EXPECT_EQ(count(behind.fouls, FoulType::kCharging), 1);
}

// ---- crowding ---------------------------------------------------------------------------

TEST(RefereeFouls, CrowdingIsOffByDefault) {
  Match m;
  m.view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, 0.3, 0), robot(Side::kLeft, 3, -0.35, 0),
                   robot(Side::kRight, 1, 14, 0), robot(Side::kRight, 2, 0.6, 0.3)};
  m.play_on();
  m.step(20);
  EXPECT_TRUE(m.fouls.empty());
}

TEST(RefereeFouls, WithTheOldDistancesTheSecondNearestToTheBallIsCrowding) {
  RuleParams p;  // the values naosoccersim.rb had before 2017
  p.min_opp_distance = 0.8;
  p.min_2pl_distance = 0.4;
  p.min_3pl_distance = 1.0;
  Match m;
  m.referee = Referee(p, 1);
  m.view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, 0.3, 0), robot(Side::kLeft, 3, -0.35, 0),
                   robot(Side::kRight, 1, 14, 0), robot(Side::kRight, 2, 0.6, 0.3)};
  m.play_on();
  m.step();
  ASSERT_FALSE(m.fouls.empty());
  EXPECT_EQ(m.fouls[0].type, FoulType::kCrowding);
  EXPECT_EQ(m.fouls[0].side, Side::kLeft);
  EXPECT_EQ(m.fouls[0].unum, 3) << "second nearest, 0.35 m from the ball, an opponent 0.67 m from it";
  EXPECT_NEAR(m.get(Side::kLeft, 3).torso_m.z(), 1.02, 1e-9) << "held like a fallen robot";
}

// ---- the safe-reposition search ---------------------------------------------------------

TEST(RefereeFouls, ARepositionedRobotIsNotPutOntoAnother) {
  Match m;
  m.view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, -2.5, 1, 0.1), robot(Side::kLeft, 3, -3, -10.5),
                   robot(Side::kRight, 1, 14, 0)};
  m.view.agent_count = 4;
  m.play_on();
  m.step(750 + 25);
  ASSERT_NEAR(m.get(Side::kLeft, 2).torso_m.z(), 1.26, 1e-9) << "still held";
  m.step();
  // (-3, -10.5) is taken by L3: the nearest free spot one AgentRadius along x away from it.
  EXPECT_TRUE(m.get(Side::kLeft, 2).torso_m.isApprox(Eigen::Vector3d(-3.8, -10.5, 0.4), 1e-9))
      << m.get(Side::kLeft, 2).torso_m.transpose();
}

TEST(RefereeFouls, ARepositionedRobotIsNotPutIntoItsFullPenaltyArea) {
  Match m;
  m.view.robots = {robot(Side::kLeft, 1, -14.5, 0), robot(Side::kLeft, 2, -14, 1), robot(Side::kLeft, 3, -14, -1),
                   robot(Side::kLeft, 4, -13.0, 3.6), robot(Side::kRight, 1, 14, 0)};
  m.view.agent_count = 5;
  m.play_on();
  m.step(3);
  // A ball dropped in the area goes to its front corner (-13.2, 3); L4, within 2 m of it, would
  // be cleared to (-13.0, 0.5), in reach of an area that already holds three: it goes beside it.
  m.ball(-14, 2);
  m.trainer(trainer::DropBall{});
  EXPECT_TRUE(m.view.ball_m.isApprox(Eigen::Vector3d(-13.2, 3, 0.042)));
  EXPECT_TRUE(m.get(Side::kLeft, 4).torso_m.head<2>().isApprox(Eigen::Vector2d(-12.6, 0.5), 1e-9))
      << m.get(Side::kLeft, 4).torso_m.transpose();
}

TEST(RefereeFouls, WithTheSearchOffTheTargetIsUsedAsItIs) {
  RuleParams p;
  p.max_safe_reposition_attempts = 0;  // MaxNumSafeRepositionAttempts 0: straight onto L3
  Match m;
  m.referee = Referee(p, 1);
  m.view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, -2.5, 1, 0.1), robot(Side::kLeft, 3, -3, -10.5),
                   robot(Side::kRight, 1, 14, 0)};
  m.play_on();
  m.step(750 + 26);
  EXPECT_TRUE(m.get(Side::kLeft, 2).torso_m.isApprox(Eigen::Vector3d(-3, -10.5, 0.4), 1e-9));
}

}  // namespace
}  // namespace ssl::standin
