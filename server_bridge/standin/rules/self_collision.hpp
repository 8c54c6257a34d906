#pragma once
// The referee's self-collision freeze of rcssserver3d 0.7.3 (protocol.md 13.7;
// docs/standin_self_collision.md): once per cycle, while the game is not paused, each robot's
// box colliders are tested against each other; a hit freezes the effectors both boxes list for
// 1 s of game time, and those cannot be frozen again for 2 s more. Physics-free: it reads the
// body poses and returns what to freeze and release.
#include <Eigen/Core>

#include <array>
#include <map>
#include <optional>
#include <vector>

#include "server_bridge/robot/robot_model.hpp"

namespace ssl::standin {

struct OrientedBox {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: the box's axes in world
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};

// The real server's separating-axis test, quirks included: the tolerance shrinks the boxes
// (they must interpenetrate by more than it on every face axis), and it is added unscaled to
// the unnormalised cross-product axes, so boxes with any two nearly parallel axes never hit.
bool boxes_collide(const OrientedBox& a, const OrientedBox& b, double tolerance_m);

struct SelfCollisionParams {
  double tolerance_m = 0.04;   // SelfCollisionsTolerance
  double frozen_time_s = 1.0;  // SelfCollisionJointFrozenTime
  double thaw_time_s = 2.0;    // SelfCollisionJointThawTime
  bool freeze = true;          // FoulOnSelfCollisions (with SelfCollisionBeamPenalty false)
  double step_s = 0.02;        // slack at the time boundaries: half of it
};

struct SelfCollisionRobot {
  int robot = -1;  // the caller's handle
  const server_bridge::RobotModel* model = nullptr;
  std::vector<Eigen::Vector3d> body_centres_m;  // as model->bodies
  std::vector<Eigen::Matrix3d> body_rotations;  // as model->bodies
};

struct SelfCollisionHit {
  int robot = -1;
  int body_a = -1;
  int body_b = -1;
  std::vector<server_bridge::JointId> frozen;  // newly frozen by this hit
};

struct FreezeChange {
  int robot = -1;
  server_bridge::JointId joint{};
  bool frozen = false;
};

struct SelfCollisionEvents {
  std::vector<SelfCollisionHit> hits;
  std::vector<FreezeChange> changes;  // in order; apply all of them
};

class SelfCollisionRule {
 public:
  explicit SelfCollisionRule(SelfCollisionParams params = {}) : params_(params) {}

  // After the physics step and the referee of a cycle, with that cycle's game time and pause
  // flag. While paused, everything frozen is released and every cool-down cleared.
  SelfCollisionEvents step(const std::vector<SelfCollisionRobot>& robots, double game_time_s, bool paused);
  // The robot left the field.
  void forget(int robot) { clocks_.erase(robot); }

  bool frozen(int robot, server_bridge::JointId joint) const;

 private:
  struct JointClock {
    std::optional<double> frozen_at_s;  // set until the cool-down ends
    bool frozen = false;
  };
  using RobotClocks = std::array<JointClock, server_bridge::kJointCount>;
  void check(const SelfCollisionRobot& r, double now_s, SelfCollisionEvents& out);

  SelfCollisionParams params_;
  std::map<int, RobotClocks> clocks_;
};

}  // namespace ssl::standin
