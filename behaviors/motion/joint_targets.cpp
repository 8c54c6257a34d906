#include "behaviors/motion/joint_targets.hpp"

#include <algorithm>
#include <cmath>

namespace ssl::behaviors {

using server_bridge::index_of;

namespace {
constexpr double kStopMarginRad = 0.0175;  // 1 degree: a 0 target of a joint whose stop is at 1 degree stays 0
}  // namespace

void JointTargets::overlay(const JointTargets& other) {
  for (std::size_t i = 0; i < kJointCount; ++i)
    if (other.angle_rad[i]) angle_rad[i] = other.angle_rad[i];
}

JointCommands p_control(const JointTargets& targets, const agent::JointAngles& current,
                        const server_bridge::RobotModel& model, const ControlGains& gains,
                        const JointCommands* previous, const JointTargets* previous_targets) {
  JointCommands out;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto* joint = model.joint(static_cast<JointId>(i));
    if (!joint) continue;
    if (!targets.angle_rad[i]) {
      out.velocity_rad_s[i] = 0.0;
      continue;
    }
    // A joint that reaches its stop ignores every later command until something external moves
    // it off (protocol.md 6.2, the 0.7.2+ quirk), so targets stay a margin inside the range.
    const double margin = std::min(kStopMarginRad, 0.25 * (joint->max_rad - joint->min_rad));
    const double lo = joint->min_rad + margin, hi = joint->max_rad - margin;
    const double target = std::clamp(*targets.angle_rad[i], lo, hi);
    const double limit = std::min(gains.max_speed_rad_s, joint->max_speed_rad_s);
    double now = current[i];
    if (previous && gains.lead_s > 0) now += previous->velocity_rad_s[i].value_or(0.0) * gains.lead_s;
    double rate = 0;
    if (previous_targets && gains.feedforward > 0 && previous_targets->angle_rad[i]) {
      rate = (target - std::clamp(*previous_targets->angle_rad[i], lo, hi)) / kControlCycleS;
      if (std::abs(rate) > limit) rate = 0;
    }
    out.velocity_rad_s[i] =
        std::clamp(gains.feedforward * rate + gains.gain_per_s * (target - now), -limit, limit);
  }
  return out;
}

JointCommands track(const JointTargets& targets, const agent::JointAngles& current,
                    const server_bridge::RobotModel& model, const ControlGains& gains,
                    ControlHistory& history) {
  history.sent = p_control(targets, current, model, gains, &history.sent, &history.targets);
  history.targets = targets;
  return history.sent;
}

void write_commands(const JointCommands& commands, const server_bridge::RobotModel& model,
                    server_bridge::Action& action) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!model.has_joint(static_cast<JointId>(i))) continue;
    action.joint_velocity_rad_s[i] = commands.velocity_rad_s[i].value_or(0.0);
  }
}

JointTargets mirrored(const JointTargets& t) {
  // Pairs (right, left, sign): the sign is -1 for joints about the y or z axis.
  struct Pair {
    JointId a, b;
    double sign;
  };
  static constexpr Pair kPairs[] = {
      {JointId::kRShoulderPitch, JointId::kLShoulderPitch, 1}, {JointId::kRShoulderYaw, JointId::kLShoulderYaw, -1},
      {JointId::kRArmRoll, JointId::kLArmRoll, -1},            {JointId::kRElbow, JointId::kLElbow, -1},
      {JointId::kRHipYawPitch, JointId::kLHipYawPitch, 1},     {JointId::kRHipRoll, JointId::kLHipRoll, -1},
      {JointId::kRHipPitch, JointId::kLHipPitch, 1},           {JointId::kRKnee, JointId::kLKnee, 1},
      {JointId::kRAnklePitch, JointId::kLAnklePitch, 1},       {JointId::kRAnkleRoll, JointId::kLAnkleRoll, -1},
      {JointId::kRToe, JointId::kLToe, 1},
  };
  JointTargets m;
  auto scaled = [](const std::optional<double>& v, double s) -> std::optional<double> {
    return v ? std::optional<double>(*v * s) : std::nullopt;
  };
  for (const auto& p : kPairs) {
    m[p.a] = scaled(t[p.b], p.sign);
    m[p.b] = scaled(t[p.a], p.sign);
  }
  m[JointId::kNeckYaw] = scaled(t[JointId::kNeckYaw], -1);
  m[JointId::kNeckPitch] = t[JointId::kNeckPitch];
  return m;
}

}  // namespace ssl::behaviors
