#pragma once
// A player's observation for a policy (the A3C3 paper's 3dSSL: each player observes the
// estimated positions of all players and of the ball, the ball's predicted rest position, its
// own orientation and every player's distance to the ball), built from its own WorldState only
// (never from ground truth). The layout is versioned: a policy file stores the version it was
// trained with, and a change of order, scale or size must bump kObservationVersion.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "agent/world/world_state.hpp"

namespace ssl::agent {

inline constexpr int kObservationVersion = 1;

// Layout v1 (positions / (15, 10), distances / 30, velocities / 5, confidence exp(-age / 5 s)):
//   self:      x, y, cos heading, sin heading, distance to ball, fallen          (6)
//   ball:      x, y, vx, vy, rest x, rest y, confidence                        (7)
//   game:      play on, our set piece, their set piece, our score - their score (4)
//   teammates: 10 x (x, y, distance to ball, confidence), by unum, self skipped (40)
//   opponents: 11 x (x, y, distance to ball, confidence), by unum              (44)
inline constexpr int kObservationSize = 6 + 7 + 4 + 40 + 44;

struct Observation {
  int version = kObservationVersion;
  std::vector<float> features;  // kObservationSize values
};

struct ObservationParams {
  double confidence_time_s = 5.0;
};

Observation build_observation(const WorldState& w, ObservationParams params = {});
// The name of every feature, in order (for policy files and debugging).
const std::vector<std::string>& observation_feature_names();

}  // namespace ssl::agent
