#include "agent/odometry/leg_odometry.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssl::agent {
namespace {

using server_bridge::Foot;
using server_bridge::JointId;
using server_bridge::index_of;
constexpr double kDeg = std::numbers::pi / 180;

std::array<std::optional<server_bridge::ForceResistance>, server_bridge::kFootCount> contact(double left_n, double right_n) {
  std::array<std::optional<server_bridge::ForceResistance>, server_bridge::kFootCount> frp{};
  if (left_n > 0) frp[static_cast<std::size_t>(Foot::kLeft)] = server_bridge::ForceResistance{{0, 0, 0}, {0, 0, left_n}};
  if (right_n > 0) frp[static_cast<std::size_t>(Foot::kRight)] = server_bridge::ForceResistance{{0, 0, 0}, {0, 0, right_n}};
  return frp;
}

TEST(LegOdometry, StandingStillDoesNotMove) {
  const ForwardKinematics fk(server_bridge::nao_model(0));
  LegOdometry odo;
  const BodyPoses poses = fk.compute(JointAngles{});
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(odo.update(fk, poses, Eigen::Matrix3d::Identity(), contact(22.6, 22.6)), Eigen::Vector2d::Zero());
  }
}

// Standing on the right foot and swinging that leg back by 10 deg at the hip pushes the torso
// forward: the foot centre hangs (0, 0.035, -0.26) from the hip pitch anchor and turns by -10 deg
// about x, so it moves by (0.035 (cos - 1) + 0.26 sin(-10 deg)) in y.
TEST(LegOdometry, SupportLegSwingMovesTheTorsoTheOtherWay) {
  const ForwardKinematics fk(server_bridge::nao_model(0));
  LegOdometry odo;
  JointAngles q{};
  odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(0, 40));
  q[index_of(JointId::kRHipPitch)] = -10 * kDeg;
  const Eigen::Vector2d d = odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(0, 40));
  const double foot_dy = 0.035 * (std::cos(10 * kDeg) - 1) - 0.26 * std::sin(10 * kDeg);
  EXPECT_NEAR(d.x(), -foot_dy, 1e-9);
  EXPECT_NEAR(d.y(), 0, 1e-9);
  // The swing leg (no force) moving does nothing.
  q[index_of(JointId::kLHipPitch)] = 30 * kDeg;
  EXPECT_NEAR(odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(0, 40)).norm(), 0, 1e-12);
  // The left foot landing does not count before it has stood still for a cycle: no jump.
  EXPECT_EQ(odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(40, 10)), Eigen::Vector2d::Zero());
  // In the air (no FRP at all) nothing is known: the last motion (none here) is carried.
  EXPECT_EQ(odo.update(fk, fk.compute(JointAngles{}), Eigen::Matrix3d::Identity(), contact(0, 0)), Eigen::Vector2d::Zero());
}

// With both feet down, the torso's motion is the load-weighted mean of what each foot says, so
// a change of support loses no cycle of motion.
TEST(LegOdometry, BothFeetDownWeighTheirLoads) {
  const ForwardKinematics fk(server_bridge::nao_model(0));
  LegOdometry odo;
  JointAngles q{};
  odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(10, 30));
  q[index_of(JointId::kRHipPitch)] = -10 * kDeg;  // only the right foot moves in the torso frame
  const Eigen::Vector2d d = odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(10, 30));
  const double foot_dy = 0.035 * (std::cos(10 * kDeg) - 1) - 0.26 * std::sin(10 * kDeg);
  EXPECT_NEAR(d.x(), -foot_dy * 30 / 40, 1e-9);
}

// A flight phase or a landing carries the last motion on for carry_cycles, then says nothing.
TEST(LegOdometry, NoFootDownCarriesTheLastMotionBriefly) {
  const ForwardKinematics fk(server_bridge::nao_model(0));
  LegOdometry odo({5.0, 2});
  JointAngles q{};
  odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(0, 40));
  q[index_of(JointId::kRHipPitch)] = -10 * kDeg;
  const Eigen::Vector2d d = odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(0, 40));
  ASSERT_GT(d.x(), 0.01);
  EXPECT_EQ(odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(0, 0)), d);
  EXPECT_EQ(odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(0, 0)), d);
  EXPECT_EQ(odo.update(fk, fk.compute(q), Eigen::Matrix3d::Identity(), contact(0, 0)),
            Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace ssl::agent
