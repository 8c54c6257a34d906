#pragma once
// Whether the robot is upright or lying, and on which side, from the torso tilt. A get-up skill
// needs the side: lying on the front (face down, +y towards the ground), on the back, or on the
// left/right side (protocol.md 13.6: ACC is the gravity reaction in the torso frame).
#include <cstdint>
#include <string_view>

#include "agent/imu/orientation_filter.hpp"

namespace ssl::agent {

enum class FallState : std::uint8_t { kUpright, kTilted, kFallenFront, kFallenBack, kFallenLeft, kFallenRight };

struct FallThresholds {
  double tilted_rad = 0.26;  // 15 deg: leaning, a walk may still recover
  double fallen_rad = 0.70;  // 40 deg: past any recovery, lying or about to: get up
};

FallState classify_fall(const TorsoTilt& tilt, FallThresholds thresholds = {});
bool is_fallen(FallState s);
std::string_view fall_state_name(FallState s);

}  // namespace ssl::agent
