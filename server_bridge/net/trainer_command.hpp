#pragma once
// Trainer commands for the monitor port (protocol.md 10). Each function returns the text of one
// command; several may be concatenated into one message. The server never answers them.
// Positions are global (x toward the right-hand goal); headings are in radians, 0 facing +x,
// counter-clockwise, and converted here to the server's "move" angle.
#include <Eigen/Core>

#include <string>

#include "server_bridge/percept/play_mode.hpp"

namespace ssl::server_bridge::trainer {

std::string play_mode(PlayMode mode);
// Side::kUnknown asks for "None": a coin toss, or the other team in the second half.
std::string kick_off(Side side);
std::string ball_position(const Eigen::Vector3d& position_m);
std::string ball_velocity(const Eigen::Vector3d& velocity_m_s);
std::string ball_state(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s);
// Translates every body of the robot; its orientation is kept and its velocities zeroed.
std::string agent_position(int unum, Side side, const Eigen::Vector3d& torso_m);
// Translates and sets the robot upright, facing `heading_rad`.
std::string agent_move(int unum, Side side, const Eigen::Vector3d& torso_m, double heading_rad);
std::string select(int unum, Side side);
std::string select_none();
std::string select_next();
std::string kill(int unum, Side side);
std::string kill_selected();
std::string repos(int unum, Side side);
std::string repos_selected();
std::string drop_ball();
std::string game_time(double time_s);
std::string score(int left, int right);
std::string request_full_state();
std::string kill_sim();

// The server's "move" angle: degrees applied to the NAO frame, whose forward is +y, so -90 faces
// +x (protocol.md 10).
double move_angle_deg(double heading_rad);

}  // namespace ssl::server_bridge::trainer
