#include "server_bridge/standin/sense/vision_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../golden.hpp"
#include "server_bridge/percept/percept_decoder.hpp"
#include "server_bridge/standin/sense/field_markings.hpp"

namespace ssl::standin {
namespace {

using server_bridge::Landmark;
using server_bridge::Side;

constexpr double kDeg = std::numbers::pi / 180.0;

// A camera at `position` whose forward (+y) axis points along `heading` (0 = +x), upright.
Camera camera_at(const Eigen::Vector3d& position, double heading_rad, Side side = Side::kLeft) {
  Camera c;
  c.pose = Eigen::Translation3d(position) * Eigen::AngleAxisd(heading_rad - std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  c.side = side;
  return c;
}

VisionOptions noise_free() {
  VisionOptions o;
  o.noise.enabled = false;
  return o;
}

const std::optional<server_bridge::Polar>& landmark(const VisionSense& v, Landmark l) {
  return v.landmarks[static_cast<std::size_t>(l)];
}

TEST(VisionSensor, FlagStraightAheadAtTenMetres) {
  std::mt19937_64 rng(1);
  const auto v = sense_vision(camera_at({5, 10, 0}, 0), {}, noise_free(), rng);
  const auto& f = landmark(v, Landmark::kF1R);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->distance_m, 10.0, 1e-12);
  EXPECT_NEAR(f->horizontal_rad, 0.0, 1e-12);
  EXPECT_NEAR(f->vertical_rad, 0.0, 1e-12);
  EXPECT_FALSE(landmark(v, Landmark::kF1L)) << "behind the camera";
  EXPECT_FALSE(landmark(v, Landmark::kF2L));
}

TEST(VisionSensor, HorizontalConeEndsAtSixtyDegrees) {
  std::mt19937_64 rng(1);
  // Turning the camera 59 degrees to the right puts the flag 59 degrees to the left.
  const auto in = sense_vision(camera_at({5, 10, 0}, -59 * kDeg), {}, noise_free(), rng);
  ASSERT_TRUE(landmark(in, Landmark::kF1R));
  EXPECT_NEAR(landmark(in, Landmark::kF1R)->horizontal_rad, 59 * kDeg, 1e-12);
  const auto out = sense_vision(camera_at({5, 10, 0}, -61 * kDeg), {}, noise_free(), rng);
  EXPECT_FALSE(landmark(out, Landmark::kF1R));
  const auto right = sense_vision(camera_at({5, 10, 0}, 59 * kDeg), {}, noise_free(), rng);
  ASSERT_TRUE(landmark(right, Landmark::kF1R));
  EXPECT_NEAR(landmark(right, Landmark::kF1R)->horizontal_rad, -59 * kDeg, 1e-12);
}

TEST(VisionSensor, VerticalConeEndsAtSixtyDegrees) {
  std::mt19937_64 rng(1);
  VisionWorld world;
  world.ball_m = {1, 0, std::tan(59 * kDeg)};
  auto v = sense_vision(camera_at({0, 0, 0}, 0), world, noise_free(), rng);
  ASSERT_TRUE(v.ball);
  EXPECT_NEAR(v.ball->vertical_rad, 59 * kDeg, 1e-12);
  world.ball_m = {1, 0, std::tan(61 * kDeg)};
  v = sense_vision(camera_at({0, 0, 0}, 0), world, noise_free(), rng);
  EXPECT_FALSE(v.ball);
  world.ball_m = {1, 0, -std::tan(61 * kDeg)};
  v = sense_vision(camera_at({0, 0, 0}, 0), world, noise_free(), rng);
  EXPECT_FALSE(v.ball);
}

TEST(VisionSensor, DropsObjectsNearerThanTenCentimetres) {
  std::mt19937_64 rng(1);
  VisionWorld world;
  world.ball_m = {0.09, 0, 0};
  EXPECT_FALSE(sense_vision(camera_at({0, 0, 0}, 0), world, noise_free(), rng).ball);
  world.ball_m = {0.11, 0, 0};
  EXPECT_TRUE(sense_vision(camera_at({0, 0, 0}, 0), world, noise_free(), rng).ball);
}

TEST(VisionSensor, LineCrossingTheViewEdgeIsClippedToIt) {
  std::mt19937_64 rng(1);
  // The halfway line seen from (-5, 0) spans +-63.4 degrees: both ends are cut at +-60.
  const auto v = sense_vision(camera_at({-5, 0, 0.54}, 0), {}, noise_free(), rng);
  ASSERT_FALSE(v.lines.empty());
  const auto& halfway = v.lines.front();
  EXPECT_NEAR(halfway.a.horizontal_rad, 60 * kDeg, 1e-9);
  EXPECT_NEAR(halfway.b.horizontal_rad, -60 * kDeg, 1e-9);
  const double y = 5 * std::tan(60 * kDeg);
  EXPECT_NEAR(halfway.a.distance_m, std::sqrt(25 + y * y + 0.54 * 0.54), 1e-9);
}

TEST(VisionSensor, SegmentWithBothEndsInViewIsKeptWhole) {
  const ViewCone cone;
  const Eigen::Vector3d a(-1, 5, -0.5);
  const Eigen::Vector3d b(1, 5, -0.5);
  const auto c = clip_segment_to_view(a, b, cone);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->first.isApprox(a));
  EXPECT_TRUE(c->second.isApprox(b));
  EXPECT_FALSE(clip_segment_to_view({-1, -5, 0}, {1, -5, 0}, cone)) << "behind";
  EXPECT_FALSE(clip_segment_to_view({-20, 1, 0}, {-10, 1, 0}, cone)) << "beside";
  // From behind to ahead: cut at the near plane.
  const auto through = clip_segment_to_view({0, -5, -0.1}, {0, 5, -0.1}, cone);
  ASSERT_TRUE(through);
  EXPECT_NEAR(through->first.y(), cone.near_plane_m, 1e-12);
}

TEST(VisionSensor, GroundTruthIsMirroredForTheRightTeamButNamesAreNot) {
  std::mt19937_64 rng(1);
  VisionOptions o = noise_free();
  o.sense_my_position = o.sense_my_orientation = o.sense_ball_position = true;
  VisionWorld world;
  world.ball_m = {1, 2, 0.042};
  const auto v = sense_vision(camera_at({5, 1, 0.54}, std::numbers::pi, Side::kRight), world, o, rng);
  ASSERT_TRUE(v.my_position_m);
  EXPECT_TRUE(v.my_position_m->isApprox(Eigen::Vector3d(-5, -1, 0.54)));
  ASSERT_TRUE(v.my_orientation_rad);
  EXPECT_NEAR(*v.my_orientation_rad, 0.0, 1e-12) << "facing the opponent goal";
  ASSERT_TRUE(v.ball_position_m);
  EXPECT_TRUE(v.ball_position_m->isApprox(Eigen::Vector3d(-1, -2, 0.042)));
  // Facing -x, the robot sees the left goal under its global names; G1L (y +1.05) is on its right.
  ASSERT_TRUE(landmark(v, Landmark::kG1L));
  ASSERT_TRUE(landmark(v, Landmark::kG2L));
  EXPECT_LT(landmark(v, Landmark::kG1L)->horizontal_rad, 0);
  EXPECT_GT(landmark(v, Landmark::kG2L)->horizontal_rad, 0);
  EXPECT_FALSE(landmark(v, Landmark::kG1R));

  const auto left = sense_vision(camera_at({-5, -1, 0.54}, 0, Side::kLeft), world, o, rng);
  EXPECT_TRUE(left.my_position_m->isApprox(Eigen::Vector3d(-5, -1, 0.54)));
  EXPECT_TRUE(left.ball_position_m->isApprox(world.ball_m));
}

TEST(VisionSensor, ListsEveryInitialisedRobotItsOwnPartsIncluded) {
  std::mt19937_64 rng(1);
  VisionWorld world;
  VisibleRobot self{"TeamA", 1, {}};
  self.parts_m[1] = Eigen::Vector3d(-4.9, -0.098, 0.38);  // its own right lower arm, below the camera
  VisibleRobot other{"TeamB", 4, {}};
  other.parts_m[0] = Eigen::Vector3d(-1, 0, 0.54);
  other.parts_m[3] = Eigen::Vector3d(-1, 0, -0.5 + 0.54);
  VisibleRobot uninitialised{"", std::nullopt, {}};
  uninitialised.parts_m[0] = Eigen::Vector3d(-2, 0, 0.54);
  VisibleRobot behind{"TeamB", 2, {}};
  behind.parts_m[0] = Eigen::Vector3d(-9, 0, 0.54);
  world.robots = {self, other, uninitialised, behind};
  const auto v = sense_vision(camera_at({-5, 0, 0.54}, 0), world, noise_free(), rng);
  ASSERT_EQ(v.players.size(), 2u);
  EXPECT_EQ(v.players[0].team, "TeamA");
  EXPECT_TRUE(v.players[0].parts[1]);
  EXPECT_EQ(v.players[1].team, "TeamB");
  EXPECT_EQ(v.players[1].unum, 4);
  ASSERT_TRUE(v.players[1].parts[0]);
  EXPECT_NEAR(v.players[1].parts[0]->distance_m, 4.0, 1e-12);
  EXPECT_TRUE(v.players[1].parts[3]);
  EXPECT_FALSE(v.players[1].parts[2]);
}

TEST(VisionSensor, NoiseHasTheServersSpread) {
  std::mt19937_64 rng(42);
  VisionOptions o;
  VisionWorld world;
  world.ball_m = {10, 0, 0};
  const int n = 20000;
  double sd = 0, sd2 = 0, sh = 0, sh2 = 0, sv = 0, sv2 = 0;
  for (int i = 0; i < n; ++i) {
    const auto v = sense_vision(camera_at({0, 0, 0}, 0), world, o, rng);
    ASSERT_TRUE(v.ball);
    const double d = v.ball->distance_m - 10.0;
    sd += d, sd2 += d * d;
    sh += v.ball->horizontal_rad, sh2 += v.ball->horizontal_rad * v.ball->horizontal_rad;
    sv += v.ball->vertical_rad, sv2 += v.ball->vertical_rad * v.ball->vertical_rad;
  }
  auto stddev = [n](double s, double s2) { return std::sqrt(s2 / n - (s / n) * (s / n)); };
  EXPECT_NEAR(sd / n, 0.0, 0.0005);
  EXPECT_NEAR(stddev(sd, sd2), 0.0965 * 10 / 100, 0.0965 * 10 / 100 * 0.05);
  EXPECT_NEAR(sh / n, 0.0, 0.01 * kDeg);
  EXPECT_NEAR(stddev(sh, sh2), 0.1480 * kDeg, 0.1480 * kDeg * 0.05);
  EXPECT_NEAR(sv / n, 0.0, 0.01 * kDeg);
  EXPECT_NEAR(stddev(sv, sv2), 0.1225 * kDeg, 0.1225 * kDeg * 0.05);
}

TEST(VisionSensor, CalibrationOffsetIsConstantBoundedAndInTheCameraFrame) {
  std::mt19937_64 rng(7);
  VisionNoise noise;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d e = draw_calibration_offset(noise, rng);
    EXPECT_LE(e.cwiseAbs().maxCoeff(), 0.005);
  }
  // An offset along the camera's x (right) moves a flag 10 m ahead to the right, whichever way
  // the camera faces.
  VisionOptions o;
  o.noise.distance_sigma = o.noise.horizontal_sigma_rad = o.noise.vertical_sigma_rad = 0;
  Camera c = camera_at({5, 10, 0}, 0);
  c.calibration_offset_m = {0.005, 0, 0};
  auto v = sense_vision(c, {}, o, rng);
  EXPECT_NEAR(landmark(v, Landmark::kF1R)->horizontal_rad, std::atan2(-0.005, 10), 1e-12);
  EXPECT_NEAR(landmark(v, Landmark::kF1R)->distance_m, std::hypot(10.0, 0.005), 1e-12);
  c = camera_at({-5, 10, 0}, std::numbers::pi);
  c.calibration_offset_m = {0.005, 0, 0};
  v = sense_vision(c, {}, o, rng);
  EXPECT_NEAR(landmark(v, Landmark::kF1L)->horizontal_rad, std::atan2(-0.005, 10), 1e-12);
}

