#pragma once
// What a player decides at a decision point (DESIGN.md: Observation -> Decision -> Skill): a
// behaviour and its arguments, produced by a policy or by the heuristic strategy and carried out
// by behaviors/. Targets are in the team field frame, so a decision means the same on either
// side of the field.
#include <Eigen/Core>

#include <cstdint>
#include <string_view>
#include <vector>

#include "agent/field/pose2.hpp"

namespace ssl::agent {

enum class BehaviourId : std::uint8_t {
  kStand,      // hold still
  kGetUp,      // pre-empts every other decision while fallen
  kWalkTo,     // target.position, facing target.heading_rad
  kTurnTo,     // turn on the spot to target.heading_rad
  kDribbleTo,  // push the ball towards target.position
  kKickTo,     // kick the ball towards target.position with `strength` in [0, 1]
  kBeam,       // (beam) to target, only where beam_allowed()
};
inline constexpr int kBehaviourCount = 7;

std::string_view behaviour_name(BehaviourId b);

struct Decision {
  BehaviourId behaviour = BehaviourId::kStand;
  Pose2 target;
  double strength = 0;
  std::vector<float> message;  // communicator output to say, layout values in [-1, 1]
  // A decision just made rather than one held from an earlier decision point: a behaviour that
  // has finished starts again when a fresh decision picks it once more (a second kick to the
  // same teammate is a second kick), while a held one leaves it done.
  bool fresh = false;

  static Decision stand() { return {}; }
  static Decision walk_to(const Pose2& t) { return {BehaviourId::kWalkTo, t, 0, {}}; }
  static Decision kick_to(const Eigen::Vector2d& p, double s) { return {BehaviourId::kKickTo, {p, 0}, s, {}}; }
};

}  // namespace ssl::agent
