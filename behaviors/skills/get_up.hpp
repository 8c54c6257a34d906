#pragma once
// Get up from lying on the front or the back: a keyframe motion chosen by the fall side
// (agent/imu/fall_state.hpp), repeated until the torso is upright again. Never abortable: the
// registry lets it pre-empt every other behaviour while the robot is down.
#include "behaviors/motion/keyframes.hpp"
#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/skills/behaviour.hpp"

namespace ssl::behaviors {

class GetUp final : public Behaviour {
 public:
  explicit GetUp(WalkEngine& engine) : engine_(&engine) {}
  std::string_view name() const override { return "get_up"; }
  void start(const SkillContext& ctx, const agent::Decision& d) override;
  Status step(const SkillContext& ctx, SkillOutput& out) override;
  bool abortable() const override { return false; }
  int attempts() const { return attempts_; }

 private:
  void begin(const SkillContext& ctx);
  WalkEngine* engine_;
  KeyframePlayer player_;
  int attempts_ = 0;
  double settle_s_ = 0;
};

}  // namespace ssl::behaviors
