#pragma once
// Percept -> WorldState, one cycle at a time (DESIGN.md, CONVENTIONS.md "Representations"): a
// fixed order of modules, each with one job, each feeding the next through values:
//   game state -> joint angles + kinematics -> IMU tilt and falls -> odometry + self
//   localization -> ball filter -> players (vision, then teammates' messages).
// No ground-truth perceptor is ever read here (protocol.md 5.1: they are off in competition).
#include <optional>
#include <string>

#include "agent/ball/ball_filter.hpp"
#include "agent/comm/team_message.hpp"
#include "agent/imu/orientation_filter.hpp"
#include "agent/kinematics/forward_kinematics.hpp"
#include "agent/localization/field_sightings.hpp"
#include "agent/localization/self_localizer.hpp"
#include "agent/odometry/leg_odometry.hpp"
#include "agent/players/player_tracker.hpp"
#include "agent/world/game_state_tracker.hpp"
#include "agent/world/world_state.hpp"
#include "server_bridge/percept/percept.hpp"
#include "server_bridge/robot/robot_model.hpp"

namespace ssl::agent {

struct WorldModelParams {
  SelfLocalizerParams localization;
  OrientationFilterParams orientation;
  BallFilterParams ball;
  BallRollModel roll;
  PlayerTrackerParams players;
  FallThresholds falls;
  LegOdometryParams leg_odometry;
  CommLayout comm;                      // layout of teammates' messages
  double ball_sigma_base_m = 0.03;      // ball sighting noise: base + per_m * distance
  double ball_sigma_per_m = 0.02;
  double beam_xy_sigma_m = 0.05;        // beam noise (protocol.md 6.3)
  double beam_heading_sigma_rad = 0.1;  // 10 deg, uniform; its standard deviation is ~5.8 deg
};

class WorldModel {
 public:
  // `team_name` is the name given in init: hear labels and seen players carry it (protocol.md 7).
  WorldModel(const server_bridge::RobotModel& model, std::string team_name, WorldModelParams params = {});

  // One perception. The torso's ground motion since the previous cycle comes from the legs
  // (leg_odometry.hpp) unless `walk_translation_m` gives the walk engine's own estimate (robot
  // frame, x forward, y left); the heading change is always the gyro's.
  const WorldState& update(const server_bridge::Percept& percept,
                           const std::optional<Eigen::Vector2d>& walk_translation_m = std::nullopt);

  // The behaviour sent (beam x y rot) in its own team frame (protocol.md 6.3): the pose is known
  // up to the beam noise, so self localization restarts there.
  void notify_beam(const Pose2& target);

  const WorldState& state() const { return state_; }
  const SelfLocalizer& localizer() const { return localizer_; }
  const ForwardKinematics& kinematics() const { return kinematics_; }
  // Every body of this cycle relative to the torso (indices of the robot model).
  const BodyPoses& body_poses() const { return poses_; }

 private:
  // Joint angles, kinematics, tilt, falls; returns the leg odometry of this cycle.
  Eigen::Vector2d update_body(const server_bridge::Percept& p, double dt);
  void update_vision(const server_bridge::VisionPercept& v);
  void update_ball(const server_bridge::VisionPercept* v, double dt);
  void update_hearing(const server_bridge::Percept& p);
  void publish_pose();

  WorldModelParams params_;
  std::string team_name_;
  ForwardKinematics kinematics_;
  BodyPoses poses_;
  GameStateTracker game_;
  OrientationFilter orientation_;
  LegOdometry leg_odometry_;
  SelfLocalizer localizer_;
  BallFilter ball_;
  PlayerTracker players_;
  FieldSightings sightings_;
  WorldState state_;
  double last_server_time_s_ = -1;
};

}  // namespace ssl::agent
