#pragma once
// Pushes a standing robot over onto its front or back with its own ankles (no trainer help):
// ankle pitch drives the shanks forward or backward over flat feet.
#include <cstdio>
#include <cstdlib>

#include "solo_robot.hpp"

namespace ssl::behaviors::testing {

// Returns true once the agent's own fall state says it is lying on the wanted side.
inline bool tip_over(SoloRobot& robot, bool front, int max_cycles = 150) {
  for (int i = 0; i < max_cycles; ++i) {
    server_bridge::Action a;
    write_commands(JointCommands{}, robot.player().model(), a);
    const double v = front ? 4.0 : -4.0;
    a.joint_velocity_rad_s[server_bridge::index_of(JointId::kLAnklePitch)] = v;
    a.joint_velocity_rad_s[server_bridge::index_of(JointId::kRAnklePitch)] = v;
    a.joint_velocity_rad_s[server_bridge::index_of(JointId::kLHipPitch)] = front ? -3.0 : 3.0;
    a.joint_velocity_rad_s[server_bridge::index_of(JointId::kRHipPitch)] = front ? -3.0 : 3.0;
    robot.cycle(a);
    const auto f = robot.player().world().self.fall;
    if (std::getenv("SSL_DEBUG_FALL") && i % 10 == 0)
      std::printf("tip %d: fall %d upright %.2f pitch %.2f\n", i, static_cast<int>(f), robot.truth().uprightness,
                  robot.player().world().self.tilt.pitch_rad());
    if (f == (front ? agent::FallState::kFallenFront : agent::FallState::kFallenBack) &&
        robot.truth().uprightness < 0.3)
      return true;
  }
  return false;
}

}  // namespace ssl::behaviors::testing
