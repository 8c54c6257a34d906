// The guard against a failed solver step: a robot the step leaves moving impossibly fast is put
// back where the step found it, at rest, and the world steps on; ordinary motion is untouched.
#include <gtest/gtest.h>

#include <vector>

#include "server_bridge/robot/robot_model.hpp"
#include "server_bridge/standin/physics/physics_world.hpp"

namespace ssl::standin {
namespace {

TEST(PhysicsGuard, ARunawayRobotIsPutBackAtRestAndTheOthersPlayOn) {
  PhysicsWorld world;
  const int a = world.add_robot(server_bridge::nao_model(0), {-2, 0, 0.4});
  const int b = world.add_robot(server_bridge::nao_model(0), {2, 0, 0.4});
  for (int i = 0; i < 25; ++i) world.step();
  EXPECT_TRUE(world.robots_restored_last_step().empty());

  // A shank spinning at 1e5 rad/s, as a failed LCP leaves the bodies it touched.
  world.set_body_velocity(a, 5, {0, 0, 0}, {1e5, 0, 0});
  const BodyPose before = world.torso_pose(a);
  world.set_body_velocity(b, 0, {0.5, 0, 0}, {0, 0, 0});  // an ordinary push
  world.step();
  ASSERT_EQ(world.robots_restored_last_step(), std::vector<int>{a});
  EXPECT_LT((world.torso_pose(a).position_m - before.position_m).norm(), 1e-12);
  EXPECT_LT(world.torso_velocity_m_s(a).norm(), 1e-12);
  EXPECT_GT(world.torso_velocity_m_s(b).norm(), 0.03) << "the other robot's push is kept";

  for (int i = 0; i < 50; ++i) world.step();
  EXPECT_TRUE(world.robots_restored_last_step().empty());
  EXPECT_TRUE(world.torso_pose(a).position_m.allFinite());
  EXPECT_GT(world.torso_pose(a).position_m.z(), 0.1);
}

TEST(PhysicsGuard, AFlyingTorsoIsCaughtTooAndTheBallIsLeftAlone) {
  PhysicsWorld world;
  const int a = world.add_robot(server_bridge::nao_model(2), {-3, 0, 0.4});
  world.set_ball_velocity({3, 0, 0});
  world.step();
  world.set_body_velocity(a, 0, {1e4, 0, 0}, {0, 0, 0});
  world.step();
  EXPECT_EQ(world.robots_restored_last_step(), std::vector<int>{a});
  EXPECT_GT(world.ball_velocity().norm(), 1.0);
  for (int i = 0; i < 10; ++i) world.step();
  EXPECT_TRUE(world.torso_pose(a).position_m.allFinite());
  EXPECT_LT((world.torso_pose(a).position_m - Eigen::Vector3d(-3, 0, 0.4)).norm(), 0.5);
}

}  // namespace
}  // namespace ssl::standin
