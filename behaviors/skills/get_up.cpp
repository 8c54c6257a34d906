#include "behaviors/skills/get_up.hpp"

namespace ssl::behaviors {

void GetUp::start(const SkillContext& ctx, const agent::Decision& d) {
  (void)d;
  attempts_ = 0;
  begin(ctx);
}

void GetUp::begin(const SkillContext& ctx) {
  // Lying on a side: the pitch still says which way the torso faces more.
  const auto fall = ctx.world.self.fall;
  const bool front = fall == agent::FallState::kFallenFront ||
                     (fall != agent::FallState::kFallenBack && ctx.world.self.tilt.pitch_rad() >= 0);
  player_.start(front ? ctx.params.get_up_front : ctx.params.get_up_back, ctx.world.self.joints);
  ++attempts_;
  settle_s_ = 0;
}

Status GetUp::step(const SkillContext& ctx, SkillOutput& out) {
  out.owns_head = true;
  if (!player_.done()) {
    out.targets = player_.step(ctx.dt_s);
    out.targets[JointId::kNeckYaw] = 0.0;
    out.targets[JointId::kNeckPitch] = 0.0;
    return Status::kRunning;
  }
  // Motion over: hold the stand pose a moment, then judge whether it worked.
  engine_->reset();
  out.targets = engine_->stand_pose(ctx.world.self.tilt);
  settle_s_ += ctx.dt_s;
  if (settle_s_ < 0.3) return Status::kRunning;
  if (ctx.world.self.fall == agent::FallState::kUpright) return Status::kDone;
  if (agent::is_fallen(ctx.world.self.fall)) begin(ctx);
  // Leaning but not down: the registry starts it again if the robot does fall.
  return settle_s_ > 1.0 ? Status::kDone : Status::kRunning;
}

}  // namespace ssl::behaviors
