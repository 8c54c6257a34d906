#pragma once
// The stand-in's physics: ODE with the real server's settings (protocol.md 13.1): gravity, CFM
// 1e-5, ERP 0.2, auto-disable with ODE's default thresholds, contact surface layer 1 mm,
// dWorldStep (not QuickStep), exactly one 0.02 s step per cycle, the field plane, walls, goals,
// the ball and the robots. A robot touching only the static world has its joint and contact
// forces computed by TreeConstraintSolver from ODE's own equations before ODE integrates it
// (docs/standin_solver.md).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "server_bridge/robot/robot_model.hpp"
#include "server_bridge/standin/physics/materials.hpp"
#include "server_bridge/standin/physics/robot_body.hpp"
#include "server_bridge/standin/physics/robot_constraints.hpp"
#include "server_bridge/standin/physics/tree_constraint_solver.hpp"

namespace ssl::standin {

inline constexpr double kStepS = 0.02;
inline constexpr double kBallRadiusM = 0.042;
inline constexpr double kBallMassKg = 0.026;

// One contact point between two robots in the last step, and how many of the two colliders
// carry the real server's AgentCollisionHandler (all but feet and toes; protocol.md 13.4).
struct RobotContactPoint {
  int robot_a = -1;
  int robot_b = -1;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  int handlers = 0;
};

// Everything ODE integrates for one body: a snapshot that set_body_state restores exactly.
struct BodyState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector4d quaternion = Eigen::Vector4d(1, 0, 0, 0);  // w, x, y, z as ODE keeps it
  Eigen::Vector3d linear_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_rad_s = Eigen::Vector3d::Zero();
};

struct BodyPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

class PhysicsWorld {
 public:
  PhysicsWorld();
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // A new robot in its spawn pose: every body axis-aligned, all joint angles 0, the torso at
  // `torso_m`. Returns its handle.
  int add_robot(const server_bridge::RobotModel& model, const Eigen::Vector3d& torso_m);
  void remove_robot(int robot);
  bool has_robot(int robot) const;

  // One cycle: drag, accelerometer, collision, dWorldStep(0.02), sensor read-out.
  void step();
  // Robots whose bodies the last step left moving impossibly fast or not finite: ODE's LCP
  // solver can fail on two robots tangled into each other ("LCP internal error") and return
  // forces that grow without bound over the next steps until a quaternion overflows and ODE
  // aborts the process. Such a robot is put back where the step found it, at rest.
  const std::vector<int>& robots_restored_last_step() const { return restored_; }
  // Sets one body's velocities, as a push would leave them (the hinges are not moved).
  void set_body_velocity(int robot, int body, const Eigen::Vector3d& linear_m_s,
                         const Eigen::Vector3d& angular_rad_s);

  // The hinge effector (protocol.md 13.5): clamp to the joint's max speed, write the velocity
  // only while the angle is strictly inside its stops (else the old one stays), and wake the
  // child body for any non-zero command.
  void command_joint(int robot, server_bridge::JointId joint, double velocity_rad_s);
  std::optional<double> joint_angle_rad(int robot, server_bridge::JointId joint) const;
  void set_frozen(int robot, server_bridge::JointId joint, bool frozen);
  bool frozen(int robot, server_bridge::JointId joint) const {
    return robots_.at(static_cast<std::size_t>(robot))->frozen[server_bridge::index_of(joint)];
  }
  // Off for a new robot; on once it has been placed on the field.
  void set_collides_with_robots(int robot, bool on) { robots_.at(static_cast<std::size_t>(robot))->collides_with_robots = on; }

  // Teleports. move_robot sets the torso upright facing `yaw_rad` about +z (of the robot frame,
  // whose forward is +y) and carries every body rigidly with it; translate_robot keeps the
  // orientation. Both zero all velocities and, as the real server, do not wake the bodies.
  void move_robot(int robot, const Eigen::Vector3d& torso_m, double yaw_rad);
  void translate_robot(int robot, const Eigen::Vector3d& torso_m);

