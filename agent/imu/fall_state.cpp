#include "agent/imu/fall_state.hpp"

#include <cmath>

namespace ssl::agent {

FallState classify_fall(const TorsoTilt& tilt, FallThresholds thresholds) {
  const double angle = tilt.tilt_rad();
  if (angle < thresholds.tilted_rad) return FallState::kUpright;
  if (angle < thresholds.fallen_rad) return FallState::kTilted;
  // The side nearest the ground is the torso axis that points most downwards: "up" has its
  // largest horizontal component against it.
  const Eigen::Vector3d u = tilt.up.normalized();
  if (std::abs(u.y()) >= std::abs(u.x())) return u.y() < 0 ? FallState::kFallenFront : FallState::kFallenBack;
  return u.x() < 0 ? FallState::kFallenRight : FallState::kFallenLeft;
}

bool is_fallen(FallState s) {
  return s == FallState::kFallenFront || s == FallState::kFallenBack || s == FallState::kFallenLeft ||
         s == FallState::kFallenRight;
}

std::string_view fall_state_name(FallState s) {
  switch (s) {
    case FallState::kUpright: return "upright";
    case FallState::kTilted: return "tilted";
    case FallState::kFallenFront: return "fallen_front";
    case FallState::kFallenBack: return "fallen_back";
    case FallState::kFallenLeft: return "fallen_left";
    case FallState::kFallenRight: return "fallen_right";
  }
  return "unknown";
}

}  // namespace ssl::agent
