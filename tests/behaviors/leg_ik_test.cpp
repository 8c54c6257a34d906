// Leg IK: the feet reach commanded poses, checked through the agent's ForwardKinematics.
#include <gtest/gtest.h>

#include "behaviors/motion/leg_ik.hpp"
#include "behaviors/motion/walk_engine.hpp"

namespace ssl::behaviors {
namespace {

class LegIkTest : public ::testing::TestWithParam<int> {};

TEST_P(LegIkTest, FeetReachCommandedPoses) {
  const auto& model = server_bridge::nao_model(GetParam());
  const agent::ForwardKinematics fk(model);
  const LegIk ik(fk);
  struct Case {
    Eigen::Vector3d offset;
    double yaw, pitch;
  };
  const Case cases[] = {{{0, 0, 0.03}, 0, 0},        {{0, 0.05, 0.04}, 0, 0},  {{0.02, -0.04, 0.05}, 0, 0},
                        {{-0.02, 0.02, 0.06}, 0.2, 0}, {{0, 0, 0.04}, -0.15, 0.1}, {{0.01, 0.03, 0.08}, 0.1, -0.1}};
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const Eigen::Isometry3d spawn = ik.spawn_foot(leg);
    for (const auto& c : cases) {
      Eigen::Isometry3d target = spawn;
      target.translation() += c.offset;
      // The hip yaw-pitch joints turn each foot outward only (protocol.md 6.1: range -90..1 deg).
      const double yaw = leg == Leg::kLeft ? std::abs(c.yaw) : -std::abs(c.yaw);
      target.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(c.pitch, Eigen::Vector3d::UnitX())).toRotationMatrix();
      agent::JointAngles q{};
      for (auto j : leg_joints(leg)) q[server_bridge::index_of(j)] = 0;
      q[server_bridge::index_of(leg_joints(leg)[3])] = -0.5;
      ik.solve(leg, target, q, 60);
      const auto poses = fk.compute(q);
      const auto& foot = poses[leg == Leg::kLeft ? fk.left_foot_body() : fk.right_foot_body()];
      EXPECT_LT((foot.translation() - target.translation()).norm(), 1e-3)
          << "type " << GetParam() << " leg " << (leg == Leg::kLeft ? "L" : "R") << " yaw " << c.yaw << " offset " << c.offset.transpose();
      const Eigen::AngleAxisd err(foot.linear() * target.linear().transpose());
      EXPECT_LT(std::abs(err.angle()), 1e-2) << "type " << GetParam() << " leg " << (leg == Leg::kLeft ? "L" : "R") << " yaw " << c.yaw << " offset " << c.offset.transpose();
      for (auto j : leg_joints(leg)) {
        const auto& jm = *model.joint(j);
        EXPECT_GE(q[server_bridge::index_of(j)], jm.min_rad - 1e-9);
        EXPECT_LE(q[server_bridge::index_of(j)], jm.max_rad + 1e-9);
      }
    }
  }
}

TEST_P(LegIkTest, WalkEngineStandPoseKeepsFeetFlatAndLevel) {
  const auto& model = server_bridge::nao_model(GetParam());
  const agent::ForwardKinematics fk(model);
  const auto& params = default_skill_params(GetParam());
  WalkEngine engine(fk, params);
  const JointTargets t = engine.stand_pose({});
  agent::JointAngles q{};
  for (std::size_t i = 0; i < server_bridge::kJointCount; ++i) q[i] = t.angle_rad[i].value_or(0);
  const auto poses = fk.compute(q);
  const Eigen::Vector3d l = agent::sole_centre(model, poses, fk.left_foot_body());
  const Eigen::Vector3d r = agent::sole_centre(model, poses, fk.right_foot_body());
  EXPECT_NEAR(l.z(), r.z(), 1e-3);
  const double knee = q[server_bridge::index_of(server_bridge::JointId::kLKnee)];
  EXPECT_LT(knee, -0.2) << "standing knees are bent";
}

INSTANTIATE_TEST_SUITE_P(AllTypes, LegIkTest, ::testing::Values(0, 1, 2, 3, 4));

}  // namespace
}  // namespace ssl::behaviors
