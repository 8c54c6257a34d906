#include "agent/localization/landmark_pose.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssl::agent {
namespace {

TEST(LandmarkPose, ExactFromTwoOrMoreLandmarks) {
  const Pose2 truth{{-3.2, 1.7}, 0.6};
  std::vector<LandmarkSighting> seen;
  for (auto [id, f] : {std::pair{server_bridge::Landmark::kF1R, Eigen::Vector2d(15, 10)},
                       {server_bridge::Landmark::kG1R, Eigen::Vector2d(15, 1.05)},
                       {server_bridge::Landmark::kG2R, Eigen::Vector2d(15, -1.05)}}) {
    seen.push_back({id, f, truth.to_relative(f)});
    if (seen.size() < 2) {
      EXPECT_FALSE(pose_from_landmarks(seen));
      continue;
    }
    const auto pose = pose_from_landmarks(seen);
    ASSERT_TRUE(pose);
    EXPECT_NEAR((pose->position - truth.position).norm(), 0, 1e-9);
    EXPECT_NEAR(wrap_angle(pose->heading_rad - truth.heading_rad), 0, 1e-9);
  }
}

TEST(Pose2, RelativeAndBack) {
  const Pose2 p{{1, 2}, std::numbers::pi / 2};
  EXPECT_NEAR((p.to_relative({1, 3}) - Eigen::Vector2d(1, 0)).norm(), 0, 1e-12);  // straight ahead
  EXPECT_NEAR((p.to_field({0, 1}) - Eigen::Vector2d(0, 2)).norm(), 0, 1e-12);     // to the left
  const Pose2 m = p.moved({{1, 0}, 0.5});
  EXPECT_NEAR((m.position - Eigen::Vector2d(1, 3)).norm(), 0, 1e-12);
  const Pose2 back = m.moved(m.inverse());
  EXPECT_NEAR(back.position.norm(), 0, 1e-12);
  EXPECT_NEAR(back.heading_rad, 0, 1e-12);
  EXPECT_NEAR((p.inverse().position - Eigen::Vector2d(-2, 1)).norm(), 0, 1e-12);  // the origin from p
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * std::numbers::pi), std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace ssl::agent
