#include "server_bridge/standin/rules/beam_rule.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssl::standin {
namespace {

using server_bridge::PlayMode;
using server_bridge::Side;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(BeamRule, RefusedOutsideTheBeamModes) {
  std::mt19937_64 rng(1);
  for (const PlayMode m : {PlayMode::kPlayOn, PlayMode::kKickOffLeft, PlayMode::kKickInRight, PlayMode::kGameOver}) {
    EXPECT_FALSE(beam_placement({-5, 0, 0}, Side::kLeft, m, {}, rng));
  }
  for (const PlayMode m : {PlayMode::kBeforeKickOff, PlayMode::kGoalLeft, PlayMode::kGoalRight}) {
    EXPECT_TRUE(beam_placement({-5, 0, 0}, Side::kLeft, m, {}, rng));
  }
  EXPECT_FALSE(beam_placement({-5, 0, 0}, Side::kUnknown, PlayMode::kBeforeKickOff, {}, rng));
  EXPECT_FALSE(beam_placement({std::nan(""), 0, 0}, Side::kLeft, PlayMode::kBeforeKickOff, {}, rng));
}

TEST(BeamRule, ExactWithoutNoiseMirroredAndTurnedForEachTeam) {
  std::mt19937_64 rng(1);
  RuleParams p;
  p.beam_noise_xy = 0;
  p.beam_noise_angle_deg = 0;
  const auto left = beam_placement({-2, 1, 30}, Side::kLeft, PlayMode::kBeforeKickOff, p, rng);
  ASSERT_TRUE(left);
  EXPECT_TRUE(left->torso_m.isApprox(Eigen::Vector3d(-2, 1, 0.4)));
  EXPECT_NEAR(left->yaw_rad, (30 - 90) * kDeg, 1e-12);
  const auto right = beam_placement({-2, 1, 30}, Side::kRight, PlayMode::kBeforeKickOff, p, rng);
  ASSERT_TRUE(right);
  EXPECT_TRUE(right->torso_m.isApprox(Eigen::Vector3d(2, -1, 0.4)));
  EXPECT_NEAR(right->yaw_rad, (30 + 90) * kDeg, 1e-12);
}

TEST(BeamRule, ClampedToTheOwnHalf) {
  std::mt19937_64 rng(1);
  RuleParams p;
  p.beam_noise_xy = 0;
  const auto b = beam_placement({3, -14, 0}, Side::kLeft, PlayMode::kBeforeKickOff, p, rng);
  EXPECT_TRUE(b->torso_m.isApprox(Eigen::Vector3d(0, -10, 0.4)));
  const auto far = beam_placement({-20, 12, 0}, Side::kRight, PlayMode::kBeforeKickOff, p, rng);
  EXPECT_TRUE(far->torso_m.isApprox(Eigen::Vector3d(15, -10, 0.4)));
}

TEST(BeamRule, NoiseStaysWithinItsBounds) {
  std::mt19937_64 rng(3);
  double max_xy = 0;
  double max_angle = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto b = beam_placement({-5, 1, 0}, Side::kLeft, PlayMode::kBeforeKickOff, {}, rng);
    max_xy = std::max({max_xy, std::abs(b->torso_m.x() + 5), std::abs(b->torso_m.y() - 1)});
    max_angle = std::max(max_angle, std::abs(b->yaw_rad + 90 * kDeg));
  }
  EXPECT_LE(max_xy, 0.05);
  EXPECT_GT(max_xy, 0.045);
  EXPECT_LE(max_angle, 10 * kDeg);
  EXPECT_GT(max_angle, 9 * kDeg);
}

}  // namespace
}  // namespace ssl::standin
