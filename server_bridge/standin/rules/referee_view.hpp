#pragma once
// What the referee is told each cycle and what it asks the physics world to do (protocol.md 9,
// 13.7). Physics-free values: the ODE world fills the view after its step and applies the
// actions before the next one.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "server_bridge/net/foul.hpp"
#include "server_bridge/percept/play_mode.hpp"

namespace ssl::standin {

using server_bridge::PlayMode;
using server_bridge::Side;
using server_bridge::FoulType;

struct RobotView {
  Side side = Side::kLeft;  // only initialised robots (with a team) are listed
  int unum = 1;             // 1..11
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();  // torso centre, world
  // The xy bounding rectangle of the robot's colliders (GetAgentBoundingRect); the clearing
  // rules test it against circles and boxes. Empty: the referee uses the torso point.
  Eigen::AlignedBox2d bounds_m;
  // The same in 3D (GetAgentBoundingBox), for the safe-reposition search; empty: the 2D bounds
  // (or the torso point) at the torso's height.
  Eigen::AlignedBox3d box_m;
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();  // torso, world (charging rule)
  bool touches_ball = false;  // any of its bodies was in contact with the ball in this step
};

// One contact point between two robots in this step, as the AgentCollisionHandlers of the real
// server see it: every robot collider carries one except the feet and toes (protocol.md 13.4),
// and each handler of the pair is told of each contact point, so `handlers` is 1 or 2.
struct RobotContact {
  Side side_a = Side::kLeft;
  int unum_a = 1;
  Side side_b = Side::kRight;
  int unum_b = 1;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  int handlers = 1;
};

// A foul the referee recorded (SoccerRuleAspect::mFouls), in the order it was recorded.
struct CommittedFoul {
  FoulType type = FoulType::kNone;
  Side side = Side::kLeft;
  int unum = 1;
};

struct RefereeView {
  Eigen::Vector3d ball_m = Eigen::Vector3d(0, 0, 0.042);
  Eigen::Vector3d ball_velocity_m_s = Eigen::Vector3d::Zero();
  // The goal whose GoalBox recorder saw the ball in this step (the left one is asked first;
  // protocol.md 13.2); kUnknown when neither did, and the referee then uses its own goal-line
  // test.
  Side ball_in_goal_box = Side::kUnknown;
  std::vector<RobotView> robots;
  // Robot-robot contacts of this step, in collision order.
  std::vector<RobotContact> robot_contacts;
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
  std::vector<CommittedFoul> fouls;     // recorded this cycle, in order
  bool empty() const { return !move_ball_m && move_robots.empty() && fouls.empty(); }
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
