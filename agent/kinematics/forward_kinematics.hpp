#pragma once
// Forward kinematics of a NAO hetero type from its robot model (protocol.md 13.4-13.5): every
// joint is a hinge about its axis through its anchor, both given in the torso frame of the spawn
// pose, where every body is axis-aligned and every angle reads 0. A body's pose is its parent's
// displacement from spawn composed with its own joint's rotation, applied to its spawn frame.
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <vector>

#include "server_bridge/robot/joint_id.hpp"
#include "server_bridge/robot/robot_model.hpp"

namespace ssl::agent {

// Joint angles in radians, indexed by JointId; a joint the type lacks is ignored.
using JointAngles = std::array<double, server_bridge::kJointCount>;

// Pose of every body relative to the torso frame (+x right, +y forward, +z up), by body index
// of the model: a point p in the body's frame is at pose * p in the torso frame.
struct BodyPoses {
  std::vector<Eigen::Isometry3d> pose;

  const Eigen::Isometry3d& operator[](int body) const { return pose[static_cast<std::size_t>(body)]; }
};

class ForwardKinematics {
 public:
  explicit ForwardKinematics(const server_bridge::RobotModel& model);

  const server_bridge::RobotModel& model() const { return *model_; }

  // All bodies; `out` is resized once and reused.
  void compute(const JointAngles& angles, BodyPoses& out) const;
  BodyPoses compute(const JointAngles& angles) const;

  // The camera (head body) pose alone, walking only its chain (the vision perceptor sits at the
  // head centre, protocol.md 5.1 and traces/README.md: mypos is the head centre).
  Eigen::Isometry3d camera_pose(const JointAngles& angles) const;

  int camera_body() const { return model_->camera_body; }
  int left_foot_body() const { return left_foot_; }
  int right_foot_body() const { return right_foot_; }
  // Toes of type 4, -1 on the other types.
  int left_toe_body() const { return left_toe_; }
  int right_toe_body() const { return right_toe_; }

 private:
  // Displacement of a body from its spawn pose, as a rigid transform of the torso frame.
  Eigen::Isometry3d joint_motion(int body, const JointAngles& angles) const;

  const server_bridge::RobotModel* model_;
  std::vector<int> joint_of_body_;  // index into model.joints; -1 for the torso
  std::vector<Eigen::Isometry3d> spawn_;
  int left_foot_ = -1;
  int right_foot_ = -1;
  int left_toe_ = -1;
  int right_toe_ = -1;
};

// The lowest point of a foot (or toe) box in the torso frame: the centre of its bottom face.
Eigen::Vector3d sole_centre(const server_bridge::RobotModel& model, const BodyPoses& poses, int foot_body);

// Joint angles read from a percept's HJ values; joints not reported keep `previous`.
JointAngles joint_angles_from(const std::array<std::optional<double>, server_bridge::kJointCount>& hj,
                              const JointAngles& previous);

}  // namespace ssl::agent