TEST(VisionSensor, SameSeedSameObservations) {
  VisionWorld world;
  world.ball_m = {3, 1, 0.042};
  std::mt19937_64 a(5), b(5);
  const auto va = sense_vision(camera_at({-5, 0, 0.54}, 0.2), world, {}, a);
  const auto vb = sense_vision(camera_at({-5, 0, 0.54}, 0.2), world, {}, b);
  ASSERT_TRUE(va.ball && vb.ball);
  EXPECT_EQ(va.ball->distance_m, vb.ball->distance_m);
  ASSERT_EQ(va.lines.size(), vb.lines.size());
  EXPECT_EQ(va.lines[3].a.horizontal_rad, vb.lines[3].a.horizontal_rad);
}

// Standing robots of the see_groundtruth_* captures (ground truth in the files): noise-free
// values agree with the real server's noisy ones within the noise, object by object and line
// end by line end, in the same order.
void expect_matches_golden(const std::string& name, const Eigen::Vector3d& head, const Eigen::Vector3d& ball) {
  SCOPED_TRACE(name);
  server_bridge::PerceptDecoder decoder;
  server_bridge::Percept golden;
  ASSERT_FALSE(decoder.decode(server_bridge::testing::golden(name), golden));
  ASSERT_TRUE(golden.vision);
  const auto& g = *golden.vision;

  std::mt19937_64 rng(1);
  VisionOptions o = noise_free();
  o.sense_my_position = o.sense_my_orientation = o.sense_ball_position = true;
  VisionWorld world;
  world.ball_m = ball;
  const auto v = sense_vision(camera_at(head, 0), world, o, rng);

  auto near = [](const server_bridge::Polar& a, const server_bridge::Polar& b, const std::string& what) {
    EXPECT_NEAR(a.distance_m, b.distance_m, 0.1) << what;
    EXPECT_NEAR(a.horizontal_rad, b.horizontal_rad, 1 * kDeg) << what;
    EXPECT_NEAR(a.vertical_rad, b.vertical_rad, 1 * kDeg) << what;
  };
  for (std::size_t i = 0; i < server_bridge::kLandmarkCount; ++i) {
    ASSERT_EQ(v.landmarks[i].has_value(), g.landmarks[i].has_value()) << server_bridge::kLandmarkNames[i];
    if (g.landmarks[i]) near(*v.landmarks[i], *g.landmarks[i], std::string(server_bridge::kLandmarkNames[i]));
  }
  ASSERT_TRUE(v.ball && g.ball);
  near(*v.ball, *g.ball, "ball");
  ASSERT_EQ(v.lines.size(), g.lines.size());
  for (std::size_t i = 0; i < g.lines.size(); ++i) {
    near(v.lines[i].a, g.lines[i].a, "line " + std::to_string(i) + " begin");
    near(v.lines[i].b, g.lines[i].b, "line " + std::to_string(i) + " end");
  }
  EXPECT_LT((*v.my_position_m - *g.my_position_m).norm(), 0.01);
  EXPECT_NEAR(*v.my_orientation_rad, *g.my_orientation_rad, 1e-9);
  EXPECT_LT((*v.ball_position_m - *g.ball_position_m).norm(), 0.01);
}

TEST(VisionSensor, MatchesTheGoldenSeeOfAStandingRobot) {
  expect_matches_golden("see_groundtruth_mypos_myorien_ballpos", {-5, 0, 0.54}, {0, 0, 0.042});
}

TEST(VisionSensor, MatchesTheGoldenSeeOfARobotNearTheCorner) {
  // The ball is rolling: ballpos says (0.19, 0.00, 0.04) in this message.
  expect_matches_golden("see_groundtruth_far_agent_ball_rolling", {-10, 8, 0.54}, {0.19, 0, 0.042});
}

TEST(FieldMarkings, HasElevenStraightLinesAndATenChordRing) {
  EXPECT_EQ(field_segments().size(), 11 + kCentreCircleChords);
  for (std::size_t k = 11; k < field_segments().size(); ++k) {
    EXPECT_NEAR(field_segments()[k].begin_m.head<2>().norm(), 2.0, 1e-12);
  }
}

}  // namespace
}  // namespace ssl::standin
