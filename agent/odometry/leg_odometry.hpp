#pragma once
// How far the torso moved over the ground since the last cycle, from the legs: while a foot
// stands on the ground (its FRP is sent only in contact, protocol.md 5 and 13.6) it does not
// move, so the torso moves by the opposite of that foot's displacement in the levelled torso
// frame. The heading change comes from the gyro (orientation_filter.hpp), not from here.
#include <Eigen/Core>

#include <array>
#include <optional>

#include "agent/kinematics/forward_kinematics.hpp"
#include "server_bridge/percept/percept.hpp"

namespace ssl::agent {

struct LegOdometryParams {
  double min_support_force_n = 5.0;  // standing reads about 22 N per foot (fixtures README)
};

class LegOdometry {
 public:
  explicit LegOdometry(LegOdometryParams params = {}) : params_(params) {}

  // Torso translation since the previous call, robot frame (x forward, y left). Zero while no
  // foot carries weight and on the first cycle after the support foot changed.
  Eigen::Vector2d update(const ForwardKinematics& fk, const BodyPoses& poses, const Eigen::Matrix3d& level,
                         const std::array<std::optional<server_bridge::ForceResistance>, server_bridge::kFootCount>& frp);

 private:
  LegOdometryParams params_;
  int support_body_ = -1;
  Eigen::Vector2d last_foot_ = Eigen::Vector2d::Zero();
};

}  // namespace ssl::agent
