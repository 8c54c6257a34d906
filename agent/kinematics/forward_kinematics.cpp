#include "agent/kinematics/forward_kinematics.hpp"

#include <stdexcept>

namespace ssl::agent {

namespace {

int required_body(const server_bridge::RobotModel& model, const char* name) {
  const int b = model.body_index(name);
  if (b < 0) throw std::invalid_argument(std::string("robot model '") + model.name + "' has no body '" + name + "'");
  return b;
}

}  // namespace

ForwardKinematics::ForwardKinematics(const server_bridge::RobotModel& model)
    : model_(&model), joint_of_body_(model.bodies.size(), -1) {
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    joint_of_body_[static_cast<std::size_t>(model.joints[j].child_body)] = static_cast<int>(j);
  }
  spawn_.reserve(model.bodies.size());
  for (const auto& b : model.bodies) {
    spawn_.push_back(Eigen::Isometry3d(Eigen::Translation3d(b.centre_m)));
  }
  left_foot_ = required_body(model, "lfoot");
  right_foot_ = required_body(model, "rfoot");
  left_toe_ = model.body_index("ltoe");
  right_toe_ = model.body_index("rtoe");
}

Eigen::Isometry3d ForwardKinematics::joint_motion(int body, const JointAngles& angles) const {
  const int j = joint_of_body_[static_cast<std::size_t>(body)];
  if (j < 0) return Eigen::Isometry3d::Identity();
  const auto& joint = model_->joints[static_cast<std::size_t>(j)];
  // A rotation about the axis through the anchor; positive angles turn the child counter-
  // clockwise about the axis relative to the parent (ODE's hinge angle, protocol.md 13.5).
  const double q = angles[server_bridge::index_of(joint.id)];
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  m.translation() = joint.anchor_m - m.linear() * joint.anchor_m;
  return m;
}

void ForwardKinematics::compute(const JointAngles& angles, BodyPoses& out) const {
  const std::size_t n = model_->bodies.size();
  out.pose.resize(n);
  // Bodies are listed parents before children (robot_model.hpp), so one pass suffices. The
  // displacement from spawn is kept in `out` first, then turned into the body pose.
  for (std::size_t b = 0; b < n; ++b) {
    const int parent = model_->bodies[b].parent;
    const Eigen::Isometry3d motion = joint_motion(static_cast<int>(b), angles);
    out.pose[b] = parent < 0 ? motion : out.pose[static_cast<std::size_t>(parent)] * motion;
  }
  for (std::size_t b = 0; b < n; ++b) out.pose[b] = out.pose[b] * spawn_[b];
}

BodyPoses ForwardKinematics::compute(const JointAngles& angles) const {
  BodyPoses p;
  compute(angles, p);
  return p;
}

Eigen::Isometry3d ForwardKinematics::camera_pose(const JointAngles& angles) const {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  for (int b = model_->camera_body; b >= 0; b = model_->bodies[static_cast<std::size_t>(b)].parent) {
    motion = joint_motion(b, angles) * motion;
  }
  return motion * spawn_[static_cast<std::size_t>(model_->camera_body)];
}

Eigen::Vector3d sole_centre(const server_bridge::RobotModel& model, const BodyPoses& poses, int foot_body) {
  const auto& body = model.bodies[static_cast<std::size_t>(foot_body)];
  return poses[foot_body] * Eigen::Vector3d(0, 0, -body.box_size_m.z() / 2);
}

JointAngles joint_angles_from(const std::array<std::optional<double>, server_bridge::kJointCount>& hj,
                              const JointAngles& previous) {
  JointAngles a = previous;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (hj[i]) a[i] = *hj[i];
  }
  return a;
}

}  // namespace ssl::agent
