#include "behaviors/skills/head_scan.hpp"

#include <cmath>
#include <numbers>

namespace ssl::behaviors {

void HeadScan::step(const SkillContext& ctx, JointTargets& targets) {
  const auto& h = ctx.params.head;
  time_s_ += ctx.dt_s;
  const double yaw = h.scan_amplitude_rad * std::sin(2 * std::numbers::pi * time_s_ / h.scan_period_s);
  targets[JointId::kNeckYaw] = yaw;
  targets[JointId::kNeckPitch] = h.pitch_rad;
}

}  // namespace ssl::behaviors
