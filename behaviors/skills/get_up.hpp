#pragma once
// Get up from lying on the front or the back: a keyframe motion chosen by the fall side
// (agent/imu/fall_state.hpp), repeated until the torso is upright again. A motion marked
// `lie_first` starts with the robot lying straight and still (the body straight, arms along
// it, until the torso has stopped turning). Never abortable: the registry lets it pre-empt
// every other behaviour while the robot is down.
//
// The lying phase is there because a get-up from the back is a throw: it sits the NAO up with
// the momentum of its legs, and the same joint targets that bring it up from one lying posture
// leave it on its back from another (the end of a failed attempt, or a fall still rolling). So
// it always starts from the posture it is tuned from (bench/behaviors/tune_get_up does the
// same). So do the shipped front motions: pushed up on the arms from wherever the fall left
// them, some falls needed two or three attempts (docs/results/skills.md).
#include "agent/imu/orientation_filter.hpp"
#include "behaviors/motion/keyframes.hpp"
#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/skills/behaviour.hpp"

namespace ssl::behaviors {

// The posture a `lie_first` get-up starts from: the body straight, the arms along it.
JointTargets lying_pose();
// Whether every joint is within `tolerance_rad` of lying_pose() (a straightening leg can still
// be moving while the torso already lies still).
bool in_lying_pose(const agent::JointAngles& joints, double tolerance_rad = 0.1);

// Whether the torso has come to rest after a fall: its up axis turned slower than `rate` for
// `cycles` cycles in a row. Shared by the skill and its tuner (bench/behaviors/tune_get_up).
class StillnessWatch {
 public:
  // A motion's lying start uses its own (KeyframeSequence::still_rad_s); these are the default.
  static constexpr double kRate_rad_s = KeyframeSequence::kDefaultStill_rad_s;
  static constexpr int kCycles = KeyframeSequence::kDefaultStillCycles;
  explicit StillnessWatch(double rate_rad_s = kRate_rad_s, int cycles = kCycles)
      : rate_rad_s_(rate_rad_s), cycles_needed_(cycles) {}
  void reset() {
    cycles_ = 0;
    has_last_ = false;
  }
  // One cycle; true once still.
  bool update(const agent::TorsoTilt& tilt, double dt_s);

 private:
  double rate_rad_s_;
  int cycles_needed_;
  Eigen::Vector3d last_ = Eigen::Vector3d::UnitZ();
  bool has_last_ = false;
  int cycles_ = 0;
};

// The lying phase of a `lie_first` get-up, shared by the skill and its tuner so that both end
// it alike: over once the joints are in lying_pose() and the torso is still by the motion's own
// stillness (KeyframeSequence::still_rad_s, still_cycles), but not before the shortest time
// that takes and not after the longest a fall takes to settle.
class LyingPhase {
 public:
  static constexpr double kMin_s = 0.2, kMax_s = 1.5;
  void reset(const KeyframeSequence& motion) {
    still_ = StillnessWatch(motion.still_rad_s, motion.still_cycles);
    elapsed_s_ = 0;
  }
  // One cycle of lying with this perception; true once the motion may start.
  bool done(const agent::TorsoTilt& tilt, const agent::JointAngles& joints, double dt_s);

 private:
  StillnessWatch still_;
  double elapsed_s_ = 0;
};

// The stand held after a get-up's motion, shared by the skill and its tuner so that both end
// it alike: over once the torso is still (a get-up can come up with momentum that a walk started
// at once would turn into a fall), but not before kMin_s and not after kMax_s.
class SettlePhase {
 public:
  static constexpr double kMin_s = 0.3, kMax_s = 1.5;
  void reset() {
    still_.reset();
    elapsed_s_ = 0;
  }
  // One cycle of standing with this perception; true once the stand may be judged.
  bool done(const agent::TorsoTilt& tilt, double dt_s);
  double elapsed_s() const { return elapsed_s_; }

 private:
  StillnessWatch still_;
  double elapsed_s_ = 0;
};

class GetUp final : public Behaviour {
 public:
  explicit GetUp(WalkEngine& engine) : engine_(&engine) {}
  std::string_view name() const override { return "get_up"; }
  void start(const SkillContext& ctx, const agent::Decision& d) override;
  Status step(const SkillContext& ctx, SkillOutput& out) override;
  bool abortable() const override { return false; }
  int attempts() const { return attempts_; }
  // Where the time of this get-up went so far, over all its attempts.
  struct Phases {
    double lying_s = 0, motion_s = 0, settle_s = 0;
  };
  const Phases& phases() const { return phases_; }

 private:
  void begin(const SkillContext& ctx);
  void play(const SkillContext& ctx);
  const KeyframeSequence& motion(const SkillContext& ctx) const;
  WalkEngine* engine_;
  KeyframePlayer player_;
  LyingPhase lying_phase_;
  SettlePhase settle_;
  bool front_ = true;
  bool lying_ = false;  // in the lying phase
  int attempts_ = 0;
  Phases phases_;
};

}  // namespace ssl::behaviors
