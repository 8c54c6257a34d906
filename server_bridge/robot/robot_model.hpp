#pragma once
// A robot type as data (protocol.md 6.4-6.5, 13.4-13.5): bodies, hinge joints, camera and touch
// sensors. Immutable once loaded; the codec reads its joint table, the stand-in server builds
// ODE bodies from it and the agent's kinematics walks its chain.
#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server_bridge/robot/joint_id.hpp"

namespace ssl::server_bridge {

enum class BodyShape { kBox, kSphere, kCapsule };
enum class ColliderKind { kNone, kRobot, kFoot };

struct BodyModel {
  std::string name;
  int parent = -1;  // index into RobotModel::bodies; -1 for the root (the torso)
  double mass_kg = 0;
  BodyShape shape = BodyShape::kBox;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // boxes
  double radius_m = 0;                                  // spheres and capsules
  double length_m = 0;                                  // capsules: cylinder length along local z
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();   // relative to the torso centre at spawn
  ColliderKind collider = ColliderKind::kNone;
  // The referee's self-collision check (protocol.md 13.7): bodies defined above this one that
  // it is not tested against, and the joints whose effectors a hit freezes.
  std::vector<int> not_collide_with;
  std::vector<JointId> freeze_joints;
};

struct JointModel {
  JointId id{};
  int parent_body = -1;
  int child_body = -1;
  Eigen::Vector3d anchor_m = Eigen::Vector3d::Zero();  // relative to the torso centre at spawn
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();     // unit length, robot frame at spawn
  double min_rad = 0;
  double max_rad = 0;
  double max_speed_rad_s = 0;
};

struct TouchSensorModel {
  std::string name;  // FRP name: lf, rf, lf1, rf1
  int body = -1;
};

struct RobotModel {
  std::string name;
  int type = 0;
  double spawn_torso_z_m = 1.5;
  std::vector<BodyModel> bodies;  // parents before children
  std::vector<JointModel> joints;
  int camera_body = -1;
  std::vector<TouchSensorModel> touch_sensors;
  std::array<int, kJointCount> joint_index{};  // index into joints, or -1 when the type lacks it

  const JointModel* joint(JointId id) const {
    const int i = joint_index[index_of(id)];
    return i < 0 ? nullptr : &joints[static_cast<std::size_t>(i)];
  }
  bool has_joint(JointId id) const { return joint_index[index_of(id)] >= 0; }
  int body_index(std::string_view name) const;
  double total_mass_kg() const;
};

// Loads and validates a robot model file (schema robot_model.xsd); throws core::ConfigError.
RobotModel load_robot_model(const std::filesystem::path& file);
RobotModel parse_robot_model(std::string_view xml, std::string source_name);

// The NAO hetero types 0-4 shipped with the project (compiled in, parsed once, thread-safe).
// Throws std::out_of_range for another type.
const RobotModel& nao_model(int type);
inline constexpr int kNaoTypeCount = 5;

}  // namespace ssl::server_bridge