  BodyPose body_pose(int robot, int body) const;
  BodyState body_state(int robot, int body) const;
  // Restores a snapshot and wakes the body (comparisons of two worlds from one state).
  void set_body_state(int robot, int body, const BodyState& s);
  BodyPose torso_pose(int robot) const { return body_pose(robot, 0); }
  Eigen::Vector3d gyro_rad_s(int robot) const;  // torso frame
  Eigen::Vector3d torso_velocity_m_s(int robot) const;  // world
  // The world-axis bounding box of the robot's colliders (SoccerBase::GetAgentBoundingBox).
  Eigen::AlignedBox3d collider_bounds(int robot) const;
  Eigen::Vector3d accelerometer_m_s2(int robot) const { return robots_.at(robot)->accelerometer_m_s2; }
  const std::vector<TouchSensorState>& touch_sensors(int robot) const { return robots_.at(robot)->touch; }
  bool touched_ball(int robot) const { return robots_.at(robot)->touched_ball; }
  const server_bridge::RobotModel& model(int robot) const { return *robots_.at(robot)->model; }

  // Trainer semantics (protocol.md 13.7): setting the position keeps the velocity; setting the
  // velocity zeroes the spin; both wake the ball. place_ball is the referee's: zero velocities.
  void set_ball_position(const Eigen::Vector3d& p);
  void set_ball_velocity(const Eigen::Vector3d& v);
  void place_ball(const Eigen::Vector3d& p);
  Eigen::Vector3d ball_position() const;
  Eigen::Vector3d ball_velocity() const;

  // Robots that touch only the static world are solved over their kinematic tree
  // (TreeConstraintSolver) instead of by ODE's dense LCP; the same equations, to rounding.
  // On by default; off steps everything with ODE alone (for comparison).
  void set_tree_solver(bool on) { use_tree_solver_ = on; }
  // Robots the last step solved over their tree.
  int robots_solved_by_tree_last_step() const {
    return static_cast<int>(std::count(by_tree_.begin(), by_tree_.end(), 1));
  }

  double time_s() const { return time_s_; }
  std::size_t contacts_last_step() const { return contacts_last_step_; }
  const std::vector<RobotContactPoint>& robot_contacts() const { return robot_contacts_; }
  // The ball touched the left (0) or right (1) goal's GoalBox in the last step (protocol.md 13.2).
  bool ball_in_goal_box(int goal) const { return ball_in_goal_box_.at(static_cast<std::size_t>(goal)); }

 private:
  struct GeomInfo;
  // A contact found by collision, made into an ODE joint only if ODE steps its robot.
  struct PendingContact {
    dContact contact{};
    dBodyID body_a = nullptr;
    dBodyID body_b = nullptr;
    int robot = -1;  // the robot of body_a, if it is one
    int body = -1;
    int touch_sensor = -1;
  };
  static Eigen::Vector3d contact_point(const PendingContact& p);
  void create_contact_joint(const PendingContact& p);
  void auto_disable_robots();
  // Solves the robot's step over its tree and adds the forces; false leaves it to ODE.
  bool step_robot_by_tree(std::size_t robot);
  void wake(RobotBody& r, int body);
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void collide_pair(dGeomID a, dGeomID b);
  void make_static_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size);
  GeomInfo* info(dGeomID g) const;

  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dBodyID ball_ = nullptr;
  std::vector<std::unique_ptr<RobotBody>> robots_;  // null where removed
  std::deque<GeomInfo> geom_infos_;                 // stable addresses for dGeomSetData
  // Joint feedback of this step's foot contacts; a deque keeps the addresses ODE holds.
  std::deque<dJointFeedback> feedback_;
  struct FootFeedback {
    int robot;
    int sensor;
    bool foot_is_body1;
    dJointFeedback* feedback;
    Eigen::Vector3d point_m;
  };
  std::vector<FootFeedback> foot_feedback_;
  double time_s_ = 0;
  std::size_t contacts_last_step_ = 0;
  std::vector<RobotContactPoint> robot_contacts_;
  std::array<bool, 2> ball_in_goal_box_{false, false};
  struct SavedPose {
    std::array<double, 3> position;
    std::array<double, 4> quaternion;
  };
  std::vector<std::vector<SavedPose>> before_step_;  // per robot, per body
  std::vector<int> restored_;
  bool use_tree_solver_ = true;
  TreeConstraintSolver tree_solver_;
  std::vector<PendingContact> pending_;
  std::vector<char> needs_ode_, by_tree_;
  RobotProblem problem_;  // scratch, one robot at a time
  std::vector<StaticContact> static_contacts_;
  void save_poses();
  void restore_runaway_robots();
};

}  // namespace ssl::standin
