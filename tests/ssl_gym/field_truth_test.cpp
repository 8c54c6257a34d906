#include "ssl_gym/match/field_truth.hpp"

#include <gtest/gtest.h>

#include <array>

namespace ssl::gym {
namespace {

using server_bridge::Side;

server_bridge::RobotTruth robot(Side side, int unum, double x, double y) {
  server_bridge::RobotTruth r;
  r.side = side;
  r.unum = unum;
  r.torso_m = {x, y, 0.35};
  return r;
}

TEST(FieldTruth, FindsRobotsByTeamAndNumberWhateverTheSceneOrder) {
  server_bridge::GroundTruth g;
  g.ball_m = Eigen::Vector3d(1, 2, 0.04);
  g.robots = {robot(Side::kRight, 1, 5, 5), robot(Side::kLeft, 2, -1, -2), robot(Side::kLeft, 1, 3, 4)};
  const std::array<RobotKey, 3> keys{{{Side::kLeft, 1}, {Side::kLeft, 2}, {Side::kRight, 1}}};
  const FieldTruth t = field_truth(g, keys);
  ASSERT_TRUE(t.complete());
  EXPECT_EQ(*t.robots[0], Eigen::Vector2d(3, 4));
  EXPECT_EQ(*t.robots[1], Eigen::Vector2d(-1, -2));
  EXPECT_EQ(*t.robots[2], Eigen::Vector2d(5, 5));
  const std::array<RobotKey, 1> missing{{{Side::kLeft, 3}}};
  EXPECT_FALSE(field_truth(g, missing).complete());
}

// envs.md 3.6: positions / 10, x clipped to ±1.5 and y to ±1; learners, ball, then opponents.
TEST(FieldTruth, CentralFeaturesAreScaledClippedAndInTheOriginalsOrder) {
  FieldTruth t;
  t.ball = Eigen::Vector2d(0, -8.7);
  t.robots = {Eigen::Vector2d(0, -9), Eigen::Vector2d(-20, 12), Eigen::Vector2d(9, 9), Eigen::Vector2d(1, 2)};
  std::array<float, 10> out{};
  central_features(t, 3, out);
  const std::array<float, 10> expected{0.0F, -0.9F, -1.5F, 1.0F, 0.9F, 0.9F, 0.0F, -0.87F, 0.1F, 0.2F};
  for (std::size_t k = 0; k < out.size(); ++k) EXPECT_NEAR(out[k], expected[k], 1e-6) << k;
}

TEST(FieldTruth, BallOutOfTheFieldLines) {
  EXPECT_FALSE(ball_out_of_field({14.9, -9.9}));
  EXPECT_TRUE(ball_out_of_field({15.1, 0}));
  EXPECT_TRUE(ball_out_of_field({0, -10.2}));
}

}  // namespace
}  // namespace ssl::gym
