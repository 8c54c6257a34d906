#include "behaviors/motion/keyframes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssl::behaviors {

double KeyframeSequence::total_s() const {
  double t = 0;
  for (const auto& f : frames) t += f.duration_s;
  return t;
}

void KeyframePlayer::start(const KeyframeSequence& seq, const agent::JointAngles& current) {
  seq_ = &seq;
  elapsed_s_ = 0;
  for (std::size_t i = 0; i < kJointCount; ++i) start_.angle_rad[i] = current[i];
  resolved_.clear();
  JointTargets carry = start_;
  for (const auto& f : seq.frames) {
    carry.overlay(f.pose);
    resolved_.push_back(carry);
  }
}

JointTargets interpolate(const KeyframeSequence& seq, const std::vector<JointTargets>& resolved,
                         const JointTargets& start, double t) {
  if (seq.frames.empty()) return start;
  const JointTargets* from = &start;
  for (std::size_t i = 0; i < seq.frames.size(); ++i) {
    const double d = seq.frames[i].duration_s;
    if (t < d || i + 1 == seq.frames.size()) {
      // Cosine easing: zero joint velocity at both ends of a segment, no jerk at frame changes.
      const double a = d <= 0 ? 1.0 : std::clamp(t / d, 0.0, 1.0);
      const double w = 0.5 - 0.5 * std::cos(std::numbers::pi * a);
      JointTargets out;
      for (std::size_t j = 0; j < kJointCount; ++j) {
        const auto& b = resolved[i].angle_rad[j];
        const auto& f = from->angle_rad[j];
        if (b && f) out.angle_rad[j] = *f + w * (*b - *f);
        else out.angle_rad[j] = b ? b : f;
      }
      return out;
    }
    t -= d;
    from = &resolved[i];
  }
  return resolved.back();
}

JointTargets KeyframePlayer::step(double dt) {
  if (!seq_) return start_;
  elapsed_s_ += dt;
  return interpolate(*seq_, resolved_, start_, elapsed_s_);
}

std::size_t KeyframePlayer::frame_index() const {
  if (!seq_) return 0;
  double t = 0;
  for (std::size_t i = 0; i < seq_->frames.size(); ++i) {
    t += seq_->frames[i].duration_s;
    if (elapsed_s_ < t) return i;
  }
  return seq_->frames.size();
}

}  // namespace ssl::behaviors
