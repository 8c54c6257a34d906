#pragma once
// Keyframe motions (get-up, kicks): a sequence of joint poses, each reached over its duration
// by smooth interpolation from the one before. The first frame starts from wherever the joints
// are when the motion starts, so a motion can begin from any posture.
#include <string>
#include <vector>

#include "behaviors/motion/joint_targets.hpp"

namespace ssl::behaviors {

struct Keyframe {
  double duration_s = 0.2;
  JointTargets pose;  // joints not named keep the previous frame's target
};

struct KeyframeSequence {
  std::string name;
  std::vector<Keyframe> frames;
  // A get-up that first lies straight and still, to start from the posture it is tuned from
  // (behaviors/skills/get_up.hpp).
  bool lie_first = false;
  // When the lying torso counts as still: turning slower than still_rad_s for still_cycles
  // cycles in a row. A throw from the back needs a stiller start than a push up from the front.
  static constexpr double kDefaultStill_rad_s = 0.3;
  static constexpr int kDefaultStillCycles = 5;
  double still_rad_s = kDefaultStill_rad_s;
  int still_cycles = kDefaultStillCycles;
  double total_s() const;
};

class KeyframePlayer {
 public:
  // Starts `seq` from the measured `current` angles.
  void start(const KeyframeSequence& seq, const agent::JointAngles& current);
  // Advances by dt and returns the targets of this cycle.
  JointTargets step(double dt);
  bool done() const { return !seq_ || elapsed_s_ >= seq_->total_s(); }
  double elapsed_s() const { return elapsed_s_; }
  // Index of the frame being played (frames.size() once done).
  std::size_t frame_index() const;

 private:
  const KeyframeSequence* seq_ = nullptr;
  std::vector<JointTargets> resolved_;  // each frame with the carried-forward joints filled in
  JointTargets start_;
  double elapsed_s_ = 0;
};

// Target at `t` seconds into `seq` started from `start` (exposed for the tests).
JointTargets interpolate(const KeyframeSequence& seq, const std::vector<JointTargets>& resolved,
                         const JointTargets& start, double t);

}  // namespace ssl::behaviors
