// The self-collision freeze (protocol.md 13.7; docs/standin_self_collision.md): the geometric
// test with the real server's quirks, the rule's timing on synthetic poses, and the whole game
// driving one robot's joints in-process.
#include "server_bridge/standin/rules/self_collision.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/logging/logging.hpp"
#include "server_bridge/standin/game/simulation.hpp"

namespace ssl::standin {
namespace {

using server_bridge::JointId;
using enum server_bridge::JointId;

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d generic_rotation() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

// ---- the geometric test ----

TEST(BoxesCollide, TheToleranceShrinksTheBoxes) {
  const OrientedBox a{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), {0.2, 0.2, 0.2}};
  OrientedBox b{Eigen::Vector3d::Zero(), generic_rotation(), {0.2, 0.2, 0.2}};
  EXPECT_TRUE(boxes_collide(a, b, 0.04));  // concentric
  // Boxes 0.03 m apart are not "within the tolerance": without a tolerance they do not touch,
  // and with one they still do not.
  b.centre_m = {0.5, 0, 0};
  EXPECT_FALSE(boxes_collide(a, b, 0.0));
  EXPECT_FALSE(boxes_collide(a, b, 0.04));
  // Overlapping a little: a hit without a tolerance, none with 0.04.
  b.rotation = Eigen::Matrix3d::Identity() * Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 1).normalized());
  for (double x = 0.4; x > 0; x -= 0.001) {
    b.centre_m = {x, 0, 0};
    if (boxes_collide(a, b, 0.0)) break;
  }
  ASSERT_TRUE(boxes_collide(a, b, 0.0));
  EXPECT_FALSE(boxes_collide(a, b, 0.04));
}

TEST(BoxesCollide, ParallelAxesAreNeverAHit) {
  // Any axis of one box parallel to any of the other's gives a zero cross product, which the
  // unscaled tolerance always "separates": concentric identical boxes do not collide.
  const OrientedBox a{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), {0.2, 0.2, 0.2}};
  OrientedBox b = a;
  EXPECT_FALSE(boxes_collide(a, b, 0.04));
  EXPECT_TRUE(boxes_collide(a, b, 0.0));
  b.rotation = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()).toRotationMatrix();  // x axes shared
  EXPECT_FALSE(boxes_collide(a, b, 0.04));
  b.rotation = generic_rotation();
  EXPECT_TRUE(boxes_collide(a, b, 0.04));
}

// ---- the rule on synthetic poses ----

SelfCollisionRobot spawn_pose(int type) {
  const auto& m = server_bridge::nao_model(type);
  SelfCollisionRobot r{0, &m, {}, {}};
  for (const auto& b : m.bodies) {
    r.body_centres_m.push_back(b.centre_m);
    r.body_rotations.push_back(Eigen::Matrix3d::Identity());
  }
  return r;
}

// The right lower arm pushed into the left one, turned so that no axes are parallel.
SelfCollisionRobot arms_crossed() {
  SelfCollisionRobot r = spawn_pose(0);
  const auto& m = *r.model;
  const auto right = static_cast<std::size_t>(m.body_index("rlowerarm"));
  r.body_centres_m[right] = m.bodies[static_cast<std::size_t>(m.body_index("llowerarm"))].centre_m;
  r.body_rotations[right] = generic_rotation();
  return r;
}

std::vector<JointId> frozen_of(const SelfCollisionRule& rule) {
  std::vector<JointId> out;
  for (std::size_t j = 0; j < server_bridge::kJointCount; ++j) {
    if (rule.frozen(0, static_cast<JointId>(j))) out.push_back(static_cast<JointId>(j));
  }
  return out;
}

TEST(SelfCollisionRule, SpawnPoseOfEveryTypeIsNeverAHit) {
  for (int type = 0; type < server_bridge::kNaoTypeCount; ++type) {
    SelfCollisionRule rule;
    const auto events = rule.step({spawn_pose(type)}, 1.0, false);
    EXPECT_TRUE(events.hits.empty()) << "type " << type;
  }
}

TEST(SelfCollisionRule, AHitFreezesTheEffectorsOfBothBoxes) {
  SelfCollisionRule rule;
  const auto events = rule.step({arms_crossed()}, 10.0, false);
  ASSERT_EQ(events.hits.size(), 1u);
  const std::vector<JointId> both{kRShoulderPitch, kRShoulderYaw, kRArmRoll, kRElbow,
                                  kLShoulderPitch, kLShoulderYaw, kLArmRoll, kLElbow};
  EXPECT_EQ(frozen_of(rule), both);
  EXPECT_EQ(events.changes.size(), both.size());
}

