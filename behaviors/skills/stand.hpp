#pragma once
// Hold the standing posture; steps still in progress are walked out first so that a stop never
// leaves a foot in the air. Also what the beam behaviour does while beaming.
#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/skills/behaviour.hpp"

namespace ssl::behaviors {

class Stand final : public Behaviour {
 public:
  explicit Stand(WalkEngine& engine, bool beam = false) : engine_(&engine), beam_(beam) {}
  std::string_view name() const override { return beam_ ? "beam" : "stand"; }
  void start(const SkillContext& ctx, const agent::Decision& d) override;
  void retarget(const agent::Decision& d) override { target_ = d.target; }
  Status step(const SkillContext& ctx, SkillOutput& out) override;
  bool abortable() const override { return true; }

 private:
  // Both knees within kLegsReadyRad of the stand's targets.
  static bool legs_hold_the_stand(const agent::WorldState& w, const JointTargets& targets);
  static constexpr double kLegsReadyRad = 0.1;
  static constexpr int kSettleCycles = 2;    // after the first beam, before the second
  static constexpr int kMaxWaitCycles = 50;  // for knees that do not get there

  WalkEngine* engine_;
  bool beam_;
  agent::Pose2 target_;
  int beams_sent_ = 0;
  int cycles_ = 0;  // since the behaviour started
  int first_beam_cycle_ = 0;
};

}  // namespace ssl::behaviors
