#include "agent/odometry/leg_odometry.hpp"

#include "agent/vision/egocentric.hpp"

namespace ssl::agent {

Eigen::Vector2d LegOdometry::update(
    const ForwardKinematics& fk, const BodyPoses& poses, const Eigen::Matrix3d& level,
    const std::array<std::optional<server_bridge::ForceResistance>, server_bridge::kFootCount>& frp) {
  // A foot's load counts its heel and toe (type 4) together, at the foot body: taken apart, the
  // toes made type 4's odometry worse on the stand-in (90th percentile of the localization
  // error while walking 1.46 m against 0.66 m).
  auto load = [&](server_bridge::Foot a, server_bridge::Foot b) {
    double f = 0;
    for (auto foot : {a, b}) {
      const auto& r = frp[static_cast<std::size_t>(foot)];
      if (r) f += r->force_n.z();
    }
    return f;
  };
  const std::array<double, 2> force = {load(server_bridge::Foot::kLeft, server_bridge::Foot::kLeftToe),
                                       load(server_bridge::Foot::kRight, server_bridge::Foot::kRightToe)};
  const std::array<int, 2> body = {fk.left_foot_body(), fk.right_foot_body()};
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const Eigen::Vector2d now = torso_to_egocentric(level * poses[body[i]].translation()).head<2>();
    const bool loaded = force[i] >= params_.min_support_force_n;
    // Only a foot that was down at both samples stood still on the ground in between.
    if (loaded && feet_[i].loaded) {
      sum += force[i] * (feet_[i].position - now);
      weight += force[i];
    }
    feet_[i] = {loaded, now};
  }
  if (weight > 0) {
    last_moved_ = sum / weight;
    carried_ = 0;
    return last_moved_;
  }
  if (carried_ < params_.carry_cycles) {
    ++carried_;
    return last_moved_;
  }
  last_moved_.setZero();
  return last_moved_;
}

}  // namespace ssl::agent