TEST(SelfCollisionRule, FrozenForOneSecondThenNotAgainForTwo) {
  SelfCollisionRule rule;
  const double t0 = 10.0;
  int cycle = 0;
  int released_at = -1;
  int refrozen_at = -1;
  // Collided all the time, one cycle after another, with game time summed as the referee does.
  double t = t0;
  for (; cycle <= 200; ++cycle, t += 0.02) {
    rule.step({arms_crossed()}, t, false);
    const bool frozen = rule.frozen(0, kRElbow);
    if (cycle == 0) {
      ASSERT_TRUE(frozen);
    }
    if (released_at < 0 && cycle > 0 && !frozen) released_at = cycle;
    if (released_at > 0 && refrozen_at < 0 && frozen) refrozen_at = cycle;
  }
  EXPECT_EQ(released_at, 50);   // released in the cycle 1 s after: commands of 50 cycles ignored
  EXPECT_EQ(refrozen_at, 151);  // the cool-down ends 3 s after; the next cycle may freeze again
}

TEST(SelfCollisionRule, PausedReleasesAtOnceAndClearsTheCoolDown) {
  SelfCollisionRule rule;
  rule.step({arms_crossed()}, 10.0, false);
  ASSERT_TRUE(rule.frozen(0, kRElbow));
  auto events = rule.step({arms_crossed()}, 10.02, true);
  EXPECT_TRUE(events.hits.empty());
  EXPECT_FALSE(rule.frozen(0, kRElbow));
  EXPECT_EQ(events.changes.size(), 8u);
  rule.step({arms_crossed()}, 10.04, false);
  EXPECT_TRUE(rule.frozen(0, kRElbow));  // no cool-down left
}

TEST(SelfCollisionRule, NotCollideWithPairsAreSkipped) {
  // The thigh pushed into the torso: listed, so no hit.
  SelfCollisionRobot r = spawn_pose(0);
  const auto thigh = static_cast<std::size_t>(r.model->body_index("rthigh"));
  r.body_centres_m[thigh] = Eigen::Vector3d::Zero();
  r.body_rotations[thigh] = generic_rotation();
  SelfCollisionRule rule;
  EXPECT_TRUE(rule.step({r}, 1.0, false).hits.empty());
}

// ---- the game, one robot driven by joint commands ----

class SelfCollisionGame : public ::testing::Test {
 protected:
  void start(int type, bool play_on) {
    core::configure_logging({spdlog::level::warn, ""});
    SimulationOptions o;
    o.noise = false;
    sim_ = std::make_unique<Simulation>(o);
    client_ = sim_->add_client();
    sim_->receive(client_, "(scene rsg/agent/nao/nao_hetero.rsg " + std::to_string(type) + ")(syn)");
    sim_->step();
    sim_->receive(client_, "(init (unum 1)(teamname A))(syn)");
    sim_->step();
    if (play_on) set_mode("PlayOn");
  }
  void set_mode(const std::string& mode) { sim_->receive_trainer("(playMode " + mode + ")"); }

  double angle(JointId j) const { return *sim_->world().joint_angle_rad(0, j); }
  bool frozen(JointId j) const { return sim_->world().frozen(0, j); }
  std::vector<JointId> frozen_joints() const {
    std::vector<JointId> out;
    for (std::size_t j = 0; j < server_bridge::kJointCount; ++j) {
      if (frozen(static_cast<JointId>(j))) out.push_back(static_cast<JointId>(j));
    }
    return out;
  }

  // One cycle; each named joint is sent a velocity toward its target (an agent's P control).
  void drive(const std::map<JointId, double>& target_rad) {
    std::string msg;
    for (const auto& [j, target] : target_rad) {
      const double v = std::clamp(10.0 * (target - angle(j)), -5.0, 5.0);
      msg += "(" + std::string(server_bridge::effector_name(j)) + " " + std::to_string(v) + ")";
    }
    push(msg);
  }
  void push(const std::string& msg) {
    sim_->receive(client_, msg + "(syn)");
    sim_->step();
  }

  std::unique_ptr<Simulation> sim_;
  int client_ = -1;
};

// A right-arm pose whose lower arm sinks into the torso deeply enough for the real test,
// with no box axis parallel to a torso axis.
const std::map<JointId, double> kArmInTorso{
    {kRShoulderPitch, -74 * kDeg}, {kRShoulderYaw, -1 * kDeg}, {kRArmRoll, -28 * kDeg}, {kRElbow, 61 * kDeg}};
const std::map<JointId, double> kArmAway{{kRShoulderPitch, 0}, {kRElbow, 0}};
const std::vector<JointId> kRightArm{kRShoulderPitch, kRShoulderYaw, kRArmRoll, kRElbow};

TEST_F(SelfCollisionGame, StandingInTheSpawnPoseIsNeverFrozen) {
  for (int type = 0; type < server_bridge::kNaoTypeCount; ++type) {
    start(type, true);
    for (int k = 0; k < 250; ++k) {
      push("(he1 0)(rle3 0)(lle3 0)");
      ASSERT_TRUE(frozen_joints().empty()) << "type " << type << " cycle " << k;
    }
  }
}

