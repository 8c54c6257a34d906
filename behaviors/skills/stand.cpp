#include "behaviors/skills/stand.hpp"

#include <cmath>

#include "agent/world/game_state_tracker.hpp"

namespace ssl::behaviors {

void Stand::start(const SkillContext& ctx, const agent::Decision& d) {
  (void)ctx;
  target_ = d.target;
  beams_sent_ = 0;
  cycles_ = 0;
}

bool Stand::legs_hold_the_stand(const agent::WorldState& w, const JointTargets& targets) {
  for (auto j : {server_bridge::JointId::kLKnee, server_bridge::JointId::kRKnee}) {
    const auto& want = targets[j];
    if (want && std::abs(w.self.joints[server_bridge::index_of(j)] - *want) > kLegsReadyRad) return false;
  }
  return true;
}

Status Stand::step(const SkillContext& ctx, SkillOutput& out) {
  out.targets = engine_->step(WalkCommand{}, ctx.dt_s, ctx.world.self.tilt);
  out.walking = true;
  ++cycles_;
  // A robot that has just joined stands with straight legs, and at the torso height the server
  // places a beam at (0.4 m, protocol.md 13.7) its feet reach into the ground: the contact throws
  // it up, and it landed leaning back and fell (type 3 in every game). The beam also sets the
  // robot upright, so it beams at once, and again once its knees hold the stand.
  const bool allowed = beam_ && agent::beam_allowed(ctx.world.game.play_mode);
  const bool again = beams_sent_ == 1 && cycles_ - first_beam_cycle_ > kSettleCycles &&
                     legs_hold_the_stand(ctx.world, out.targets);
  if (allowed && (beams_sent_ == 0 || again)) {
    out.beam = server_bridge::BeamRequest{target_.position.x(), target_.position.y(), target_.heading_rad};
    if (beams_sent_++ == 0) first_beam_cycle_ = cycles_;
  }
  const bool beamed = beams_sent_ >= 2 || (beams_sent_ == 1 && cycles_ - first_beam_cycle_ > kMaxWaitCycles);
  return engine_->at_rest() && (!beam_ || beamed) ? Status::kDone : Status::kRunning;
}

}  // namespace ssl::behaviors
