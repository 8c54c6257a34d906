#include "agent/odometry/leg_odometry.hpp"

#include "agent/vision/egocentric.hpp"

namespace ssl::agent {

Eigen::Vector2d LegOdometry::update(
    const ForwardKinematics& fk, const BodyPoses& poses, const Eigen::Matrix3d& level,
    const std::array<std::optional<server_bridge::ForceResistance>, server_bridge::kFootCount>& frp) {
  // The foot (heel and toe of type 4 counted together) that carries more weight supports.
  auto load = [&](server_bridge::Foot a, server_bridge::Foot b) {
    double f = 0;
    for (auto foot : {a, b}) {
      const auto& r = frp[static_cast<std::size_t>(foot)];
      if (r) f += r->force_n.z();
    }
    return f;
  };
  const double left = load(server_bridge::Foot::kLeft, server_bridge::Foot::kLeftToe);
  const double right = load(server_bridge::Foot::kRight, server_bridge::Foot::kRightToe);
  int support = -1;
  if (std::max(left, right) >= params_.min_support_force_n) {
    support = left >= right ? fk.left_foot_body() : fk.right_foot_body();
  }
  if (support < 0) {
    support_body_ = -1;
    return Eigen::Vector2d::Zero();
  }
  const Eigen::Vector2d foot = torso_to_egocentric(level * poses[support].translation()).head<2>();
  Eigen::Vector2d moved = Eigen::Vector2d::Zero();
  if (support == support_body_) moved = last_foot_ - foot;
  support_body_ = support;
  last_foot_ = foot;
  return moved;
}

}  // namespace ssl::agent
