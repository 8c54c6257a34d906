#include "behaviors/skills/stand.hpp"

#include "agent/world/game_state_tracker.hpp"

namespace ssl::behaviors {

void Stand::start(const SkillContext& ctx, const agent::Decision& d) {
  (void)ctx;
  target_ = d.target;
  beams_sent_ = 0;
}

Status Stand::step(const SkillContext& ctx, SkillOutput& out) {
  out.targets = engine_->step(WalkCommand{}, ctx.dt_s, ctx.world.self.tilt);
  out.walking = true;
  if (beam_ && beams_sent_ < 1 && agent::beam_allowed(ctx.world.game.play_mode)) {
    out.beam = server_bridge::BeamRequest{target_.position.x(), target_.position.y(), target_.heading_rad};
    ++beams_sent_;
  }
  return engine_->at_rest() && (!beam_ || beams_sent_ > 0) ? Status::kDone : Status::kRunning;
}

}  // namespace ssl::behaviors
