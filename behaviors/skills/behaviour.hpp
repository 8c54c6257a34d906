#pragma once
// The contract between the high-level decision and the skills (DESIGN.md: a skill reports
// running / done / abortable so decisions happen only at decision points). A behaviour is
// started with a Decision, stepped once per cycle, and may step sub-behaviours itself.
#include <optional>
#include <string_view>

#include "agent/decision/decision.hpp"
#include "agent/world/world_state.hpp"
#include "behaviors/motion/joint_targets.hpp"
#include "behaviors/motion/skill_params.hpp"
#include "server_bridge/effector/action.hpp"

namespace ssl::behaviors {

enum class Status { kRunning, kDone };

// What a behaviour reads each cycle.
struct SkillContext {
  const agent::WorldState& world;
  const SkillParams& params;
  double dt_s = 0.02;
};

// What it produces: joint targets, and a beam where the rules allow one.
struct SkillOutput {
  JointTargets targets;
  std::optional<server_bridge::BeamRequest> beam;
  bool owns_head = false;  // the head scan leaves the neck alone
  // The targets are the walk engine's gait, tracked with the walk's own controller
  // (SkillParams::walk_control): they move every cycle, unlike a keyframe's.
  bool walking = false;
  // Set: the targets are tracked with these gains instead (a kick's own, KickParams::control).
  std::optional<ControlGains> control;
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  virtual std::string_view name() const = 0;
  // A new decision for this behaviour: called when it is chosen after another one, and again
  // with fresh arguments while it runs (re-planning without restarting).
  virtual void start(const SkillContext& ctx, const agent::Decision& decision) = 0;
  virtual void retarget(const agent::Decision& decision) { (void)decision; }
  virtual Status step(const SkillContext& ctx, SkillOutput& out) = 0;
  // Whether a new decision may interrupt it now (a kick in mid-swing may not).
  virtual bool abortable() const = 0;
};

}  // namespace ssl::behaviors
