#include "agent/kinematics/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "trace_csv.hpp"

namespace ssl::agent {
namespace {

using server_bridge::JointId;
using server_bridge::index_of;
using server_bridge::nao_model;
constexpr double kDeg = std::numbers::pi / 180;

JointAngles zeros() { return JointAngles{}; }

void expect_vec(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-9) {
  EXPECT_NEAR((a - b).norm(), 0, tol) << "got " << a.transpose() << " expected " << b.transpose();
}

TEST(ForwardKinematics, ZeroPoseIsTheSpawnPoseForEveryType) {
  for (int t = 0; t < server_bridge::kNaoTypeCount; ++t) {
    const auto& model = nao_model(t);
    const ForwardKinematics fk(model);
    const BodyPoses poses = fk.compute(zeros());
    ASSERT_EQ(poses.pose.size(), model.bodies.size());
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      expect_vec(poses.pose[b].translation(), model.bodies[b].centre_m);
      EXPECT_TRUE(poses.pose[b].linear().isIdentity(1e-12)) << model.bodies[b].name;
    }
    expect_vec(fk.camera_pose(zeros()).translation(), {0, 0, 0.155});
  }
}

TEST(ForwardKinematics, HeadYawTurnsTheCameraLeft) {
  const ForwardKinematics fk(nao_model(0));
  JointAngles q = zeros();
  q[index_of(JointId::kNeckYaw)] = 90 * kDeg;
  const Eigen::Isometry3d cam = fk.camera_pose(q);
  // The head turns about z through (0, 0, 0.09): its centre on the axis stays, its forward (+y)
  // now points to the robot's left (-x).
  expect_vec(cam.translation(), {0, 0, 0.155});
  expect_vec(cam.linear() * Eigen::Vector3d::UnitY(), {-1, 0, 0});
  // And the full pass agrees with the camera-only chain.
  const BodyPoses poses = fk.compute(q);
  EXPECT_TRUE(poses[fk.camera_body()].isApprox(cam, 1e-12));
}

TEST(ForwardKinematics, HeadPitchTurnsAboutTheNeckAnchor) {
  const ForwardKinematics fk(nao_model(0));
  JointAngles q = zeros();
  q[index_of(JointId::kNeckPitch)] = 90 * kDeg;
  // Anchor (0, 0, 0.15), head centre 0.005 above it; +90 deg about +x swings +z to -y.
  const Eigen::Isometry3d cam = fk.camera_pose(q);
  expect_vec(cam.translation(), {0, -0.005, 0.15});
  expect_vec(cam.linear() * Eigen::Vector3d::UnitY(), {0, 0, 1});  // positive pitch looks up
}

// Knee bent by -90 deg: the foot turns about the knee anchor (H, -0.005, -0.195 + T), which it
// hangs below by (0, 0.03, -0.085 + A) (protocol.md 13.4-13.5); that offset swings to (0, z, -y).
TEST(ForwardKinematics, KneeBendMovesTheFootForTypes013) {
  struct Case {
    int type;
    double h, t, a;
  };
  for (const Case c : {Case{0, 0.055, -0.04, -0.055}, Case{1, 0.055, -0.05832, -0.07332},
                       Case{3, 0.072954143, -0.067868424, -0.082868424}}) {
    const ForwardKinematics fk(nao_model(c.type));
    JointAngles q = zeros();
    q[index_of(JointId::kRKnee)] = -90 * kDeg;
    const BodyPoses poses = fk.compute(q);
    const Eigen::Vector3d knee(c.h, -0.005, -0.195 + c.t);
    const Eigen::Vector3d foot_spawn(c.h, 0.025, -0.28 + c.t + c.a);
    const Eigen::Vector3d off = foot_spawn - knee;
    expect_vec(poses[fk.right_foot_body()].translation(), knee + Eigen::Vector3d(0, off.z(), -off.y()));
    // The left foot did not move.
    expect_vec(poses[fk.left_foot_body()].translation(), {-c.h, 0.025, -0.28 + c.t + c.a});
    // Hip to sole, straight leg: 0.115 + thigh + shank + 0.05 (ankle to sole) below the torso.
    const BodyPoses straight = fk.compute(zeros());
    const double sole = sole_centre(fk.model(), straight, fk.left_foot_body()).z();
    EXPECT_NEAR(sole, -0.28 + c.t + c.a - 0.01, 1e-9) << c.type;
  }
}

TEST(ForwardKinematics, HipPitchSwingsTheStraightLegForward) {
  const ForwardKinematics fk(nao_model(0));
  JointAngles q = zeros();
  q[index_of(JointId::kLHipPitch)] = 90 * kDeg;
  // Foot centre (-0.055, 0.025, -0.375) about the hip anchor (-0.055, -0.01, -0.115).
  expect_vec(fk.compute(q)[fk.left_foot_body()].translation(), {-0.055, -0.01 + 0.26, -0.115 + 0.035});
}

TEST(ForwardKinematics, Type4ToeTurnsAboutItsOwnAxis) {
  const ForwardKinematics fk(nao_model(4));
  ASSERT_GE(fk.right_toe_body(), 0);
  JointAngles q = zeros();
  q[index_of(JointId::kRToe)] = 90 * kDeg;
  const BodyPoses poses = fk.compute(q);
  // Toe anchor (H, 0.069482344, -0.385); toe centre (H, 0.087241172, -0.38) is (0, L/2, 0.005)
  // from it (L = 0.035517656), which +90 deg about x turns into (0, -0.005, L/2).
  expect_vec(poses[fk.right_toe_body()].translation(), {0.055, 0.069482344 - 0.005, -0.385 + 0.017758828}, 1e-8);
  expect_vec(poses[fk.right_toe_body()].linear() * Eigen::Vector3d::UnitY(), {0, 0, 1});
  // The foot itself stays.
  expect_vec(poses[fk.right_foot_body()].translation(), {0.055, 0.007241172, -0.375});
  EXPECT_EQ(ForwardKinematics(nao_model(0)).right_toe_body(), -1);
}

TEST(ForwardKinematics, CrouchKeepsTheFootLevelAndLowersTheTorsoAsMeasured) {
  const ForwardKinematics fk(nao_model(0));
  JointAngles q = zeros();
  for (auto [hip, knee, ankle] : {std::tuple{JointId::kLHipPitch, JointId::kLKnee, JointId::kLAnklePitch},
                                  {JointId::kRHipPitch, JointId::kRKnee, JointId::kRAnklePitch}}) {
    q[index_of(hip)] = 30 * kDeg;
    q[index_of(knee)] = -60 * kDeg;
    q[index_of(ankle)] = 30 * kDeg;
  }
  const BodyPoses poses = fk.compute(q);
  EXPECT_TRUE(poses[fk.left_foot_body()].linear().isIdentity(1e-12));
  // Hip (z -0.115) to knee is (0, 0.005, -0.12) and turns by +30 deg; knee to ankle is
  // (0, 0, -0.10) and turns by -30 deg; ankle to sole stays (0, ., -0.05).
  const double sole = sole_centre(fk.model(), poses, fk.left_foot_body()).z();
  const double s30 = std::sin(30 * kDeg), c30 = std::cos(30 * kDeg);
  EXPECT_NEAR(sole, -0.115 + (0.005 * s30 - 0.12 * c30) - 0.10 * c30 - 0.05, 1e-9);
  // The real crouch trace (hip +30 / knee -60 / ankle +30) lowered the head from 0.54 to 0.51.
  testing::TraceCsv trace("crouch.percepts.csv");
  double crouched_head_z = 1;
  for (std::size_t r = 0; r < trace.rows(); ++r) {
    if (trace.text(r, "phase") == "crouch_hold" && trace.get(r, "mypos_z")) crouched_head_z = *trace.get(r, "mypos_z");
  }
  EXPECT_NEAR(-sole + 0.155, crouched_head_z, 0.012);
}

TEST(ForwardKinematics, JointAnglesFromPerceptKeepUnreportedJoints) {
  std::array<std::optional<double>, server_bridge::kJointCount> hj{};
  hj[index_of(JointId::kNeckYaw)] = 0.5;
  JointAngles prev = zeros();
  prev[index_of(JointId::kLKnee)] = -0.3;
  const JointAngles a = joint_angles_from(hj, prev);
  EXPECT_EQ(a[index_of(JointId::kNeckYaw)], 0.5);
  EXPECT_EQ(a[index_of(JointId::kLKnee)], -0.3);
}

}  // namespace
}  // namespace ssl::agent
