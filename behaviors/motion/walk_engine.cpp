#include "behaviors/motion/walk_engine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssl::behaviors {

namespace {

double ease(double a) { return 0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp(a, 0.0, 1.0)); }
// The swing's progress at a (0..1): the eased swing's half-sine speed with a stretch of its top
// speed held for `flat` of the swing between its rise and its fall (flat 0 is ease()).
double swing_progress(double a, double flat) {
  a = std::clamp(a, 0.0, 1.0);
  if (flat <= 0) return ease(a);
  const double ramps = 1 - flat;  // both halves of the half-sine together
  const double top = 1 / (ramps * 2 / std::numbers::pi + flat);
  auto rising = [&](double x) {
    return top * ramps / std::numbers::pi * (1 - std::cos(std::numbers::pi * x / ramps));
  };
  const double half = ramps / 2;
  if (a <= half) return rising(a);
  if (a >= 1 - half) return 1 - rising(1 - a);
  return rising(half) + top * (a - half);
}
FootOffset lerp(const FootOffset& a, const FootOffset& b, double w) {
  return {a.forward_m + w * (b.forward_m - a.forward_m), a.left_m + w * (b.left_m - a.left_m),
          a.yaw_rad + w * (b.yaw_rad - a.yaw_rad)};
}
constexpr double kSlowing = 2.0;
double toward(double from, double to, double max_change) {
  return from + std::clamp(to - from, -max_change, max_change);
}

// The edge a foot rolling off its heel turns about, in the foot body's frame at spawn (where
// every body is axis-aligned, +y forward), at the sole's height: the front edge of the foot
// box, or on type 4 the toe joint's axis, so that the toe stays flat on the ground while the
// foot turns about it.
Eigen::Vector3d front_edge(const agent::ForwardKinematics& fk, int foot, server_bridge::JointId toe) {
  const auto& m = fk.model();
  const auto& f = m.bodies[static_cast<std::size_t>(foot)];
  const double sole = -f.box_size_m.z() / 2;
  if (const auto* j = m.joint(toe)) return {0, j->anchor_m.y() - f.centre_m.y(), sole};
  return {0, f.box_size_m.y() / 2, sole};
}

}  // namespace

WalkEngine::WalkEngine(const agent::ForwardKinematics& fk, const SkillParams& params)
    : ik_(fk),
      params_(&params),
      spawn_left_(ik_.spawn_foot(Leg::kLeft)),
      spawn_right_(ik_.spawn_foot(Leg::kRight)),
      front_edge_left_(front_edge(fk, fk.left_foot_body(), JointId::kLToe)),
      front_edge_right_(front_edge(fk, fk.right_foot_body(), JointId::kRToe)) {
  reset();
}

void WalkEngine::reset() {
  last_command_ = WalkCommand{};
  left_ = right_ = left_start_ = right_start_ = left_goal_ = right_goal_ = FootOffset{};
  step_ = FootOffset{};
  phase_ = 0;
  stepping_ = false;
  blend_ = previous_blend_ = 0;
  starting_ = false;
  in_place_ = false;
  roll_left_ = roll_right_ = swing_roll_start_ = 0;
  solution_.fill(0);
  // A bent-knee start guess keeps the solver on the knee-forward branch.
  for (auto leg : {Leg::kLeft, Leg::kRight}) {
    const auto j = leg_joints(leg);
    solution_[server_bridge::index_of(j[2])] = 0.4;
    solution_[server_bridge::index_of(j[3])] = -0.8;
    solution_[server_bridge::index_of(j[4])] = 0.4;
  }
}

bool WalkEngine::at_rest() const {
  auto still = [](const FootOffset& f) {
    return std::abs(f.forward_m) < 1e-3 && std::abs(f.left_m) < 1e-3 && std::abs(f.yaw_rad) < 1e-2;
  };
  return !stepping_ && still(left_) && still(right_);
}

