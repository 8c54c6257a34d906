#pragma once
// An omnidirectional walk in foot space: each step the swing foot travels from where it was to
// half the commanded step ahead while the support foot slides back by the other half, the torso
// sways over the support foot, and leg IK (leg_ik.hpp) turns foot poses into joint targets.
// Forward, sideways and turning steps combine freely.
//
// Two gaits share the engine: the slow one of WalkParams/PostureParams (quasi-static: the
// centre of mass stays over the support polygon, so it needs no dynamics model and places the
// robot precisely) and, when the skills file has one, the fast one of FastWalkParams (a
// dynamic gait tuned for speed on the stand-in). Every number is blended between the two by
// how fast the robot is asked to go forward; the blend moves a bounded amount per step, and
// the posture glides from one step's blend to the next's, so the gait changes smoothly.
#include <Eigen/Geometry>

#include "agent/field/pose2.hpp"
#include "agent/imu/orientation_filter.hpp"
#include "behaviors/motion/foot_kick.hpp"
#include "behaviors/motion/joint_targets.hpp"
#include "behaviors/motion/leg_ik.hpp"
#include "behaviors/motion/skill_params.hpp"

namespace ssl::behaviors {

// Wanted velocity of the robot: forward (m/s), left (m/s), counter-clockwise turn (rad/s).
struct WalkCommand {
  double forward_m_s = 0;
  double left_m_s = 0;
  double turn_rad_s = 0;
};

// Foot displacement from its standing place, in the level robot frame (x forward, y left).
struct FootOffset {
  double forward_m = 0;
  double left_m = 0;
  double yaw_rad = 0;
};

// The turn rate a walk stepping forward may ask for, from the slow gait's walking turn per step.
inline double walking_turn_rad_s(const WalkParams& w) { return w.max_turn_rad / w.step_period_s; }

class WalkEngine {
 public:
  WalkEngine(const agent::ForwardKinematics& fk, const SkillParams& params);

  // Back to standing with both feet in place.
  void reset();
  // Advances the gait by dt toward `command`; returns leg and arm targets for this cycle.
  JointTargets step(const WalkCommand& command, double dt, const agent::TorsoTilt& tilt);
  // The standing posture (the walk's pose with feet together and no sway).
  JointTargets stand_pose(const agent::TorsoTilt& tilt);
  // The standing posture with the feet and torso where a foot kick has them (foot_kick.hpp).
  // The gait is left as it was; reset() before walking on.
  JointTargets foot_pose(const FootKickPose& p, const agent::TorsoTilt& tilt);

  // Both feet back in place (after a stop command has been walked out).
  bool at_rest() const;
  // How far the walking frame will move once a stop asked for now has been walked out (x
  // forward, y left, and the turn): the rest of the step being made and the steps that close
  // the feet, each moving the body over its planted foot. A stop is not where it is called: a
  // side step still open carries the body on by up to its width. The torso's sway about the
  // frame is left out; the torso lags the sway it is asked for.
  agent::Pose2 rest_shift() const;
  // Largest velocities the parameters allow (forward: the fast gait's, when there is one; turn:
  // on the spot).
  WalkCommand max_speed() const;
  // The turn rate a walk stepping forward may ask for: a curve in the fast gait at the
  // on-the-spot rate falls.
  double walking_turn_rad_s() const { return behaviors::walking_turn_rad_s(params_->walk); }
  // Largest velocities of the slow gait alone: what fine positioning (a kick's last
  // centimetres) should ask for, so that the walk stays in its precise gait.
  WalkCommand precise_speed() const;
  // 0 while the slow gait walks, 1 in the fast gait.
  double blend() const { return blend_; }
  // The forward length of the step being made (per step).
  double step_forward_m() const { return step_.forward_m; }
  // The command of the last step() call (zero after reset()): what the walk was asked for.
  const WalkCommand& last_command() const { return last_command_; }
  const WalkParams& params() const { return params_->walk; }

 private:
  // The numbers of the gait at blend b (0 slow .. 1 fast).
  struct Gait {
    double step_period_s, double_support, lift_m, sway_m, max_forward_m, step_change_m, balance_gain;
    double foot_height_m, foot_forward_m, foot_spread_m, torso_lean_rad, swing_flat, arm_swing_rad_per_m;
    double toe_off_rad;
  };
  Gait gait(double b) const;

  JointTargets pose(const FootOffset& left, const FootOffset& right, double lift_left_m, double lift_right_m,
                    double sway_m, const agent::TorsoTilt& tilt, const Gait& g, double pitch_left_rad = 0,
                    double pitch_right_rad = 0, double roll_left_rad = 0, double roll_right_rad = 0);
  void begin_step(const WalkCommand& command);

  LegIk ik_;
  const SkillParams* params_;
  WalkCommand last_command_;
  Eigen::Isometry3d spawn_left_, spawn_right_;
  // What each foot turns about when it rolls off its heel, in its foot body's frame: the front
  // edge of its sole, or on type 4 its toe joint's axis.
  Eigen::Vector3d front_edge_left_, front_edge_right_;
  agent::JointAngles solution_{};  // last IK result, the next start guess
  FootOffset left_, right_;        // now
  FootOffset left_start_, right_start_, left_goal_, right_goal_;
  FootOffset step_{};              // the step being made (per step, not per second)
  bool right_swings_ = true;
  double phase_ = 0;               // 0..1 within the step
  bool stepping_ = false;
  double blend_ = 0, previous_blend_ = 0;  // this step's blend and the last one's
  bool starting_ = false;                  // a start from rest, its forward steps still lengthening
  bool in_place_ = false;                  // this step turns on the spot (slow gait, no step)
  // How far each foot has rolled off its heel (toe_off_rad, negative: heel up), and
  // the swing foot's roll when its swing began, which it flattens from.
  double roll_left_ = 0, roll_right_ = 0, swing_roll_start_ = 0;
};

}  // namespace ssl::behaviors
