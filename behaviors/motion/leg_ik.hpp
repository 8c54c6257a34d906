#pragma once
// Leg inverse kinematics through the agent's own forward kinematics: damped least squares on
// the six leg hinges, with the Jacobian of each hinge taken from its current axis and anchor
// (a hinge turns the foot about its axis: v = a x (p - anchor), w = a). Working on the robot
// model's chain means every hetero type, with its own thigh and shank lengths, is solved the
// same way, and what the solver returns is exactly what ForwardKinematics reports.
#include <Eigen/Geometry>

#include <array>

#include "agent/kinematics/forward_kinematics.hpp"

namespace ssl::behaviors {

enum class Leg { kLeft, kRight };

// The six joints of a leg, hip to ankle.
std::array<server_bridge::JointId, 6> leg_joints(Leg leg);

struct IkResult {
  double position_error_m = 0;
  double rotation_error_rad = 0;
  int iterations = 0;
};

class LegIk {
 public:
  explicit LegIk(const agent::ForwardKinematics& fk);

  // Moves the leg joints of `angles` (used as the start guess) so that the foot body sits at
  // `foot_in_torso` (a pose of the foot body's frame, as BodyPoses gives it). Limits are
  // respected; an unreachable target ends at the nearest pose found.
  IkResult solve(Leg leg, const Eigen::Isometry3d& foot_in_torso, agent::JointAngles& angles,
                 int max_iterations = 30) const;

  // The foot pose of the spawn frame (all angles 0), the reference of foot targets.
  Eigen::Isometry3d spawn_foot(Leg leg) const;

  const agent::ForwardKinematics& fk() const { return *fk_; }

 private:
  int foot_body(Leg leg) const;
  const agent::ForwardKinematics* fk_;
};

}  // namespace ssl::behaviors
