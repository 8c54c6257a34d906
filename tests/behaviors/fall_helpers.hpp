#pragma once
// Pushes a standing robot over onto its front or back with its own ankles (no trainer help):
// ankle pitch drives the shanks forward or backward over flat feet.
#include <cstdio>
#include <cstdlib>

#include "solo_robot.hpp"

namespace ssl::behaviors::testing {

// Drives the robot over until it lies on the wanted side by its own fall state and tilt, then
// returns whether the ground truth agrees. The loop stops on what the agent perceives, not on
// the ground truth: the monitor's update may be a step ahead of the percept or not (the server
// steps while the agent thinks), and a loop stopped by it would not run alike from one run to
// the next.
inline bool tip_over(SoloRobot& robot, bool front, int max_cycles = 150) {
  const auto lying = front ? agent::FallState::kFallenFront : agent::FallState::kFallenBack;
  for (int i = 0; i < max_cycles; ++i) {
    server_bridge::Action a;
    write_commands(JointCommands{}, robot.player().model(), a);
    const bool falling = robot.player().world().self.fall == lying;  // then the joints hold
    const double v = falling ? 0.0 : front ? 4.0 : -4.0;
    a.joint_velocity_rad_s[server_bridge::index_of(JointId::kLAnklePitch)] = v;
    a.joint_velocity_rad_s[server_bridge::index_of(JointId::kRAnklePitch)] = v;
    a.joint_velocity_rad_s[server_bridge::index_of(JointId::kLHipPitch)] = -0.75 * v;
    a.joint_velocity_rad_s[server_bridge::index_of(JointId::kRHipPitch)] = -0.75 * v;
    robot.cycle(a);
    const auto& self = robot.player().world().self;
    if (std::getenv("SSL_DEBUG_FALL") && i % 10 == 0)
      std::printf("tip %d: fall %d upright %.2f pitch %.2f\n", i, static_cast<int>(self.fall),
                  robot.truth().uprightness, self.tilt.pitch_rad());
    if (self.fall == lying && self.tilt.up.z() < 0.3) return robot.truth().uprightness < 0.4;
  }
  return false;
}

}  // namespace ssl::behaviors::testing
