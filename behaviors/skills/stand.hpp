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
  WalkEngine* engine_;
  bool beam_;
  agent::Pose2 target_;
  int beams_sent_ = 0;
};

}  // namespace ssl::behaviors