agent::Pose2 WalkEngine::rest_shift() const {
  // A foot's pose in the torso's walking frame (x forward, y left), from its offset.
  const double spread = gait(0).foot_spread_m;
  auto foot = [&](const FootOffset& o, bool left) {
    const double place =
        left ? spread - spawn_left_.translation().x() : -spread - spawn_right_.translation().x();
    return agent::Pose2{{o.forward_m, place + o.left_m}, o.yaw_rad};
  };
  // The body over a planted foot that goes from `from` to `to` in the walking frame.
  auto over = [&](const FootOffset& from, const FootOffset& to, bool left) {
    return foot(from, left).moved(foot(to, left).inverse());
  };
  agent::Pose2 shift;
  WalkEngine e = *this;
  // The rest of this step, then the stop's own steps (with no command, as step() makes them).
  for (int i = 0; i < 32 && e.stepping_; ++i) {
    const bool left_supports = e.right_swings_;
    shift =
        shift.moved(left_supports ? over(e.left_, e.left_goal_, true) : over(e.right_, e.right_goal_, false));
    e.left_ = e.left_goal_;
    e.right_ = e.right_goal_;
    e.stepping_ = false;
    if (e.at_rest()) break;
    e.stepping_ = true;
    e.begin_step(WalkCommand{});
  }
  return shift;
}

WalkCommand WalkEngine::precise_speed() const {
  const auto& w = params_->walk;
  return {w.max_forward_m / w.step_period_s, w.max_side_m / (2 * w.step_period_s),
          w.turn_in_place_rad / w.step_period_s};
}

WalkCommand WalkEngine::max_speed() const {
  WalkCommand m = precise_speed();
  const auto& f = params_->fast_walk;
  if (f.enabled) m.forward_m_s = std::max(m.forward_m_s, f.max_forward_m / f.step_period_s);
  return m;
}

WalkEngine::Gait WalkEngine::gait(double b) const {
  const auto& w = params_->walk;
  const auto& p = params_->posture;
  const Gait slow{w.step_period_s,
                  w.double_support,
                  w.lift_m,
                  w.sway_m,
                  w.max_forward_m,
                  w.step_change_m,
                  w.balance_gain,
                  p.foot_height_m,
                  p.foot_forward_m,
                  p.foot_spread_m,
                  p.torso_lean_rad,
                  0.0,
                  0.0,
                  0.0};
  const auto& f = params_->fast_walk;
  if (!f.enabled || b <= 0) return slow;
  auto mix = [b](double a, double c) { return a + b * (c - a); };
  return {mix(slow.step_period_s, f.step_period_s),
          mix(slow.double_support, f.double_support),
          mix(slow.lift_m, f.lift_m),
          mix(slow.sway_m, f.sway_m),
          mix(slow.max_forward_m, f.max_forward_m),
          mix(slow.step_change_m, f.step_change_m),
          mix(slow.balance_gain, f.balance_gain),
          mix(slow.foot_height_m, f.foot_height_m),
          mix(slow.foot_forward_m, f.foot_forward_m),
          mix(slow.foot_spread_m, f.foot_spread_m),
          mix(slow.torso_lean_rad, f.torso_lean_rad),
          mix(slow.swing_flat, f.swing_flat),
          mix(slow.arm_swing_rad_per_m, f.arm_swing_rad_per_m),
          mix(slow.toe_off_rad, f.toe_off_rad)};
}

