#pragma once
// A kick described where it happens, in foot space: the kicking foot's path relative to its
// standing place and the torso's shift over the support foot, frame by frame, each reached
// over its duration by smooth interpolation from the one before (the first from the stand).
// Leg IK (through WalkEngine::foot_pose) turns it into joint targets every cycle, so the
// support foot stays flat under a torso held over it whatever the type's leg lengths, and the
// same frames kick with either foot by mirroring left and right. Joint-space keyframes
// (keyframes.hpp) cannot keep the centre of mass over a single foot this way; they fell.
#include <vector>

#include "behaviors/motion/leg_ik.hpp"

namespace ssl::behaviors {

// One frame of a right-foot kick (the left foot supports); mirrored for the left foot.
struct FootFrame {
  double duration_s = 0.2;
  double sway_m = 0;      // torso shifted toward the support foot
  double forward_m = 0;   // kicking foot ahead of its standing place
  double side_m = 0;      // kicking foot outward, away from the support foot
  double lift_m = 0;      // kicking foot above the ground
  double pitch_rad = 0;   // kicking foot's toe up (+) or down
  double lean_rad = 0;    // torso leaned forward beyond the stand posture
  // Torso moved forward over the support foot (the kicking foot's place moves with it): a
  // lunge that adds the body's own speed to the swing.
  double surge_m = 0;
};

// Where each foot and the torso are at one instant of a foot kick.
struct FootKickPose {
  double left_forward_m = 0, left_left_m = 0, left_lift_m = 0, left_pitch_rad = 0;
  double right_forward_m = 0, right_left_m = 0, right_lift_m = 0, right_pitch_rad = 0;
  double sway_m = 0;  // torso toward the left foot (the walk engine's convention)
  double lean_rad = 0;
};

double total_s(const std::vector<FootFrame>& frames);

// The pose `t` seconds into `frames` kicked with `kicking` (t past the end: the last frame).
FootKickPose foot_kick_pose(const std::vector<FootFrame>& frames, double t, Leg kicking);

}  // namespace ssl::behaviors
