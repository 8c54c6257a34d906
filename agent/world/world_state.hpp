#pragma once
// Everything the agent believes about the world after one cycle (DESIGN.md: Percept ->
// WorldState). A value: behaviours, the observation builder and the say encoder read it and
// never reach into the filters that made it. Positions are in the team-mirrored field frame
// (x towards the opponent goal, protocol.md 6.3), metres and radians; times are game time
// unless named server time.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <vector>

#include "agent/field/pose2.hpp"
#include "agent/imu/fall_state.hpp"
#include "agent/imu/orientation_filter.hpp"
#include "agent/kinematics/forward_kinematics.hpp"
#include "agent/players/player_tracker.hpp"
#include "agent/world/game_state_tracker.hpp"

namespace ssl::agent {

struct SelfState {
  Pose2 pose;                                   // torso centre on the ground, heading of +y
  Eigen::Vector2d position_sigma_m = Eigen::Vector2d::Constant(10);
  double heading_sigma_rad = 3;
  bool localized = false;                       // a landmark fix has been made
  double localization_quality = 0;              // 0..1, see SelfLocalizer
  TorsoTilt tilt;
  FallState fall = FallState::kUpright;
  double torso_height_m = 0;                    // torso centre above the lowest sole (kinematics)
  JointAngles joints{};                         // radians, by JointId
  Eigen::Isometry3d camera_in_torso = Eigen::Isometry3d::Identity();
  std::array<bool, server_bridge::kFootCount> foot_contact{};  // FRP present (lf, rf, lf1, rf1)
};

struct BallState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d rest_position = Eigen::Vector2d::Zero();  // where it will stop (roll model)
  Eigen::Vector2d position_sigma_m = Eigen::Vector2d::Constant(10);
  Eigen::Vector2d relative = Eigen::Vector2d::Zero();       // from the robot: x forward, y left
  bool known = false;                                       // seen or told at least once
  double last_seen_s = -1;                                  // game time of our own last sighting
  bool seen_this_cycle = false;
};

// The last communicator message heard from a teammate (TeamMessage::comm): a learned policy's
// received-message input (a3c3.md §1.2) outlives the cycle it was heard in, since a team hears
// about one message every two cycles.
struct HeardComm {
  std::vector<float> values;
  double time_s = -1;  // game time of the message; -1: none heard
};

struct WorldState {
  int cycle = 0;                 // perceptions processed
  bool vision_this_cycle = false;
  GameInfo game;
  SelfState self;
  BallState ball;
  std::array<PlayerEstimate, kTeamSize> teammates{};  // by unum - 1; our own slot mirrors self
  std::array<PlayerEstimate, kTeamSize> opponents{};
  std::vector<TeamMessage> heard_this_cycle;         // decoded teammate messages
  std::array<HeardComm, kTeamSize> teammate_comm{};  // by unum - 1
};

}  // namespace ssl::agent