void WalkEngine::begin_step(const WalkCommand& c) {
  const auto& w = params_->walk;
  const auto& f = params_->fast_walk;
  previous_blend_ = blend_;
  // The speed-up limits are a start's: from rest, for as long as its forward steps lengthen
  // (with or without a turn). A walk that speeds up from steps it is already making (in place,
  // slowly, turning) keeps the tuned limits: a robot stepping in place that went straight into
  // the fast gait fell.
  starting_ = c.forward_m_s > 0 && (!stepping_ || starting_);
  if (f.enabled) {
    // Blend by the share of the slow-to-fast speed range asked for; the slow gait's own range
    // is walked in the slow gait.
    const double slow_max = w.max_forward_m / w.step_period_s, fast_max = f.max_forward_m / f.step_period_s;
    const double wanted = std::clamp((c.forward_m_s - slow_max) / std::max(fast_max - slow_max, 1e-6), 0.0, 1.0);
    blend_ =
        toward(blend_, wanted, starting_ && wanted > blend_ ? f.speed_up_blend_per_step : f.blend_per_step);
  }
  const Gait g = gait(blend_);
  const double t = g.step_period_s;
  // A side step takes two steps to make (one foot opens, the other closes), so each one is
  // twice the command's distance per step.
  FootOffset want{std::clamp(c.forward_m_s * t, -w.max_backward_m, g.max_forward_m),
                  std::clamp(2 * c.left_m_s * t, -w.max_side_m, w.max_side_m), 0.0};
  // In the slow gait shorter steps come twice as fast as longer ones: a stop that takes as long
  // as a start walks into whatever it stops for. (The fast gait's stop is tuned as it is.)
  const bool slowing = blend_ < 0.01 && std::abs(want.forward_m) < std::abs(step_.forward_m);
  // A start's forward step lengthening in a blend of the fast gait grows by the blend's mix of
  // the slow gait's change and the fast gait's speed-up one.
  const bool lengthening = f.enabled && blend_ > 0 && want.forward_m > std::max(step_.forward_m, 0.0);
  const double change = starting_ && lengthening
                            ? w.step_change_m + blend_ * (f.speed_up_step_change_m - w.step_change_m)
                            : g.step_change_m;
  step_.forward_m = toward(step_.forward_m, want.forward_m, change * (slowing ? kSlowing : 1.0));
  // The start is over once its steps are as long as asked for, or no longer lengthen.
  if (!lengthening || step_.forward_m >= want.forward_m) starting_ = false;
  step_.left_m = toward(step_.left_m, want.left_m, w.step_change_m);
  // The turn per step shrinks from the on-the-spot one to the walking one as the step asked for,
  // or the one still being walked out, grows toward the slow gait's longest, and is the walking
  // one while the gait is still faster than the slow one: a wide turn in a fast gait's step
  // falls, and so does one in the steps of a stop.
  const double forward = std::max(std::abs(want.forward_m), std::abs(step_.forward_m));
  const double stepping = blend_ > 0.01 ? 1.0 : std::min(1.0, forward / std::max(w.max_forward_m, 1e-6));
  // Walking, the turn rate is the slow gait's top one whatever the gait (a faster gait's
  // shorter steps turn less each).
  const double walking_turn = w.max_turn_rad * t / w.step_period_s;
  const double max_turn = w.turn_in_place_rad + stepping * (walking_turn - w.turn_in_place_rad);
  // Walking, a turn takes two steps, as a side step does (one foot opens, the body turns over
  // it in the next): a step of the slow gait asks for twice the command's turn. The fast gaits
  // keep the turn per step they were tuned with (in games they fell more with twice that), and
  // on the spot the feet share each step's turn, which the commands there are made for.
  const bool walking = std::abs(want.forward_m) > 1e-4 || std::abs(want.left_m) > 1e-4 ||
                       std::abs(step_.forward_m) > 1e-4 || std::abs(step_.left_m) > 1e-4;
  const double steps_per_turn = walking ? 2.0 - blend_ : 1.0;
  want.yaw_rad = std::clamp(steps_per_turn * c.turn_rad_s * t, -max_turn, max_turn);
  step_.yaw_rad = std::clamp(toward(step_.yaw_rad, want.yaw_rad, max_turn * 0.5), -max_turn, max_turn);
  // Side steps and turns open the legs first: the foot on the side of the motion swings, so
  // the feet never cross.
  const bool moving_left = step_.left_m > 1e-4 || (std::abs(step_.left_m) <= 1e-4 && step_.yaw_rad > 1e-4);
  if (!stepping_) right_swings_ = !moving_left;
  else right_swings_ = !right_swings_;
  left_start_ = left_;
  right_start_ = right_;
  swing_roll_start_ = right_swings_ ? roll_right_ : roll_left_;
  const FootOffset half{step_.forward_m / 2, step_.left_m / 2, step_.yaw_rad / 2};
  const FootOffset minus{-half.forward_m, -half.left_m, -half.yaw_rad};
  // Lateral and turn offsets are only ever opened outward by the foot on that side (the hip
  // yaw-pitch joints turn a foot outward only), and closed again while the other foot swings:
  // the body moves over the opened foot as it slides back to zero.
  FootOffset swing_goal = half, support_goal = minus;
  const bool swing_is_left = !right_swings_;
  const bool outward = swing_is_left ? step_.left_m >= 0 : step_.left_m <= 0;
  swing_goal.left_m = outward ? step_.left_m : 0;
  support_goal.left_m = 0;
  const bool turn_outward = swing_is_left ? step_.yaw_rad >= 0 : step_.yaw_rad <= 0;
  swing_goal.yaw_rad = turn_outward ? step_.yaw_rad : 0;
  support_goal.yaw_rad = 0;
  // On the spot the two feet share a turn: the swing foot opens half of it while the support
  // foot turns the body by the other half, so neither twists more than half a turn from its
  // place and the body turns in every step, not only while the other foot swings.
  in_place_ = blend_ < 0.01 && std::abs(step_.forward_m) < 1e-4 && std::abs(step_.left_m) < 1e-4;
  if (in_place_ && turn_outward) {
    swing_goal.yaw_rad = step_.yaw_rad / 2;
    support_goal.yaw_rad = -step_.yaw_rad / 2;
  }
  if (swing_is_left) {
    left_goal_ = swing_goal;
    right_goal_ = support_goal;
  } else {
    right_goal_ = swing_goal;
    left_goal_ = support_goal;
  }
  phase_ = 0;
  stepping_ = true;
}