TEST_F(SelfCollisionGame, LowerArmInTheTorsoFreezesThatArmForOneSecond) {
  start(0, true);
  int k = 0;
  for (; k < 200 && frozen_joints().empty(); ++k) drive(kArmInTorso);
  ASSERT_EQ(frozen_joints(), kRightArm) << "after " << k << " cycles";

  // Cycles counted from the one whose check froze the arm.
  int cycle = 0;
  auto next = [&](const std::string& msg) {
    push(msg);
    ++cycle;
  };
  // Frozen: commands write velocity 0, so the arm stays where it is.
  next("(rae1 3)(rae4 -3)");
  const double pitch = angle(kRShoulderPitch);
  const double elbow = angle(kRElbow);
  while (cycle < 49) {
    next("(rae1 3)(rae4 -3)");
    ASSERT_EQ(frozen_joints(), kRightArm) << "cycle " << cycle << " after the freeze";
  }
  EXPECT_NEAR(angle(kRShoulderPitch), pitch, 1 * kDeg);
  EXPECT_NEAR(angle(kRElbow), elbow, 1 * kDeg);
  next("(rae1 3)(rae4 -3)");  // 1 s after the freeze: released after this cycle's step
  EXPECT_TRUE(frozen_joints().empty());

  // Released: the same commands move the arm again.
  for (int i = 0; i < 8; ++i) next("(rae1 3)(rae4 -3)");
  EXPECT_GT(angle(kRShoulderPitch) - pitch, 10 * kDeg);
  EXPECT_LT(angle(kRElbow) - elbow, -10 * kDeg);

  // Back into the torso: no new freeze while the 3 s cool-down lasts (it ends after cycle 150),
  // then at once.
  while (cycle < 150) {
    drive(kArmInTorso);
    ++cycle;
    ASSERT_TRUE(frozen_joints().empty()) << cycle << " cycles after the freeze";
  }
  drive(kArmInTorso);
  EXPECT_EQ(frozen_joints(), kRightArm);
}

TEST_F(SelfCollisionGame, AFreezeIsAFoulThatTheNextMonitorMessageCarries) {
  start(0, true);
  sim_->monitor_update(true);
  int k = 0;
  for (; k < 200 && frozen_joints().empty(); ++k) drive(kArmInTorso);
  ASSERT_EQ(frozen_joints(), kRightArm);
  ASSERT_EQ(sim_->fouls().size(), 1u) << "one hit froze the arm";
  EXPECT_EQ(sim_->fouls().front(), (server_bridge::Foul{1, server_bridge::FoulType::kSelfCollision, Side::kLeft, 1}));
  // (foul index type team unum), once: the next message has it, the one after does not.
  const std::string update = sim_->monitor_update(false);
  EXPECT_NE(update.substr(0, update.find("(RDS")).find("(foul 1 7 1 1)"), std::string::npos) << update.substr(0, 200);
  EXPECT_EQ(sim_->monitor_update(false).find("(foul"), std::string::npos);
}

TEST_F(SelfCollisionGame, ANewMonitorsHeaderTakesThePendingFouls) {
  start(0, true);
  sim_->monitor_update(true);
  for (int k = 0; k < 200 && frozen_joints().empty(); ++k) drive(kArmInTorso);
  ASSERT_EQ(sim_->fouls_recorded(), 1);
  // The server's single foul item: the header built for a monitor that connects now gets the
  // foul, and the message that then goes to every monitor does not.
  const std::string header = sim_->monitor_header();
  EXPECT_NE(header.find("(foul 1 7 1 1)"), std::string::npos);
  EXPECT_EQ(sim_->monitor_update(false).find("(foul"), std::string::npos);
}

TEST_F(SelfCollisionGame, NotCheckedWhileThePlayModePausesTheGame) {
  start(0, false);  // BeforeKickOff
  for (int k = 0; k < 120; ++k) {
    drive(kArmInTorso);
    ASSERT_TRUE(frozen_joints().empty()) << "cycle " << k;
  }
  set_mode("PlayOn");
  drive(kArmInTorso);
  EXPECT_EQ(frozen_joints(), kRightArm);
  set_mode("BeforeKickOff");  // pausing releases everything at once
  drive(kArmInTorso);
  EXPECT_TRUE(frozen_joints().empty());
}

TEST_F(SelfCollisionGame, WithoutTheRefereeTheHeldPlayModeDecides) {
  core::configure_logging({spdlog::level::warn, ""});
  SimulationOptions o;
  o.noise = false;
  o.referee = false;
  sim_ = std::make_unique<Simulation>(o);
  client_ = sim_->add_client();
  sim_->receive(client_, "(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  sim_->step();
  push("(init (unum 1)(teamname A))");
  for (int k = 0; k < 120; ++k) {
    drive(kArmInTorso);
    ASSERT_TRUE(frozen_joints().empty()) << "cycle " << k;
  }
  set_mode("PlayOn");
  drive(kArmInTorso);
  EXPECT_EQ(frozen_joints(), kRightArm);
}

}  // namespace
}  // namespace ssl::standin
