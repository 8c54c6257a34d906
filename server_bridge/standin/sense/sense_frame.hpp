#pragma once
// Everything one agent perceives in one cycle, in SI units (radians, metres, seconds), as the
// physics loop and the sensors of the stand-in compute it. The writer turns it into the exact
// text the real server sends (protocol.md 5, 13.6); degrees appear only there.
#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "server_bridge/percept/percept.hpp"
#include "server_bridge/percept/play_mode.hpp"
#include "server_bridge/robot/joint_id.hpp"

namespace ssl::standin {

struct GameStateSense {
  // The server announces unum and team once, in the first GS after the team assignment
  // (protocol.md 3.5): set them only in that cycle.
  std::optional<int> unum;
  server_bridge::Side side = server_bridge::Side::kUnknown;  // kUnknown: no (team ...) field
  int score_left = 0;   // ReportScore is true in naosoccersim.rb, so sl/sr are always sent
  int score_right = 0;
  double game_time_s = 0;
  server_bridge::PlayMode play_mode = server_bridge::PlayMode::kBeforeKickOff;
};

// The See perceptor's content. The landmark array is written in the scene-graph order of the
// real server (see agent_message_writer.cpp); players and lines in the order of the vectors.
using VisionSense = server_bridge::VisionPercept;

struct SenseFrame {
  double time_s = 0;  // simulation time, (time (now T))
  GameStateSense game_state;
  std::vector<server_bridge::HeardMessage> heard;  // at most one per team and cycle (protocol.md 7)
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();  // torso frame
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();  // torso frame
  // Joints the robot type has; absent ones (toes on types 0-3) are not written.
  std::array<std::optional<double>, server_bridge::kJointCount> joint_angle_rad{};
  // Absent: the foot touched nothing in the step, so the server writes no FRP line at all.
  std::array<std::optional<server_bridge::ForceResistance>, server_bridge::kFootCount> force{};
  std::optional<VisionSense> vision;  // only on vision cycles (every 3rd, protocol.md 4)
};

}  // namespace ssl::standin
