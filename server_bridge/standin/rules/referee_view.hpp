#pragma once
// What the referee is told each cycle and what it asks the physics world to do (protocol.md 9,
// 13.7). Physics-free values: the ODE world fills the view after its step and applies the
// actions before the next one.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <variant>
#include <vector>

#include "server_bridge/percept/play_mode.hpp"

namespace ssl::standin {

using server_bridge::PlayMode;
using server_bridge::Side;

struct RobotView {
  Side side = Side::kLeft;  // only initialised robots (with a team) are listed
  int unum = 1;             // 1..11
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();  // torso centre, world
  // The xy bounding rectangle of all the robot's bodies; the clearing rules test it against
  // circles and boxes. Empty: the referee uses the torso point.
  Eigen::AlignedBox2d bounds_m;
  bool touches_ball = false;  // any of its bodies was in contact with the ball in this step
};

struct RefereeView {
  Eigen::Vector3d ball_m = Eigen::Vector3d(0, 0, 0.042);
  Eigen::Vector3d ball_velocity_m_s = Eigen::Vector3d::Zero();
  // If the physics models the goals' GoalBox recorders, the goal whose box the ball touched
  // in this step; kUnknown otherwise (the referee then uses its own goal-line test).
  Side ball_in_goal_box = Side::kUnknown;
  std::vector<RobotView> robots;
  int agent_count = 0;  // connected agents, with or without a team (GetAgentCount)
  // (pass) commands received this cycle, in order.
  struct PassRequest {
    Side side = Side::kLeft;
    int unum = 1;
  };
  std::vector<PassRequest> pass_requests;
};

struct RobotMove {
  Side side = Side::kLeft;
  int unum = 1;
  // Where the torso goes; every body is translated with it, orientation kept, velocities zeroed
  // (SoccerBase::MoveAgent).
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
};

struct RefereeActions {
  // Put the ball here with zero linear and angular velocity and wake it (MoveBall).
  std::optional<Eigen::Vector3d> move_ball_m;
  std::vector<RobotMove> move_robots;  // at most one per robot, the final target of the cycle
  bool empty() const { return !move_ball_m && move_robots.empty(); }
};

// Trainer (monitor port) commands that concern the referee (protocol.md 10).
namespace trainer {
struct SetPlayMode {
  PlayMode mode = PlayMode::kPlayOn;
};
struct KickOff {
  Side side = Side::kUnknown;  // kUnknown: "None", a coin toss or the other team in the 2nd half
};
struct SetTime {
  double time_s = 0;
};
struct SetScore {
  int left = 0;
  int right = 0;
};
struct DropBall {};
}  // namespace trainer
using TrainerCommand =
    std::variant<trainer::SetPlayMode, trainer::KickOff, trainer::SetTime, trainer::SetScore, trainer::DropBall>;

}  // namespace ssl::standin
