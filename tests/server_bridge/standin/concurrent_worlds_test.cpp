// Worlds stepped at the same time on different threads (several stand-ins in one process, as
// the tuners and tests run them) do not share ODE's step machinery: each steps as it would
// alone, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "server_bridge/robot/robot_model.hpp"
#include "server_bridge/standin/physics/physics_world.hpp"

namespace ssl::standin {
namespace {

using server_bridge::JointId;

// A robot swinging its arms and legs for `steps` cycles; where its torso and three joints end.
std::vector<double> swing(int type, int steps) {
  PhysicsWorld world;
  const int r = world.add_robot(server_bridge::nao_model(type), {0, 0, 0.4});
  for (int i = 0; i < steps; ++i) {
    const double v = 3.0 * std::sin(0.15 * i + type);
    for (const JointId j : {JointId::kLShoulderPitch, JointId::kRShoulderPitch, JointId::kLHipPitch,
                            JointId::kRKnee, JointId::kNeckYaw})
      world.command_joint(r, j, v);
    world.step();
  }
  std::vector<double> out;
  const BodyPose p = world.torso_pose(r);
  for (int k = 0; k < 3; ++k) out.push_back(p.position_m[k]);
  for (const JointId j : {JointId::kLShoulderPitch, JointId::kRKnee, JointId::kNeckYaw})
    out.push_back(world.joint_angle_rad(r, j).value_or(NAN));
  return out;
}

TEST(ConcurrentWorlds, EachStepsAsItWouldAlone) {
  constexpr int kSteps = 400;
  const std::vector<double> alone0 = swing(0, kSteps);
  const std::vector<double> alone4 = swing(4, kSteps);
  for (int round = 0; round < 3; ++round) {
    std::vector<double> together0, together4;
    std::thread a([&] { together0 = swing(0, kSteps); });
    std::thread b([&] { together4 = swing(4, kSteps); });
    a.join();
    b.join();
    EXPECT_EQ(together0, alone0);
    EXPECT_EQ(together4, alone4);
  }
}

}  // namespace
}  // namespace ssl::standin