JointTargets WalkEngine::step(const WalkCommand& command, double dt, const agent::TorsoTilt& tilt) {
  last_command_ = command;
  const bool wants_motion = std::abs(command.forward_m_s) > 1e-4 || std::abs(command.left_m_s) > 1e-4 ||
                            std::abs(command.turn_rad_s) > 1e-4;
  if (!stepping_ && (wants_motion || !at_rest())) begin_step(command);
  if (!stepping_) return stand_pose(tilt);
  phase_ += dt / gait(blend_).step_period_s;
  if (phase_ >= 1) {
    left_ = left_goal_;
    right_ = right_goal_;
    stepping_ = false;
    if (wants_motion || !at_rest()) {
      stepping_ = true;  // keeps the alternation going
      begin_step(command);
    } else {
      return stand_pose(tilt);
    }
  }
  const Gait g = gait(blend_);
  // The posture glides from the last step's blend to this one's over the step.
  Gait posture = gait(previous_blend_ + phase_ * (blend_ - previous_blend_));
  posture.balance_gain = g.balance_gain;
  const double ds = g.double_support;
  const double single = std::clamp((phase_ - ds / 2) / (1 - ds), 0.0, 1.0);
  const double lift = single > 0 && single < 1 ? g.lift_m * std::sin(std::numbers::pi * single) : 0.0;
  FootOffset& swing = right_swings_ ? right_ : left_;
  FootOffset& support = right_swings_ ? left_ : right_;
  swing = lerp(right_swings_ ? right_start_ : left_start_, right_swings_ ? right_goal_ : left_goal_,
               swing_progress(single, g.swing_flat));
  support = lerp(right_swings_ ? left_start_ : right_start_, right_swings_ ? left_goal_ : right_goal_, phase_);
  // Turning on the spot, the support foot turns only while the other is in the air: turning
  // through double support too, it twisted against the foot still on the ground for a third of
  // every step, and the turn came out at two thirds of its plan.
  if (in_place_) {
    const FootOffset& from = right_swings_ ? left_start_ : right_start_;
    const FootOffset& to = right_swings_ ? left_goal_ : right_goal_;
    support.yaw_rad = from.yaw_rad + single * (to.yaw_rad - from.yaw_rad);
  }
  // The torso leans over the support foot: the left foot supports when the right swings.
  double sway = (right_swings_ ? 1.0 : -1.0) * g.sway_m * std::sin(std::numbers::pi * phase_);
  // A side step opens one foot and closes the other. Centred between the feet, the torso moves
  // half the step in each and stays over the support foot; left where it was, it hung a whole
  // step outside the opened foot, and side steps wider than 2 cm walked the wrong way.
  sway += 0.5 * (left_.left_m + right_.left_m);
  // Rolling off the heel: the support foot of a forward step over the step's last stretch,
  // the swing foot back to flat by the middle of its swing.
  const double reach = std::clamp(step_.forward_m / std::max(g.max_forward_m, 1e-6), 0.0, 1.0);
  // The share is the fast gait's alone: the slow gait does not roll.
  const double share = std::max(params_->fast_walk.toe_off_share, 1e-3);
  double& support_roll = right_swings_ ? roll_left_ : roll_right_;
  double& swing_roll = right_swings_ ? roll_right_ : roll_left_;
  support_roll = -g.toe_off_rad * reach * ease((phase_ - (1 - share)) / share);
  swing_roll = swing_roll_start_ * (1 - ease(2 * single));
  return pose(left_, right_, right_swings_ ? 0.0 : lift, right_swings_ ? lift : 0.0, sway, tilt, posture, 0.0,
              0.0, roll_left_, roll_right_);
}

