#pragma once
// Kick the ball toward a field point: approach the spot behind the ball for the chosen foot
// (WalkTo as a sub-behaviour, then fine alignment on the ball's egocentric position), stop,
// and play the kick motion of the kick whose range holds the distance (short or long): its
// foot-space frames (foot_kick.hpp) or its joint keyframes. The
// approach is abortable; the motion is not. kDribbleTo walks through the ball instead.
#include <cstdint>
#include <optional>
#include <vector>

#include "behaviors/motion/keyframes.hpp"
#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/skills/ball_approach.hpp"
#include "behaviors/skills/behaviour.hpp"

namespace ssl::behaviors {

class KickTo final : public Behaviour {
 public:
  KickTo(WalkEngine& engine, const SkillParams& params, bool dribble = false);
  std::string_view name() const override { return dribble_ ? "dribble_to" : "kick_to"; }
  void start(const SkillContext& ctx, const agent::Decision& d) override;
  void retarget(const agent::Decision& d) override { target_ = d.target.position; }
  Status step(const SkillContext& ctx, SkillOutput& out) override;
  bool abortable() const override { return phase_ != Phase::kKick; }
  int kicks_started() const { return kicks_started_; }
  // Stops whose placement was judged off, sending the approach round again.
  int placements_refused() const { return placements_refused_; }
  // Cycles spent walking to the spot (`turn` of them turning on the spot), aligning close to
  // the ball, stopped and kicking.
  struct PhaseCycles {
    std::uint64_t walk = 0, turn = 0, align = 0, stop = 0, kick = 0;
  };
  const PhaseCycles& phase_cycles() const { return phase_cycles_; }
  // The head while the kick stops and kicks: straight ahead at the scan's pitch. A scanning
  // head moves the centre of mass and twists the torso, and the kick is tuned without that.
  static void hold_head(const SkillParams& params, JointTargets& targets);

 private:
  enum class Phase { kApproach, kStop, kKick, kDone };
  Status approach(const SkillContext& ctx, SkillOutput& out);
  Status step_phase(const SkillContext& ctx, SkillOutput& out);

  WalkEngine* engine_;
  bool dribble_;
  std::vector<KeyframeSequence> left_motions_;  // mirrored kick motions, by kick index
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
  Phase phase_ = Phase::kApproach;
  std::size_t kick_ = 0;
  bool left_foot_ = false;
  KeyframePlayer player_;       // a joint-keyframe kick
  double kick_elapsed_s_ = 0;   // into a foot-space kick
  int kicks_started_ = 0;
  int placements_refused_ = 0;
  PhaseCycles phase_cycles_;
  int aligned_cycles_ = 0;
  bool aligning_ = false;  // on the last stretch, lined up behind the ball
  SteerState steer_;
  std::optional<Eigen::Vector2d> corner_;            // the corner round the ball walked to, from the ball
  static constexpr double kStagingM = 0.25;          // behind the spot: where the walk there ends
  static constexpr double kLastStretchSpeed = 0.25;  // m/s, lined up and more than 10 cm off
  static constexpr double kFurthestAheadM = 0.01;    // the most the ball may lie beyond its placement to stop
  // While stopped: the ball as seen, averaged, judged without the walk's sway in it.
  Eigen::Vector2d settled_sum_ = Eigen::Vector2d::Zero();
  int settled_cycles_ = 0;
  int rest_cycles_ = 0;                 // standing still, walk at rest
  static constexpr int kRestCycles = 10;
  static constexpr int kLookCycles = 60;  // for the 8 sightings the placement is judged by
};

}  // namespace ssl::behaviors
