#include "agent/imu/orientation_filter.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "agent/imu/fall_state.hpp"
#include "golden.hpp"
#include "trace_csv.hpp"

namespace ssl::agent {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(OrientationFilter, UprightAndStillReadsZeroTilt) {
  OrientationFilter f;
  const Eigen::Vector3d acc(0, 0, 9.81), gyro(0, 0, 0);
  for (int i = 0; i < 10; ++i) f.update(&gyro, &acc, 0.02);
  EXPECT_NEAR(f.tilt().tilt_rad(), 0, 1e-9);
  EXPECT_EQ(classify_fall(f.tilt()), FallState::kUpright);
}

TEST(OrientationFilter, GyroIntegrationFollowsAPitch) {
  OrientationFilter f;
  const Eigen::Vector3d acc(0, 0, 9.81);
  f.update(nullptr, &acc, 0.02);
  // Pitch forward at 45 deg/s about +x (negative: +y goes down) for 1 s with ACC missing.
  const Eigen::Vector3d gyro(-45 * kDeg, 0, 0);
  for (int i = 0; i < 50; ++i) f.update(&gyro, nullptr, 0.02);
  EXPECT_NEAR(f.tilt().pitch_rad(), 45 * kDeg, 1e-6);
  EXPECT_NEAR(f.tilt().roll_rad(), 0, 1e-9);
  EXPECT_EQ(classify_fall(f.tilt()), FallState::kFallenFront);
}

TEST(OrientationFilter, AccelerometerPullsDriftBackAndIgnoresSpikes) {
  OrientationFilter f;
  const Eigen::Vector3d still(0, 0, 9.81);
  for (int i = 0; i < 10; ++i) f.update(nullptr, &still, 0.02);
  // A gyro bias of 2 deg/s would tilt the estimate by 20 deg in 10 s without the ACC.
  const Eigen::Vector3d biased(2 * kDeg, 0, 0);
  for (int i = 0; i < 500; ++i) f.update(&biased, &still, 0.02);
  EXPECT_LT(f.tilt().tilt_rad(), 1 * kDeg);
  // A beam spike (protocol.md 5: 46.37 m/s^2) is not gravity and is not believed.
  const Eigen::Vector3d spike(0, 30, 35);
  f.update(nullptr, &spike, 0.02);
  EXPECT_LT(f.tilt().tilt_rad(), 1 * kDeg);
}

TEST(OrientationFilter, VerticalRateIsTheGyroAboutWorldUp) {
  OrientationFilter f;
  const Eigen::Vector3d acc(0, 0, 9.81), gyro(0.3, 0.1, 1.0);
  f.update(&gyro, &acc, 0.02);
  EXPECT_NEAR(f.vertical_rate_rad_s(), gyro.dot(f.tilt().up), 1e-12);
}

TEST(FallState, GoldenFallenRobotLiesOnItsFront) {
  // fallen_robot_L1: ACC (0, -7.73, 8.26), the torso about 43 deg from vertical, face down.
  const auto p = testing::golden_percept("fallen_robot_L1");
  OrientationFilter f;
  f.update(&*p.gyro_rad_s, &*p.accel_m_s2, 0.02);
  EXPECT_NEAR(f.tilt().tilt_rad(), std::atan2(7.73, 8.26), 0.01);
  EXPECT_GT(f.tilt().pitch_rad(), 0);
  EXPECT_EQ(classify_fall(f.tilt()), FallState::kFallenFront);
  const auto standing = testing::golden_percept("stand_both_feet_frp_R1");
  OrientationFilter g;
  g.update(&*standing.gyro_rad_s, &*standing.accel_m_s2, 0.02);
  EXPECT_EQ(classify_fall(g.tilt()), FallState::kUpright);
}

TEST(FallState, SidesAndBack) {
  auto state = [](Eigen::Vector3d up) {
    TorsoTilt t;
    t.up = up.normalized();
    return classify_fall(t);
  };
  EXPECT_EQ(state({0, 1, 0.1}), FallState::kFallenBack);    // +y (front) faces the sky
  EXPECT_EQ(state({-1, 0, 0.2}), FallState::kFallenRight);  // right side (+x) on the ground
  EXPECT_EQ(state({1, 0, 0.2}), FallState::kFallenLeft);
  EXPECT_EQ(state({0, -0.3, 1}), FallState::kTilted);
  EXPECT_EQ(state({0, -0.53, -0.85}), FallState::kFallenFront);  // jack-knifed, 148 deg
  EXPECT_EQ(fall_state_name(FallState::kFallenBack), "fallen_back");
}

// The real forward fall (traces/fall_forward): upright until the hips are driven, lying on the
// front at the end, with the tilt the final ACC (0, -5.22, -8.31) gives, about 148 deg.
TEST(FallState, RealForwardFallTrace) {
  testing::TraceCsv trace("fall_forward.percepts.csv");
  OrientationFilter f;
  bool fallen_seen = false;
  std::size_t first_fallen = 0;
  for (std::size_t r = 0; r < trace.rows(); ++r) {
    const auto gx = trace.get(r, "gyr_x");
    const auto ax = trace.get(r, "acc_x");
    if (!gx || !ax) continue;
    const Eigen::Vector3d gyro = Eigen::Vector3d(*gx, *trace.get(r, "gyr_y"), *trace.get(r, "gyr_z")) * kDeg;
    const Eigen::Vector3d acc(*ax, *trace.get(r, "acc_y"), *trace.get(r, "acc_z"));
    f.update(&gyro, &acc, 0.02);
    const std::string phase = trace.text(r, "phase");
    if (phase == "settle" && r > 30) {
      EXPECT_EQ(classify_fall(f.tilt()), FallState::kUpright) << r;
    }
    if (!fallen_seen && classify_fall(f.tilt()) == FallState::kFallenFront) {
      fallen_seen = true;
      first_fallen = r;
    }
  }
  ASSERT_TRUE(fallen_seen);
  // Head z is 0.31 m at +15 cycles and 0.22 at +21 (fixtures README): lying is known early.
  std::size_t fall_start = 0;
  for (std::size_t r = 0; r < trace.rows(); ++r) {
    if (trace.text(r, "phase") != "settle" && r > 20 && fall_start == 0) fall_start = r;
  }
  EXPECT_LT(first_fallen - fall_start, 25u);
  EXPECT_EQ(classify_fall(f.tilt()), FallState::kFallenFront);
  EXPECT_NEAR(f.tilt().tilt_rad(), std::atan2(5.22, -8.31), 3 * kDeg);
}

}  // namespace
}  // namespace ssl::agent
