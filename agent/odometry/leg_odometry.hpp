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
  // Cycles with no foot on the ground over both samples (a landing, a flight phase of a fast
  // gait) that carry the last cycle's motion on, before the odometry says nothing moved.
  int carry_cycles = 2;
};

class LegOdometry {
 public:
  explicit LegOdometry(LegOdometryParams params = {}) : params_(params) {}

  // Torso translation since the previous call, robot frame (x forward, y left): the
  // load-weighted mean over the feet that carried weight in this cycle and the last one, so a
  // change of support foot loses nothing while both feet are down; with no such foot, the last
  // motion for up to carry_cycles, then zero.
  Eigen::Vector2d update(const ForwardKinematics& fk, const BodyPoses& poses, const Eigen::Matrix3d& level,
                         const std::array<std::optional<server_bridge::ForceResistance>, server_bridge::kFootCount>& frp);

 private:
  struct FootTrack {
    bool loaded = false;  // carried weight at the last update
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
  };
  LegOdometryParams params_;
  std::array<FootTrack, 2> feet_{};  // left, right
  Eigen::Vector2d last_moved_ = Eigen::Vector2d::Zero();
  int carried_ = 0;
};

}  // namespace ssl::agent
