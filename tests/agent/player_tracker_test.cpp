#include "agent/players/player_tracker.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "agent/kinematics/forward_kinematics.hpp"
#include "synthetic_vision.hpp"

namespace ssl::agent {
namespace {

TEST(PlayerTracker, TeammatesAndOpponentsFromVisionSkippingSelf) {
  testing::SyntheticRobot r;
  r.global = {{-2, 0}, 0};
  r.view.camera_in_torso = ForwardKinematics(server_bridge::nao_model(0)).camera_pose(JointAngles{});
  testing::SyntheticVision vision(true, 2);
  auto v = vision.see(r, std::nullopt,
                      {{"Us", 4, {1, 1.5}, 0.54}, {"Them", 9, {3, -1}, 0.54}, {"Them", 2, {4, 2}, 0.08}});
  // Our own arm, as the server sends it.
  server_bridge::SeenPlayer self;
  self.team = "Us";
  self.unum = 1;
  self.parts[1] = server_bridge::Polar{0.19, -0.6, -0.4};
  v.players.push_back(self);
  PlayerTracker t;
  t.observe(v, r.view, r.global, 0.385, "Us", 1, 12.0);
  EXPECT_FALSE(t.teammates()[0].known());
  ASSERT_TRUE(t.teammates()[3].known());
  // Head and foot average: the ground point under the player.
  EXPECT_LT((t.teammates()[3].position - Eigen::Vector2d(1, 1.5)).norm(), 0.05);
  EXPECT_TRUE(t.teammates()[3].seen);
  EXPECT_FALSE(t.teammates()[3].fallen);
  EXPECT_LT((t.opponents()[8].position - Eigen::Vector2d(3, -1)).norm(), 0.05);
  EXPECT_TRUE(t.opponents()[1].fallen);
  EXPECT_EQ(t.opponents()[8].last_update_s, 12.0);
}

TEST(PlayerTracker, OwnPartsAreNotATeammateBeforeTheUnumIsKnown) {
  // see_left_L1: our own arms at 0.18-0.19 m, labelled TeamA 1, before GS has told us we are 1.
  server_bridge::SeenPlayer self;
  self.team = "TeamA";
  self.unum = 1;
  self.parts[1] = server_bridge::Polar{0.18, -0.588, -0.403};
  self.parts[2] = server_bridge::Polar{0.19, 0.630, -0.392};
  server_bridge::VisionPercept v;
  v.players.push_back(self);
  PlayerTracker t;
  t.observe(v, ViewGeometry{}, Pose2{}, 0.385, "TeamA", 0, 0);
  EXPECT_FALSE(t.teammates()[0].known());
}

TEST(PlayerTracker, MessagesUpdateTeammatesUnlessOlder) {
  PlayerTracker t;
  TeamMessage m;
  m.unum = 5;
  m.time_s = 3.0;
  m.pose = {{-7, 2}, 0};
  t.hear(m);
  EXPECT_EQ(t.teammates()[4].position, Eigen::Vector2d(-7, 2));
  EXPECT_FALSE(t.teammates()[4].seen);
  m.time_s = 2.0;
  m.pose.position = {0, 0};
  t.hear(m);
  EXPECT_EQ(t.teammates()[4].position, Eigen::Vector2d(-7, 2));
}

}  // namespace
}  // namespace ssl::agent
