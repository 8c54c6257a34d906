#pragma once
// Walk to a field pose (kWalkTo) or turn on the spot (kTurnTo): an omnidirectional command
// toward the target from the self-localized pose, slowing near it, turning to face the way
// there when far and to the wanted heading when close, and round other robots in the way. Also
// a sub-behaviour of kicks.
#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/skills/behaviour.hpp"

namespace ssl::behaviors {

class WalkTo final : public Behaviour {
 public:
  explicit WalkTo(WalkEngine& engine, bool turn_only = false) : engine_(&engine), turn_only_(turn_only) {}
  std::string_view name() const override { return turn_only_ ? "turn_to" : "walk_to"; }
  void start(const SkillContext& ctx, const agent::Decision& d) override;
  void retarget(const agent::Decision& d) override { target_ = d.target; }
  Status step(const SkillContext& ctx, SkillOutput& out) override;
  bool abortable() const override { return true; }

  // The command that walks from `self` toward `target` (exposed for the kick's approach).
  static WalkCommand command_to(const agent::Pose2& self, const agent::Pose2& target, const SkillParams& p,
                                const WalkCommand& max, bool turn_only, bool* arrived);
  // The forward speed `dist_m` from where a walk stops: falling in proportion to the distance
  // from the approach's slow-down speed at its slow-down distance, at most the top speed.
  static double arrival_speed(double dist_m, const ApproachParams& a, double max_forward_m_s);
  // The turn rate on the spot for `error_rad` still to turn: the top rate until what is left
  // fits in one step of `turn_step_rad`, then what is left. A turn is made over two steps, so
  // a command proportional to the error realized a fraction of itself below a radian, and a
  // wide step asked for a small rest turns past it.
  static double on_the_spot_turn(double error_rad, double max_turn_rad_s, double turn_step_rad);
  // Where to walk now on the way to `target`: the target itself, or a point beside the first
  // robot in the way (detour.hpp), to be passed facing the way there.
  static agent::Pose2 waypoint(const agent::WorldState& w, const agent::Pose2& target);

 private:
  WalkEngine* engine_;
  bool turn_only_;
  agent::Pose2 target_;
};

}  // namespace ssl::behaviors
