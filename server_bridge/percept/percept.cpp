#include "server_bridge/percept/percept.hpp"

namespace ssl::server_bridge {

void VisionPercept::clear() {
  landmarks.fill(std::nullopt);
  ball.reset();
  players.clear();
  lines.clear();
  my_position_m.reset();
  my_orientation_rad.reset();
  ball_position_m.reset();
}

void Percept::clear() {
  time_s.reset();
  game_state.reset();
  gyro_rad_s.reset();
  accel_m_s2.reset();
  joint_angle_rad.fill(std::nullopt);
  force.fill(std::nullopt);
  vision.reset();
  heard.clear();
  unknown_perceptors = 0;
  unknown_fields = 0;
}

}  // namespace ssl::server_bridge
