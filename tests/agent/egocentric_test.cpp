#include "agent/vision/egocentric.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "agent/imu/orientation_filter.hpp"
#include "agent/kinematics/forward_kinematics.hpp"
#include "golden.hpp"

namespace ssl::agent {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(Egocentric, PolarAxesFollowTheSheet) {
  // Straight ahead is +y in the camera frame; positive horizontal angles are to the left (-x),
  // positive vertical angles up (protocol.md 5.1).
  const auto ahead = polar_to_camera({2, 0, 0});
  EXPECT_NEAR((ahead - Eigen::Vector3d(0, 2, 0)).norm(), 0, 1e-12);
  const auto left = polar_to_camera({1, 90 * kDeg, 0});
  EXPECT_NEAR((left - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  const auto up = polar_to_camera({1, 0, 90 * kDeg});
  EXPECT_NEAR((up - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-12);
  const server_bridge::Polar p{3.5, -40 * kDeg, 12 * kDeg};
  const auto back = camera_to_polar(polar_to_camera(p));
  EXPECT_NEAR(back.distance_m, p.distance_m, 1e-12);
  EXPECT_NEAR(back.horizontal_rad, p.horizontal_rad, 1e-12);
  EXPECT_NEAR(back.vertical_rad, p.vertical_rad, 1e-12);
}

TEST(Egocentric, HeadYawAndTiltAreUndone) {
  const ForwardKinematics fk(server_bridge::nao_model(0));
  JointAngles q{};
  q[server_bridge::index_of(server_bridge::JointId::kNeckYaw)] = 90 * kDeg;
  TorsoTilt tilt;
  tilt.up = Eigen::Vector3d(0, -std::sin(20 * kDeg), std::cos(20 * kDeg));  // leaning forward 20 deg
  const ViewGeometry view{fk.camera_pose(q), tilt.level_rotation()};
  const Eigen::Vector3d point(3, 1, -0.3);  // forward 3, left 1, below the torso
  const auto seen = view.polar(point);
  EXPECT_NEAR((view.egocentric(seen) - point).norm(), 0, 1e-12);
  // Upright, with the head turned left, a point to the robot's left at head height is straight
  // ahead of the camera.
  const ViewGeometry upright{fk.camera_pose(q), Eigen::Matrix3d::Identity()};
  const auto left = upright.polar({0, 2, 0.155});
  EXPECT_NEAR(left.vertical_rad, 0, 1e-9);
  EXPECT_NEAR(left.horizontal_rad, 0, 1e-9);
}

TEST(Egocentric, GoldenBallIsWhereTheGroundTruthSaysItIs) {
  // see_groundtruth_mypos_myorien_ballpos: head at (-5, 0, 0.54) facing +x, ball at (0, 0, 0.04).
  const auto p = testing::golden_percept("see_groundtruth_mypos_myorien_ballpos");
  const ForwardKinematics fk(server_bridge::nao_model(0));
  const JointAngles q = joint_angles_from(p.joint_angle_rad, JointAngles{});
  const ViewGeometry view{fk.camera_pose(q), Eigen::Matrix3d::Identity()};
  const Eigen::Vector3d ball = view.egocentric(*p.vision->ball);
  const Eigen::Vector3d truth = *p.vision->ball_position_m - *p.vision->my_position_m;
  // Egocentric is torso-centred; the head is 0.155 above the torso centre.
  EXPECT_NEAR(ball.x(), truth.x(), 0.02);
  EXPECT_NEAR(ball.y(), truth.y(), 0.02);
  EXPECT_NEAR(ball.z() - 0.155, truth.z(), 0.02);
}

}  // namespace
}  // namespace ssl::agent
