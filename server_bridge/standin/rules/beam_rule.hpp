#pragma once
// The (beam x y rot) effector's rule (protocol.md 6.3, 13.7; BeamEffector): allowed only in
// BeforeKickOff, Goal_Left and Goal_Right; noise, clamping to the own half, mirroring for the
// right team and the team's yaw offset. Pure apart from the RNG.
#include <Eigen/Core>

#include <optional>
#include <random>

#include "server_bridge/percept/play_mode.hpp"
#include "server_bridge/standin/rules/rule_params.hpp"

namespace ssl::standin {

struct BeamRequest {
  double x_m = 0;  // team frame: own half is x < 0, x towards the opponent goal
  double y_m = 0;
  double rot_deg = 0;  // 0 faces the opponent goal, counter-clockwise positive
};

struct BeamPlacement {
  // The torso centre, global, z = AgentRadius.
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
  // Global yaw of the robot's body frame, whose forward is +y: the torso rotation is replaced by
  // Rz(yaw_rad) (upright), every other body follows rigidly, velocities are zeroed.
  double yaw_rad = 0;
};

// The team yaw offset that makes rot 0 face the opponent goal: -90 deg left, +90 deg right
// (GameStateAspect::RequestInitOrientation).
double team_yaw_offset_rad(server_bridge::Side side);

// nullopt: the play mode forbids beaming, the side is unknown, or the numbers are not finite.
std::optional<BeamPlacement> beam_placement(const BeamRequest& request, server_bridge::Side side,
                                            server_bridge::PlayMode mode, const RuleParams& params,
                                            std::mt19937_64& rng);

}  // namespace ssl::standin
