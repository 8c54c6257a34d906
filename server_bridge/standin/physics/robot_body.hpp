#pragma once
// One NAO in the ODE world, built from its robot model (protocol.md 13.4-13.5): a body per part
// with a uniform-solid mass, colliders on the parts that have them, a hinge per joint attached
// as (child, parent) with the real server's motor and stop parameters.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <vector>

#include "server_bridge/robot/robot_model.hpp"
#include "server_bridge/standin/physics/ode_handles.hpp"

namespace ssl::standin {

struct FootContactSample {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();   // world, on the foot
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();   // world contact position
};

struct TouchSensorState {
  int body = -1;
  int contacts = 0;  // contact points this step
  // What the last step measured, in the foot frame; kept when a step's force sums to zero.
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  bool measured = false;
};

// A hinge's anchor and axis in its two bodies' frames, as ODE stores them when the joint is set
// up (hinge.cpp setAnchors/setAxes): body 1 is the child, body 2 the parent.
struct HingeFrames {
  int child = -1;
  int parent = -1;
  Eigen::Vector3d anchor_child = Eigen::Vector3d::Zero();
  Eigen::Vector3d anchor_parent = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_child = Eigen::Vector3d::UnitX();
  Eigen::Vector3d axis_parent = Eigen::Vector3d::UnitX();
};

struct RobotBody {
  const server_bridge::RobotModel* model = nullptr;
  dSpaceID space = nullptr;
  std::vector<dBodyID> bodies;  // as model->bodies
  std::vector<dGeomID> geoms;   // as model->bodies; null where the part has no collider
  std::array<dJointID, server_bridge::kJointCount> joints{};  // null where the type lacks the joint
  std::array<HingeFrames, server_bridge::kJointCount> hinge_frames{};
  // A null joint (no rows) beside each hinge: it keeps the robot one ODE island, and so one
  // auto-disable unit, while its hinges are left out of a step that TreeConstraintSolver solves.
  std::array<dJointID, server_bridge::kJointCount> island_links{};
  // ODE's auto-disable countdown per body (util.cpp dInternalHandleAutoDisabling), kept here
  // because the stand-in runs that rule itself for robots (PhysicsWorld::step).
  std::vector<int> idle_steps_left;
  std::array<double, server_bridge::kJointCount> commanded_rad_s{};
  std::array<bool, server_bridge::kJointCount> frozen{};  // self-collision freeze (rules)
  std::vector<TouchSensorState> touch;                    // as model->touch_sensors
  Eigen::Vector3d previous_torso_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d accelerometer_m_s2 = Eigen::Vector3d::Zero();  // torso frame, computed before each step
  bool touched_ball = false;                       // a contact with the ball in the last step
  // Robots spawn on top of each other until init places them; colliding them then would lock
  // the solver (the real server jams exactly so when agents join at once).
  bool collides_with_robots = false;

  dBodyID torso() const { return bodies.front(); }
};

}  // namespace ssl::standin
