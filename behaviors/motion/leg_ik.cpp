#include "behaviors/motion/leg_ik.hpp"

#include <Eigen/Dense>

#include <algorithm>

namespace ssl::behaviors {

using server_bridge::JointId;

std::array<JointId, 6> leg_joints(Leg leg) {
  if (leg == Leg::kLeft)
    return {JointId::kLHipYawPitch, JointId::kLHipRoll,     JointId::kLHipPitch,
            JointId::kLKnee,        JointId::kLAnklePitch,  JointId::kLAnkleRoll};
  return {JointId::kRHipYawPitch, JointId::kRHipRoll,    JointId::kRHipPitch,
          JointId::kRKnee,        JointId::kRAnklePitch, JointId::kRAnkleRoll};
}

LegIk::LegIk(const agent::ForwardKinematics& fk) : fk_(&fk) {}

int LegIk::foot_body(Leg leg) const { return leg == Leg::kLeft ? fk_->left_foot_body() : fk_->right_foot_body(); }

Eigen::Isometry3d LegIk::spawn_foot(Leg leg) const {
  agent::JointAngles zero{};
  return fk_->compute(zero)[foot_body(leg)];
}

IkResult LegIk::solve(Leg leg, const Eigen::Isometry3d& target, agent::JointAngles& angles,
                      int max_iterations) const {
  const auto& model = fk_->model();
  const auto joints = leg_joints(leg);
  const int foot = foot_body(leg);
  agent::BodyPoses poses;
  IkResult result;
  constexpr double kDamping = 1e-3;
  for (int it = 0; it <= max_iterations; ++it) {
    fk_->compute(angles, poses);
    const Eigen::Isometry3d& now = poses[foot];
    const Eigen::Vector3d dp = target.translation() - now.translation();
    const Eigen::AngleAxisd dr(target.linear() * now.linear().transpose());
    const Eigen::Vector3d dw = dr.angle() * dr.axis();
    result.position_error_m = dp.norm();
    result.rotation_error_rad = std::abs(dr.angle());
    result.iterations = it;
    if (result.position_error_m < 1e-5 && result.rotation_error_rad < 1e-4) break;
    if (it == max_iterations) break;
    Eigen::Matrix<double, 6, 6> jac;
    for (int k = 0; k < 6; ++k) {
      const auto& jm = *model.joint(joints[static_cast<std::size_t>(k)]);
      const auto& child = model.bodies[static_cast<std::size_t>(jm.child_body)];
      const Eigen::Isometry3d& cp = poses[jm.child_body];
      const Eigen::Vector3d axis = cp.linear() * jm.axis;
      const Eigen::Vector3d anchor = cp * (jm.anchor_m - child.centre_m);
      jac.block<3, 1>(0, k) = axis.cross(now.translation() - anchor);
      jac.block<3, 1>(3, k) = axis;
    }
    Eigen::Matrix<double, 6, 1> err;
    err << dp, dw;
    const Eigen::Matrix<double, 6, 6> jjt = jac * jac.transpose() + kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 6, 1> dq = jac.transpose() * jjt.ldlt().solve(err);
    for (int k = 0; k < 6; ++k) {
      const auto id = joints[static_cast<std::size_t>(k)];
      const auto& jm = *model.joint(id);
      auto& q = angles[server_bridge::index_of(id)];
      q = std::clamp(q + std::clamp(dq(k), -0.3, 0.3), jm.min_rad, jm.max_rad);
    }
  }
  return result;
}

}  // namespace ssl::behaviors