JointTargets WalkEngine::stand_pose(const agent::TorsoTilt& tilt) { return pose({}, {}, 0, 0, 0, tilt, gait(0)); }

JointTargets WalkEngine::foot_pose(const FootKickPose& p, const agent::TorsoTilt& tilt) {
  Gait g = gait(0);
  g.torso_lean_rad += p.lean_rad;
  return pose({p.left_forward_m, p.left_left_m, 0}, {p.right_forward_m, p.right_left_m, 0}, p.left_lift_m, p.right_lift_m,
              p.sway_m, tilt, g, p.left_pitch_rad, p.right_pitch_rad);
}

JointTargets WalkEngine::pose(const FootOffset& left, const FootOffset& right, double lift_left_m,
                              double lift_right_m, double sway_m, const agent::TorsoTilt& tilt, const Gait& g,
                              double pitch_left_rad, double pitch_right_rad, double roll_left_rad,
                              double roll_right_rad) {
  const auto& p = params_->posture;
  // Foot poses in a level frame at the torso (x right, y forward, z up, the torso frame of
  // spawn), then tilted by the wanted lean into the torso frame.
  const Eigen::Matrix3d lean(Eigen::AngleAxisd(g.torso_lean_rad, Eigen::Vector3d::UnitX()));
  // `roll` pitches the foot about `edge` (its sole's front, front_edge()) rather than its centre.
  auto foot = [&](const Eigen::Isometry3d& spawn, const FootOffset& off, double side, double lift,
                  double pitch, double roll, const Eigen::Vector3d& edge) {
    Eigen::Vector3d pos = spawn.translation();
    pos.x() += side * g.foot_spread_m - off.left_m + sway_m;
    pos.y() += g.foot_forward_m + off.forward_m;
    pos.z() = -g.foot_height_m + lift;
    const Eigen::Matrix3d yaw = Eigen::AngleAxisd(off.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d rolled = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    pos += yaw * (edge - rolled * edge);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = lean * yaw * Eigen::AngleAxisd(pitch + roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    t.translation() = lean * pos;
    return t;
  };
  ik_.solve(Leg::kLeft,
            foot(spawn_left_, left, -1, lift_left_m, pitch_left_rad, roll_left_rad, front_edge_left_),
            solution_, 8);
  ik_.solve(Leg::kRight,
            foot(spawn_right_, right, 1, lift_right_m, pitch_right_rad, roll_right_rad, front_edge_right_),
            solution_, 8);
  JointTargets t;
  for (auto leg : {Leg::kLeft, Leg::kRight})
    for (auto j : leg_joints(leg)) t[j] = solution_[server_bridge::index_of(j)];
  // Toes (type 4) stay flat on the ground while the foot rolls about them. A gait that never
  // rolls sets no toe target, as before, so its toes are held still wherever they are.
  if (params_->fast_walk.toe_off_rad > 0 && ik_.fk().model().has_joint(JointId::kLToe)) {
    t[JointId::kLToe] = -roll_left_rad;
    t[JointId::kRToe] = -roll_right_rad;
  }
  // Balance: a torso pitched further forward than wanted (pitch > 0 is forward) is caught by the
  // ankles, whose positive pitch turns the shank back over a flat foot.
  const double pitch_error = tilt.pitch_rad() - g.torso_lean_rad;
  t[JointId::kLAnklePitch] = *t[JointId::kLAnklePitch] + g.balance_gain * pitch_error;
  t[JointId::kRAnklePitch] = *t[JointId::kRAnklePitch] + g.balance_gain * pitch_error;
  t[JointId::kRShoulderPitch] = p.arm_pitch_rad + g.arm_swing_rad_per_m * left.forward_m;
  t[JointId::kLShoulderPitch] = p.arm_pitch_rad + g.arm_swing_rad_per_m * right.forward_m;
  t[JointId::kRShoulderYaw] = p.arm_roll_rad;
  t[JointId::kLShoulderYaw] = -p.arm_roll_rad;
  t[JointId::kRArmRoll] = 0.0;
  t[JointId::kLArmRoll] = 0.0;
  t[JointId::kRElbow] = p.elbow_rad;
  t[JointId::kLElbow] = -p.elbow_rad;
  return t;
}

}  // namespace ssl::behaviors
