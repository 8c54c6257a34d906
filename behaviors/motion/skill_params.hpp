#pragma once
// Every tunable number of the skills of one hetero type, read from its XML file
// (behaviors/data/skills_typeN.xml, schema behaviors/schemas/skills.xsd, both compiled in).
// Immutable after loading (CONVENTIONS.md: model apart from data).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "behaviors/motion/foot_kick.hpp"
#include "behaviors/motion/joint_targets.hpp"
#include "behaviors/motion/keyframes.hpp"

namespace ssl::behaviors {

struct PostureParams {
  double foot_height_m = 0.33;   // foot centre below the torso centre: the knee bend
  double foot_forward_m = 0;     // feet ahead of the spawn position (balances the lean)
  double foot_spread_m = 0;      // extra lateral distance of each foot
  double torso_lean_rad = 0;     // torso pitched forward relative to flat feet
  double arm_pitch_rad = -1.6;
  double arm_roll_rad = 0;       // right arm; the left is mirrored
  double elbow_rad = 0;
};

struct WalkParams {
  double step_period_s = 0.3;
  double double_support = 0.2;   // fraction of a step with both feet down
  double lift_m = 0.02;
  double sway_m = 0.02;          // lateral torso shift over the support foot
  double max_forward_m = 0.04;   // per step
  double max_backward_m = 0.02;
  double max_side_m = 0.02;
  double max_turn_rad = 0.2;  // per step while walking forward at the slow gait's top step
  // Per step when turning on the spot: a robot that is not stepping forward is steady enough to
  // turn much further per step, and a kick's approach turns on the spot a lot.
  double turn_in_place_rad = 0.2;
  double step_change_m = 0.01;   // largest change of step length between steps
  double balance_gain = 0;       // hip pitch correction per radian of torso pitch
};

// The fast gait the walk blends into as the forward speed grows (optional): the slow gait of
// WalkParams/PostureParams is the one that positions the robot precisely, this one covers
// ground. The engine blends every number below between the two, step by step, so neither has
// to be stable at the other's speeds.
struct FastWalkParams {
  bool enabled = false;
  double step_period_s = 0.12;
  double double_support = 0.05;
  double lift_m = 0.06;
  double sway_m = 0.0;
  double max_forward_m = 0.09;   // per step
  double step_change_m = 0.03;
  double balance_gain = 0;
  double foot_height_m = 0.34;
  double foot_forward_m = -0.03;
  double foot_spread_m = -0.01;
  double torso_lean_rad = 0.17;
  double blend_per_step = 0.25;  // largest change of the blend (0 slow .. 1 fast) between steps
  // The same two limits for a start from rest, while its forward steps lengthen (the blend
  // rising, a forward step growing); the reader makes them the two above when a file
  // leaves them out. A start spends its first second in short steps of the slower blends, and
  // over a 10 s walk that second is what a quicker start gains; the stops and the changes of a
  // game keep the limits they were tuned with.
  double speed_up_blend_per_step = 0.25;
  double speed_up_step_change_m = 0.03;
  // Share of the swing the foot moves at its top speed (0: a cosine ease all the way). A
  // joint's speed is capped (protocol.md 6.4), and the eased swing's peak is pi/2 of its mean:
  // a flatter profile asks the same step of less top joint speed.
  double swing_flat = 0;
  // Shoulder pitch per metre the opposite foot is ahead of its place: the arms swing against
  // the legs, which takes up the yaw a fast step throws the torso into. 0: arms held still.
  double arm_swing_rad_per_m = 0;
  // The support foot rolls off its heel at the end of a forward step, about the front edge of
  // its sole (type 4: about its toe joint, the toe held flat): heel up by this much at the
  // longest step (less in proportion for shorter ones), reached over the last `toe_off_share`
  // of the step, and flattened again over the first half of the foot's swing. Over a foot that
  // rolls, the hip and the knee turn less per metre walked, and they are what the speed cap
  // binds (docs/results/skills.md). 0: flat soles.
  double toe_off_rad = 0;
  double toe_off_share = 0.3;
};

struct HeadParams {
  double scan_amplitude_rad = 1.9;
  double scan_period_s = 4;
  double pitch_rad = -0.4;
};

struct ApproachParams {
  double position_tolerance_m = 0.1;
  double heading_tolerance_rad = 0.17;
  double slow_down_m = 0.5;
  // The walking speed at slow_down_m from the target, 0 for the walk's top speed. A fast gait
  // needs room to stop, so its speed falls in proportion to the distance from farther out.
  double slow_down_speed_m_s = 0;
  double turn_gain = 1.5;
  double kick_tolerance_m = 0.04;  // ball placement error a kick accepts
};

struct KickParams {
  std::string name;
  double min_distance_m = 0;
  double max_distance_m = 0;
  double ball_forward_m = 0.17;  // ball ahead of the torso centre when the kick starts
  double ball_side_m = 0.06;     // right of the centre, for the right foot (mirrored for the left)
  double angle_rad = 0;          // the ball leaves this far toward the support foot's side of the heading
  // How far from ball_forward_m / ball_side_m the ball may lie, as seen standing before the
  // kick, for the kick to be made (else the approach goes round again): 0 takes the approach's
  // kick_tolerance_m. A kick that mis-hits beside a narrow band needs a tighter one.
  double placement_tolerance_m = 0;
  // How the kick's targets are tracked: the type's <control> unless the kick gives its own
  // gain_per_s / lead_s; a swing tracked closer reaches the ball faster.
  ControlGains control;
  // A right-leg kick: foot-space frames when there are any, else joint keyframes.
  KeyframeSequence motion;
  std::vector<FootFrame> foot_frames;
};

struct SkillParams {
  int type = 0;
  ControlGains control;
  // The walk engine's targets change every cycle, so the walk may track them with its own
  // controller (<walk_control>); without one it uses `control`.
  ControlGains walk_control;
  PostureParams posture;
  WalkParams walk;
  FastWalkParams fast_walk;
  HeadParams head;
  ApproachParams approach;
  std::vector<KickParams> kicks;  // by increasing distance
  KeyframeSequence get_up_front;
  KeyframeSequence get_up_back;

  // The kick for a distance: the first whose range holds it, else the longest.
  const KickParams& kick_for(double distance_m) const;
};

// Throws core::ConfigError naming file and line for a bad file.
SkillParams load_skill_params(const std::filesystem::path& file);
SkillParams parse_skill_params(std::string_view xml, std::string source_name);
// The shipped parameters of hetero type 0-4 (compiled in, parsed once, thread-safe).
const SkillParams& default_skill_params(int type);

}  // namespace ssl::behaviors
