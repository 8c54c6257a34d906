#include "behaviors/skills/get_up.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssl::behaviors {

JointTargets lying_pose() {
  JointTargets t;
  for (auto& a : t.angle_rad) a = 0.0;
  // Arms along the body (as they hang when standing), not pointing up from it.
  t[JointId::kLShoulderPitch] = t[JointId::kRShoulderPitch] = -std::numbers::pi / 2;
  return t;
}

bool in_lying_pose(const agent::JointAngles& joints, double tolerance_rad) {
  const JointTargets pose = lying_pose();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const auto id = static_cast<JointId>(i);
    if (id == JointId::kNeckYaw || id == JointId::kNeckPitch) continue;
    if (pose.angle_rad[i] && std::abs(joints[i] - *pose.angle_rad[i]) > tolerance_rad) return false;
  }
  return true;
}

bool StillnessWatch::update(const agent::TorsoTilt& tilt, double dt_s) {
  const Eigen::Vector3d up = tilt.up.normalized();
  if (has_last_ && dt_s > 0) {
    const double turned = std::acos(std::clamp(up.dot(last_), -1.0, 1.0));
    cycles_ = turned / dt_s < rate_rad_s_ ? cycles_ + 1 : 0;
  }
  last_ = up;
  has_last_ = true;
  return cycles_ >= cycles_needed_;
}

bool LyingPhase::done(const agent::TorsoTilt& tilt, const agent::JointAngles& joints, double dt_s) {
  elapsed_s_ += dt_s;
  const bool still = still_.update(tilt, dt_s) && in_lying_pose(joints);
  return (still && elapsed_s_ >= kMin_s) || elapsed_s_ >= kMax_s;
}

bool SettlePhase::done(const agent::TorsoTilt& tilt, double dt_s) {
  elapsed_s_ += dt_s;
  const bool still = still_.update(tilt, dt_s);
  return elapsed_s_ >= kMin_s && (still || elapsed_s_ >= kMax_s);
}

void GetUp::start(const SkillContext& ctx, const agent::Decision& d) {
  (void)d;
  attempts_ = 0;
  phases_ = {};
  begin(ctx);
}

void GetUp::begin(const SkillContext& ctx) {
  // Lying on a side: the pitch still says which way the torso faces more.
  const auto fall = ctx.world.self.fall;
  front_ = fall == agent::FallState::kFallenFront ||
           (fall != agent::FallState::kFallenBack && ctx.world.self.tilt.pitch_rad() >= 0);
  lying_ = motion(ctx).lie_first;
  lying_phase_.reset(motion(ctx));
  ++attempts_;
  settle_.reset();
  if (!lying_) play(ctx);
}

const KeyframeSequence& GetUp::motion(const SkillContext& ctx) const {
  return front_ ? ctx.params.get_up_front : ctx.params.get_up_back;
}

void GetUp::play(const SkillContext& ctx) {
  player_.start(motion(ctx), ctx.world.self.joints);
  lying_ = false;
}

Status GetUp::step(const SkillContext& ctx, SkillOutput& out) {
  out.owns_head = true;
  if (lying_) {
    phases_.lying_s += ctx.dt_s;
    if (lying_phase_.done(ctx.world.self.tilt, ctx.world.self.joints, ctx.dt_s)) {
      play(ctx);
    } else {
      out.targets = lying_pose();
      return Status::kRunning;
    }
  }
  if (!player_.done()) {
    phases_.motion_s += ctx.dt_s;
    out.targets = player_.step(ctx.dt_s);
    out.targets[JointId::kNeckYaw] = 0.0;
    out.targets[JointId::kNeckPitch] = 0.0;
    return Status::kRunning;
  }
  // Motion over: hold the stand pose until the torso is still, then judge whether it worked.
  engine_->reset();
  out.targets = engine_->stand_pose(ctx.world.self.tilt);
  phases_.settle_s += ctx.dt_s;
  if (!settle_.done(ctx.world.self.tilt, ctx.dt_s)) return Status::kRunning;
  if (ctx.world.self.fall == agent::FallState::kUpright) return Status::kDone;
  if (agent::is_fallen(ctx.world.self.fall)) begin(ctx);
  // Leaning but not down: the registry starts it again if the robot does fall.
  return settle_.elapsed_s() > SettlePhase::kMax_s ? Status::kDone : Status::kRunning;
}

}  // namespace ssl::behaviors
