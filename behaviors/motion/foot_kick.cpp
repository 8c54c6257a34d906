#include "behaviors/motion/foot_kick.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssl::behaviors {

namespace {

double ease(double a) { return 0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp(a, 0.0, 1.0)); }

FootFrame mix(const FootFrame& a, const FootFrame& b, double w) {
  auto m = [w](double x, double y) { return x + w * (y - x); };
  FootFrame f;
  f.sway_m = m(a.sway_m, b.sway_m);
  f.forward_m = m(a.forward_m, b.forward_m);
  f.side_m = m(a.side_m, b.side_m);
  f.lift_m = m(a.lift_m, b.lift_m);
  f.pitch_rad = m(a.pitch_rad, b.pitch_rad);
  f.lean_rad = m(a.lean_rad, b.lean_rad);
  f.surge_m = m(a.surge_m, b.surge_m);
  return f;
}

}  // namespace

double total_s(const std::vector<FootFrame>& frames) {
  double s = 0;
  for (const auto& f : frames) s += f.duration_s;
  return s;
}

FootKickPose foot_kick_pose(const std::vector<FootFrame>& frames, double t, Leg kicking) {
  FootFrame now;  // the stand: every offset zero
  FootFrame from;
  for (const auto& f : frames) {
    if (t < f.duration_s) {
      now = mix(from, f, ease(t / std::max(f.duration_s, 1e-9)));
      break;
    }
    t -= f.duration_s;
    from = now = f;
  }
  FootKickPose p;
  p.lean_rad = now.lean_rad;
  if (kicking == Leg::kRight) {
    p.right_forward_m = now.forward_m;
    p.right_left_m = -now.side_m;
    p.right_lift_m = now.lift_m;
    p.right_pitch_rad = now.pitch_rad;
    p.sway_m = now.sway_m;
    p.left_forward_m = -now.surge_m;
  } else {
    p.left_forward_m = now.forward_m;
    p.left_left_m = now.side_m;
    p.left_lift_m = now.lift_m;
    p.left_pitch_rad = now.pitch_rad;
    p.sway_m = -now.sway_m;
    p.right_forward_m = -now.surge_m;
  }
  return p;
}

}  // namespace ssl::behaviors
