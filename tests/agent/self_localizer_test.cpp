#include "agent/localization/self_localizer.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "agent/field/field_geometry.hpp"
#include "agent/kinematics/forward_kinematics.hpp"
#include "synthetic_vision.hpp"

namespace ssl::agent {
namespace {

using server_bridge::Side;
constexpr double kDeg = std::numbers::pi / 180;

testing::SyntheticRobot robot_at(const Pose2& global) {
  testing::SyntheticRobot r;
  r.global = global;
  r.view.camera_in_torso = ForwardKinematics(server_bridge::nao_model(0)).camera_pose(JointAngles{});
  return r;
}

FieldSightings sightings(testing::SyntheticVision& vision, const testing::SyntheticRobot& r, Side side) {
  FieldSightings s;
  collect_field_sightings(vision.see(r, std::nullopt), r.view, side, s);
  return s;
}

double position_error(const SelfLocalizer& l, const Eigen::Vector2d& truth) {
  return (l.estimate().pose.position - truth).norm();
}
double heading_error(const SelfLocalizer& l, double truth) {
  return std::abs(wrap_angle(l.estimate().pose.heading_rad - truth));
}

TEST(FieldGeometry, LandmarksLinesAndMirroring) {
  EXPECT_EQ(landmark_global(server_bridge::Landmark::kF1L), Eigen::Vector3d(-15, 10, 0));
  EXPECT_EQ(landmark_global(server_bridge::Landmark::kG2R), Eigen::Vector3d(15, -1.05, 0.8));
  EXPECT_EQ(landmark_for(Side::kRight, server_bridge::Landmark::kF1L), Eigen::Vector3d(15, -10, 0));
  EXPECT_NEAR(distance_to_nearest_line({0, 5}), 0, 1e-12);       // halfway line
  EXPECT_NEAR(distance_to_nearest_line({2, 0}), 0, 1e-12);       // centre circle
  EXPECT_NEAR(distance_to_nearest_line({-13.2, 2}), 0, 1e-12);   // penalty box front
  EXPECT_NEAR(distance_to_nearest_line({-7, 5}), 5.0, 1e-12);    // the sideline is nearest
}

TEST(SelfLocalizer, WaitsForLandmarksThenFixes) {
  SelfLocalizer loc;
  EXPECT_FALSE(loc.estimate().valid);
  testing::SyntheticVision vision(false, 3);
  const Pose2 truth{{-4, 2}, 20 * kDeg};
  FieldSightings only_lines = sightings(vision, robot_at(truth), Side::kLeft);
  only_lines.landmarks.clear();
  loc.correct(only_lines);
  EXPECT_FALSE(loc.estimate().valid);
  for (int i = 0; i < 5; ++i) loc.correct(sightings(vision, robot_at(truth), Side::kLeft));
  EXPECT_TRUE(loc.estimate().valid);
  EXPECT_LT(position_error(loc, truth.position), 0.05);
  EXPECT_LT(heading_error(loc, truth.heading_rad), 1 * kDeg);
  EXPECT_GT(loc.estimate().quality, 0.3);
}

// A robot walking a loop with noisy odometry, seeing every third cycle with the sheet's noise.
TEST(SelfLocalizer, TracksAWalkingRobotWithNoisyVisionAndOdometry) {
  SelfLocalizerParams params;
  params.seed = 11;
  SelfLocalizer loc(params);
  testing::SyntheticVision vision(true, 5);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> odo_noise(0, 0.1);
  Pose2 truth{{-8, -3}, 10 * kDeg};
  double max_pos = 0, max_head = 0, sum_pos = 0, sum_head = 0;
  int frames = 0;
  for (int cycle = 0; cycle < 1500; ++cycle) {
    // 0.5 m/s forward, turning at 0.2 rad/s: a circle of 2.5 m radius.
    const Pose2 step{{0.01, 0}, 0.004};
    truth = truth.moved(step);
    const Pose2 measured{{step.position.x() * (1 + odo_noise(rng)), step.position.y() + 0.001 * odo_noise(rng)},
                         step.heading_rad * (1 + odo_noise(rng))};
    loc.predict(measured);
    if (cycle % 3 != 0) continue;
    loc.correct(sightings(vision, robot_at(truth), Side::kLeft));
    if (cycle < 60) continue;
    const double pe = position_error(loc, truth.position), he = heading_error(loc, truth.heading_rad);
    max_pos = std::max(max_pos, pe);
    max_head = std::max(max_head, he);
    sum_pos += pe;
    sum_head += he;
    ++frames;
  }
  std::printf("walking loop: position error mean %.3f max %.3f m, heading error mean %.2f max %.2f deg\n",
              sum_pos / frames, max_pos, sum_head / frames / kDeg, max_head / kDeg);
  EXPECT_LT(sum_pos / frames, 0.08);
  EXPECT_LT(max_pos, 0.25);
  EXPECT_LT(sum_head / frames, 1.5 * kDeg);
  EXPECT_LT(max_head, 5 * kDeg);
  EXPECT_EQ(loc.estimate().resets, 1);  // the first fix only: no false kidnap alarms
}

// Once fixed, the lines alone (every landmark dropped from the sightings) keep the estimate from
// drifting away with the odometry's 10 % error.
TEST(SelfLocalizer, LinesAloneHoldTheEstimateAgainstOdometryDrift) {
  SelfLocalizer loc;
  testing::SyntheticVision vision(true, 17);
  Pose2 truth{{-10, -2}, 0};
  for (int i = 0; i < 5; ++i) loc.correct(sightings(vision, robot_at(truth), Side::kLeft));
  Pose2 dead_reckoning = loc.estimate().pose;
  double max_err = 0;
  for (int cycle = 0; cycle < 600; ++cycle) {
    const Pose2 step{{0.008, 0.002}, 0.001};
    truth = truth.moved(step);
    const Pose2 measured{{step.position.x() * 1.1, step.position.y() * 0.9}, step.heading_rad * 1.1};
    loc.predict(measured);
    dead_reckoning = dead_reckoning.moved(measured);
    if (cycle % 3 != 0) continue;
    FieldSightings s = sightings(vision, robot_at(truth), Side::kLeft);
    s.landmarks.clear();
    loc.correct(s);
    max_err = std::max(max_err, position_error(loc, truth.position));
  }
  const double drift = (dead_reckoning.position - truth.position).norm();
  std::printf("lines only: max position error %.3f m (odometry alone drifted %.3f m)\n", max_err, drift);
  EXPECT_GT(drift, 0.4);
  EXPECT_LT(max_err, 0.2);
  EXPECT_LT(heading_error(loc, truth.heading_rad), 3 * kDeg);
}

// Vision frames at `after` (no odometry tells of the move) until the estimate is within 0.1 m
// of it; 20 when it never is.
int frames_to_recover(SelfLocalizer& loc, testing::SyntheticVision& vision, const Pose2& after) {
  int frames = 0;
  while (position_error(loc, after.position) > 0.1 && frames < 20) {
    loc.correct(sightings(vision, robot_at(after), Side::kLeft));
    ++frames;
  }
  return frames;
}

TEST(SelfLocalizer, RecoversFromAKidnap) {
  SelfLocalizer loc;
  testing::SyntheticVision vision(true, 9);
  const Pose2 before{{-6, 4}, 0};
  for (int i = 0; i < 10; ++i) loc.correct(sightings(vision, robot_at(before), Side::kLeft));
  ASSERT_LT(position_error(loc, before.position), 0.1);
  // The referee repositions the robot 3 m away and turns it; no odometry tells of it.
  const Pose2 after{{-3, 1}, 35 * kDeg};
  const int frames = frames_to_recover(loc, vision, after);
  std::printf("kidnap: recovered after %d vision frames\n", frames);
  EXPECT_LE(frames, 3);
  EXPECT_LT(heading_error(loc, after.heading_rad), 2 * kDeg);
  EXPECT_EQ(loc.estimate().resets, 2);
}

// A kidnap to the point-mirrored pose (a robot turned round at (3, 0) put back at (-3, 0)
// facing the other goal, as a beam or the referee can): every line fits as well as before, and
// only the landmarks, whose names tell the halves apart, say that the robot has moved. Judged
// by all sightings together, the lines' good fit hid the landmarks' misfit and the estimate
// stayed on the wrong half.
TEST(SelfLocalizer, RecoversFromAKidnapToTheMirroredPose) {
  SelfLocalizer loc;
  testing::SyntheticVision vision(true, 21);
  const Pose2 before{{3, 0.1}, std::numbers::pi - 0.05};
  for (int i = 0; i < 10; ++i) loc.correct(sightings(vision, robot_at(before), Side::kLeft));
  ASSERT_LT(position_error(loc, before.position), 0.1);
  const Pose2 after{{-3, -0.1}, -0.05};
  const FieldSightings first = sightings(vision, robot_at(after), Side::kLeft);
  ASSERT_GE(first.landmarks.size(), 2u) << "the far goal and its flags are in view";
  ASSERT_GE(first.line_points.size(), 2 * first.landmarks.size()) << "more line points than landmarks";
  const int frames = frames_to_recover(loc, vision, after);
  std::printf("mirrored kidnap: recovered after %d vision frames\n", frames);
  EXPECT_LE(frames, 3);
  EXPECT_LT(heading_error(loc, after.heading_rad), 2 * kDeg);
}

TEST(SelfLocalizer, RightTeamLocalizesInItsMirroredFrame) {
  // A right-team robot at global (2, 0) facing -x is at (-2, 0) facing +x in its own frame.
  SelfLocalizer loc;
  testing::SyntheticVision vision(true, 13);
  const auto r = robot_at({{2, 0}, std::numbers::pi});
  for (int i = 0; i < 5; ++i) loc.correct(sightings(vision, r, Side::kRight));
  EXPECT_LT(position_error(loc, {-2, 0}), 0.08);
  EXPECT_LT(heading_error(loc, 0), 1 * kDeg);
}

TEST(SelfLocalizer, ResetToAKnownPlacement) {
  SelfLocalizer loc;
  loc.reset_to({{-1, -1}, 0.5}, 0.01, 0.01);
  EXPECT_TRUE(loc.estimate().valid);
  EXPECT_LT(position_error(loc, {-1, -1}), 0.01);
  EXPECT_LT(loc.estimate().position_sigma_m.maxCoeff(), 0.02);
  loc.predict({{1, 0}, 0});
  EXPECT_NEAR(loc.estimate().pose.position.x(), -1 + std::cos(0.5), 0.03);
}

}  // namespace
}  // namespace ssl::agent
