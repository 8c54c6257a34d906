#pragma once
// One robot's step as ODE 0.16's dWorldStep would pose it, for TreeConstraintSolver: its bodies
// with the external forces ODE adds (gravity, the implicit gyroscopic torque), its hinges' five
// equality rows, each hinge's motor or stop row (and the motor torque ODE applies explicitly
// at a stop), and its contacts with static geometry. Every formula is ODE's: hinge.cpp
// getInfo1/getInfo2, joint.cpp dxJointLimitMotor (testRotationalLimit, addLimot), contact.cpp
// getInfo2, step.cpp stage 0 (gravity, gyroscopic term) and stage 2 (rhs and cfm over h).
#include <ode/ode.h>

#include <array>
#include <vector>

#include "server_bridge/standin/physics/robot_body.hpp"
#include "server_bridge/standin/physics/tree_constraint_solver.hpp"

namespace ssl::standin {

// World settings the rows read (protocol.md 13.1).
struct WorldConstants {
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
  double erp = 0.2;
  double cfm = 1e-5;
  double surface_layer_m = 0.001;
};

// A contact of one of the robot's bodies (ODE's body 1) with static geometry.
struct StaticContact {
  int body = -1;
  dContact contact{};
};

struct RobotProblem {
  std::vector<SolverBody> bodies;       // as RobotBody::bodies
  std::vector<ConstraintGroup> groups;  // the hinges (in RobotBody::joints order), then the contacts
  std::vector<ConstraintRow> rows;      // each hinge's five or six, then three per contact
  int first_contact_row = 0;
  std::vector<Eigen::Vector3d> stop_torque;  // per body: the motors' explicit torque at a stop
  std::vector<Eigen::Matrix3d> rotation;     // per body, as the rows were built from
  std::vector<Eigen::Vector3d> position;
};

// ODE's dPlaneSpace: two unit vectors completing n to an orthonormal basis.
void plane_space(const Eigen::Vector3d& n, Eigen::Vector3d& p, Eigen::Vector3d& q);

// ODE's implicit gyroscopic torque (Lacoursiere 2006) for inertia I (world) and spin w over h.
Eigen::Vector3d gyroscopic_torque(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& w, double h);

// Fills `out` for the robot's current state; `contacts` are its contacts with static geometry.
// False when a contact asks for what these rows do not model (a finite mu, motion, rolling),
// which leaves the robot's step to ODE.
bool build_robot_problem(const RobotBody& robot, const std::vector<StaticContact>& contacts,
                         const WorldConstants& world, double h, RobotProblem& out);

}  // namespace ssl::standin
