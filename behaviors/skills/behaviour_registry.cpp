#include "behaviors/skills/behaviour_registry.hpp"

#include "behaviors/skills/get_up.hpp"
#include "behaviors/skills/kick_to.hpp"
#include "behaviors/skills/stand.hpp"
#include "behaviors/skills/walk_to.hpp"

namespace ssl::behaviors {

using agent::BehaviourId;

namespace {
std::size_t slot(BehaviourId id) { return static_cast<std::size_t>(id); }
}  // namespace

BehaviourRegistry::BehaviourRegistry(const agent::ForwardKinematics& fk, const SkillParams& params)
    : engine_(std::make_unique<WalkEngine>(fk, params)) {
  add(BehaviourId::kStand, std::make_unique<Stand>(*engine_));
  add(BehaviourId::kBeam, std::make_unique<Stand>(*engine_, true));
  add(BehaviourId::kGetUp, std::make_unique<GetUp>(*engine_));
  add(BehaviourId::kWalkTo, std::make_unique<WalkTo>(*engine_));
  add(BehaviourId::kTurnTo, std::make_unique<WalkTo>(*engine_, true));
  add(BehaviourId::kKickTo, std::make_unique<KickTo>(*engine_, params));
  add(BehaviourId::kDribbleTo, std::make_unique<KickTo>(*engine_, params, true));
}

void BehaviourRegistry::add(BehaviourId id, std::unique_ptr<Behaviour> behaviour) {
  behaviours_[slot(id)] = std::move(behaviour);
}

Behaviour* BehaviourRegistry::find(BehaviourId id) const { return behaviours_[slot(id)].get(); }

bool BehaviourRegistry::decision_point() const {
  const Behaviour* b = find(current_);
  return !started_ || status_ == Status::kDone || !b || b->abortable();
}

void BehaviourRegistry::restart() {
  current_ = BehaviourId::kStand;
  started_ = false;
  status_ = Status::kDone;
}

SkillOutput BehaviourRegistry::step(const agent::Decision& decision, const SkillContext& ctx) {
  agent::Decision chosen = decision;
  const bool down = agent::is_fallen(ctx.world.self.fall);
  if (down && find(BehaviourId::kGetUp) && !(started_ && current_ == BehaviourId::kGetUp && status_ == Status::kRunning)) {
    chosen = agent::Decision{BehaviourId::kGetUp, {}, 0, {}};
    if (started_ && current_ != BehaviourId::kGetUp) ++pre_emptions_;
  } else if (started_ && status_ == Status::kRunning && !decision_point()) {
    chosen.behaviour = current_;  // not abortable: the running one finishes
  }
  if (!find(chosen.behaviour)) chosen = agent::Decision::stand();
  Behaviour* b = find(chosen.behaviour);
  SkillOutput out;
  if (!b) return out;
  const bool again = status_ == Status::kDone && (chosen.behaviour == BehaviourId::kGetUp || decision.fresh);
  if (!started_ || chosen.behaviour != current_ || again) {
    b->start(ctx, chosen);
    current_ = chosen.behaviour;
    started_ = true;
  } else if (chosen.behaviour == decision.behaviour) {
    b->retarget(chosen);
  }
  status_ = b->step(ctx, out);
  if (!out.owns_head) head_.step(ctx, out.targets);
  return out;
}

}  // namespace ssl::behaviors
