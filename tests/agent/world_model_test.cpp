#include "agent/world/world_model.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "golden.hpp"
#include "synthetic_vision.hpp"

namespace ssl::agent {
namespace {

using server_bridge::Side;
constexpr double kDeg = std::numbers::pi / 180;

double heading_error(double a, double b) { return std::abs(wrap_angle(a - b)); }

// Beam noise is up to 5 cm and 10 deg (protocol.md 6.3), so "about (-2, 0) facing +x" allows that.
TEST(WorldModelGolden, LeftPlayerL1) {
  WorldModel wm(server_bridge::nao_model(0), "TeamA");
  wm.update(testing::golden_percept("agent_gs_unum_team_left"));
  const WorldState& w = wm.update(testing::golden_percept("see_left_L1_flags_goals_ball_lines_players"));
  EXPECT_EQ(w.game.side, Side::kLeft);
  EXPECT_EQ(w.game.unum, 1);
  ASSERT_TRUE(w.self.localized);
  std::printf("L1: pose (%.3f, %.3f) heading %.2f deg, quality %.2f\n", w.self.pose.position.x(),
              w.self.pose.position.y(), w.self.pose.heading_rad / kDeg, w.self.localization_quality);
  EXPECT_LT((w.self.pose.position - Eigen::Vector2d(-2, 0)).norm(), 0.2);
  EXPECT_LT(heading_error(w.self.pose.heading_rad, 0), 11 * kDeg);
  EXPECT_EQ(w.self.fall, FallState::kUpright);
  EXPECT_NEAR(w.self.torso_height_m, 0.385, 1e-9);
  // The ball is held at the centre in BeforeKickOff (protocol.md 9); the opponent R1 at (2, 0).
  ASSERT_TRUE(w.ball.known);
  EXPECT_LT(w.ball.position.norm(), 0.15);
  ASSERT_TRUE(w.opponents[0].known());
  EXPECT_LT((w.opponents[0].position - Eigen::Vector2d(2, 0)).norm(), 0.25);
  // Our own arms are in the See but not a teammate; our slot holds ourselves.
  EXPECT_EQ(w.teammates[0].position, w.self.pose.position);
}

TEST(WorldModelGolden, RightPlayerR1SeesGlobalNamesAndMirrors) {
  WorldModel wm(server_bridge::nao_model(0), "TeamB");
  wm.update(testing::golden_percept("agent_gs_unum_team_right"));
  const WorldState& w = wm.update(testing::golden_percept("see_right_R1_flags_not_mirrored"));
  EXPECT_EQ(w.game.side, Side::kRight);
  ASSERT_TRUE(w.self.localized);
  std::printf("R1: pose (%.3f, %.3f) heading %.2f deg in its own frame\n", w.self.pose.position.x(),
              w.self.pose.position.y(), w.self.pose.heading_rad / kDeg);
  // Global (2, 0) facing -x is (-2, 0) facing +x in the right team's frame.
  EXPECT_LT((w.self.pose.position - Eigen::Vector2d(-2, 0)).norm(), 0.2);
  EXPECT_LT(heading_error(w.self.pose.heading_rad, 0), 11 * kDeg);
  EXPECT_LT(w.ball.position.norm(), 0.15);
  // TeamA 1 stands at global (-2, 0): (2, 0) for the right team; TeamA 2 at about (-4, 1.5).
  ASSERT_TRUE(w.opponents[0].known());
  EXPECT_LT((w.opponents[0].position - Eigen::Vector2d(2, 0)).norm(), 0.25);
  ASSERT_TRUE(w.opponents[1].known());
  EXPECT_LT((w.opponents[1].position - Eigen::Vector2d(4, -1.5)).norm(), 0.3);
  EXPECT_FALSE(w.teammates[1].known());
}

TEST(WorldModelGolden, GroundTruthMessageAgreesWithTheEstimate) {
  // Ground truth (used here only): head at (-5, 0, 0.54), myorien 0, ball at (0, 0, 0.04).
  const auto p = testing::golden_percept("see_groundtruth_mypos_myorien_ballpos");
  WorldModel wm(server_bridge::nao_model(0), "TeamA");
  const WorldState& w = wm.update(p);
  ASSERT_TRUE(w.self.localized);
  const Eigen::Vector2d truth = p.vision->my_position_m->head<2>();
  std::printf("ground truth: position error %.3f m, heading error %.2f deg, ball error %.3f m\n",
              (w.self.pose.position - truth).norm(), heading_error(w.self.pose.heading_rad, *p.vision->my_orientation_rad) / kDeg,
              (w.ball.position - p.vision->ball_position_m->head<2>()).norm());
  EXPECT_LT((w.self.pose.position - truth).norm(), 0.08);
  EXPECT_LT(heading_error(w.self.pose.heading_rad, *p.vision->my_orientation_rad), 1 * kDeg);
  EXPECT_LT((w.ball.position - p.vision->ball_position_m->head<2>()).norm(), 0.1);
  EXPECT_NEAR(w.game.game_time_s, 0.88, 1e-9);
}

TEST(WorldModelGolden, FarAgentAndRollingBallAgreeWithTheGroundTruth) {
  // Head at (-10, 8), facing +x, 13 m from a ball rolling at about 1.3 m/s (ball_roll trace).
  const auto p = testing::golden_percept("see_groundtruth_far_agent_ball_rolling");
  WorldModel wm(server_bridge::nao_model(0), "TeamA");
  const WorldState& w = wm.update(p);
  ASSERT_TRUE(w.self.localized);
  const double pos_err = (w.self.pose.position - p.vision->my_position_m->head<2>()).norm();
  const double ball_err = (w.ball.position - p.vision->ball_position_m->head<2>()).norm();
  std::printf("far agent: position error %.3f m, heading error %.2f deg, ball error %.3f m at 13 m\n", pos_err,
              heading_error(w.self.pose.heading_rad, *p.vision->my_orientation_rad) / kDeg, ball_err);
  EXPECT_LT(pos_err, 0.15);
  EXPECT_LT(heading_error(w.self.pose.heading_rad, *p.vision->my_orientation_rad), 1 * kDeg);
  EXPECT_LT(ball_err, 0.3);
}

TEST(WorldModelGolden, SecondLeftPlayerSeesItsTeammate) {
  WorldModel wm(server_bridge::nao_model(0), "TeamA");
  auto gs = testing::golden_percept("agent_gs_unum_team_left");
  gs.game_state->unum = 2;
  wm.update(gs);
  const WorldState& w = wm.update(testing::golden_percept("see_left_L2_teammate_and_opponent"));
  EXPECT_LT((w.self.pose.position - Eigen::Vector2d(-4, 1.5)).norm(), 0.25);
  ASSERT_TRUE(w.teammates[0].known());
  EXPECT_LT((w.teammates[0].position - Eigen::Vector2d(-2, 0)).norm(), 0.3);
}

TEST(WorldModelGolden, FallenRobotAndTeammateMessages) {
  WorldModel wm(server_bridge::nao_model(0), "TeamA");
  EXPECT_EQ(wm.update(testing::golden_percept("fallen_robot_L1")).self.fall, FallState::kFallenFront);
  // Plain-text says (not our format) and opponents' messages are not decoded.
  const WorldState& w = wm.update(testing::golden_percept("hear_teammate_L2"));
  EXPECT_TRUE(w.heard_this_cycle.empty());
  EXPECT_TRUE(wm.update(testing::golden_percept("hear_from_opponent_L1")).heard_this_cycle.empty());
}

// Every cycle of a synthetic match as the server would send it.
class SyntheticAgent {
 public:
  SyntheticAgent(Side side, const std::string& team, int unum) : side_(side), vision_(true, 21) {
    gs_.unum = unum;
    gs_.side = side;
    gs_.play_mode = server_bridge::PlayMode::kPlayOn;
    team_ = team;
  }
  // Head angles and a forward lean of the torso (the synthetic robot stays balanced on it).
  double head_yaw_rad = 0;
  double head_pitch_rad = 0;
  double torso_pitch_rad = 0;

  server_bridge::Percept cycle(const Pose2& global, const std::optional<Eigen::Vector3d>& ball,
                               const std::vector<testing::SyntheticPlayer>& players = {}) {
    server_bridge::Percept p;
    p.time_s = 10 + 0.02 * n_;
    server_bridge::GameStatePercept gs = gs_;
    gs.game_time_s = 0.02 * n_;
    if (n_ > 0) {
      gs.unum.reset();
      gs.side = Side::kUnknown;
    }
    p.game_state = gs;
    p.gyro_rad_s = Eigen::Vector3d(0, 0, wrap_angle(global.heading_rad - last_heading_) / 0.02);
    last_heading_ = global.heading_rad;
    // Gravity reaction in the torso frame of a torso leaning forward (protocol.md 13.6).
    TorsoTilt tilt;
    tilt.up = Eigen::Vector3d(0, -std::sin(torso_pitch_rad), std::cos(torso_pitch_rad));
    p.accel_m_s2 = 9.81 * tilt.up;
    JointAngles q{};
    q[server_bridge::index_of(server_bridge::JointId::kNeckYaw)] = head_yaw_rad;
    q[server_bridge::index_of(server_bridge::JointId::kNeckPitch)] = head_pitch_rad;
    for (std::size_t j = 0; j < server_bridge::kJointCount - 2; ++j) p.joint_angle_rad[j] = q[j];
    if (n_ % 3 == 0) {
      testing::SyntheticRobot r;
      r.global = global;
      r.view.camera_in_torso = fk_.camera_pose(q);
      r.view.level = tilt.level_rotation();
      p.vision.emplace() = vision_.see(r, ball, players);
    }
    ++n_;
    return p;
  }
  int n_ = 0;

 private:
  Side side_;
  std::string team_;
  server_bridge::GameStatePercept gs_;
  testing::SyntheticVision vision_;
  ForwardKinematics fk_{server_bridge::nao_model(0)};
  double last_heading_ = 0;
};

TEST(WorldModelSynthetic, RightTeamTurningOnTheSpotWithGyroOdometryAndARollingBall) {
  WorldModel wm(server_bridge::nao_model(0), "Blue");
  SyntheticAgent agent(Side::kRight, "Blue", 3);
  // Global (5, -2), turning to and fro about facing -x; the ball rolls away in front of it.
  const BallRollModel roll;
  Eigen::Vector2d ball(3, -1.5), ball_v(-1.2, -0.3);
  double max_err = 0;
  Pose2 truth{{5, -2}, std::numbers::pi};
  for (int i = 0; i < 300; ++i) {
    // Turn back and forth so that the landmarks stay in view part of the time.
    truth.heading_rad = wrap_angle(std::numbers::pi + 0.6 * std::sin(i * 0.02));
    ball = roll.position_after(ball, ball_v, 0.02);
    ball_v *= roll.velocity_factor(0.02);
    const WorldState& w = wm.update(agent.cycle(truth, Eigen::Vector3d(ball.x(), ball.y(), 0.042)));
    if (i > 30) {
      const Eigen::Vector2d own_frame = -truth.position;  // right team: mirrored
      max_err = std::max(max_err, (w.self.pose.position - own_frame).norm());
      EXPECT_LT(heading_error(w.self.pose.heading_rad, truth.heading_rad - std::numbers::pi), 3 * kDeg) << i;
    }
  }
  const WorldState& w = wm.state();
  std::printf("synthetic right-team turn: max position error %.3f m\n", max_err);
  EXPECT_LT(max_err, 0.2);
  // The ball in the right team's frame, and where it will stop.
  const Eigen::Vector2d ball_own = -ball, rest_own = -roll.rest_position(ball, ball_v);
  EXPECT_LT((w.ball.position - ball_own).norm(), 0.15);
  EXPECT_LT((w.ball.rest_position - rest_own).norm(), 0.3);
  EXPECT_EQ(w.game.side, Side::kRight);
  EXPECT_EQ(w.game.unum, 3);
}

// Vision is in the camera frame: with the head turned and pitched and the torso leaning, the
// kinematics and the tilt must be undone before the sightings mean anything.
TEST(WorldModelSynthetic, HeadTurnedAndTorsoLeaning) {
  for (auto [yaw_deg, pitch_deg, lean_deg] : {std::tuple{50.0, -25.0, 0.0}, {-70.0, 20.0, 8.0}, {0.0, -40.0, 12.0}}) {
    WorldModel wm(server_bridge::nao_model(0), "Red");
    SyntheticAgent agent(Side::kLeft, "Red", 5);
    agent.head_yaw_rad = yaw_deg * kDeg;
    agent.head_pitch_rad = pitch_deg * kDeg;
    agent.torso_pitch_rad = lean_deg * kDeg;
    const Pose2 truth{{-1, -4}, 30 * kDeg};
    // Upright legs under a leaning torso: the sole is lower than 0.385 by less than a cm.
    const Eigen::Vector3d ball(1.5, -2.5, 0.042);
    for (int i = 0; i < 30; ++i) wm.update(agent.cycle(truth, ball));
    const WorldState& w = wm.state();
    ASSERT_TRUE(w.self.localized) << yaw_deg;
    EXPECT_LT((w.self.pose.position - truth.position).norm(), 0.1) << yaw_deg << " " << pitch_deg << " " << lean_deg;
    EXPECT_LT(heading_error(w.self.pose.heading_rad, truth.heading_rad), 1.5 * kDeg) << yaw_deg;
    EXPECT_NEAR(w.self.tilt.pitch_rad(), lean_deg * kDeg, 1e-6);
    if (w.ball.known) {
      EXPECT_LT((w.ball.position - ball.head<2>()).norm(), 0.15) << yaw_deg;
    }
  }
}

// The referee repositions a robot without telling it (protocol.md 13.7): the sightings stop
// fitting and the world model finds itself again from the landmarks.
TEST(WorldModelSynthetic, UnannouncedRepositioningIsRecovered) {
  WorldModel wm(server_bridge::nao_model(0), "Red");
  SyntheticAgent agent(Side::kLeft, "Red", 7);
  for (int i = 0; i < 30; ++i) wm.update(agent.cycle({{-2, 6}, -0.3}, std::nullopt));
  ASSERT_LT((wm.state().self.pose.position - Eigen::Vector2d(-2, 6)).norm(), 0.1);
  const Pose2 moved{{-4.5, 7.5}, 0.2};
  int cycles = 0;
  while ((wm.state().self.pose.position - moved.position).norm() > 0.1 && cycles < 60) {
    wm.update(agent.cycle(moved, std::nullopt));
    ++cycles;
  }
  EXPECT_LE(cycles, 9);  // three vision frames
  EXPECT_LT(heading_error(wm.state().self.pose.heading_rad, moved.heading_rad), 2 * kDeg);
}

TEST(WorldModelSynthetic, BeamRestartsLocalizationAndTeammatesAreHeard) {
  WorldModel wm(server_bridge::nao_model(0), "Red");
  SyntheticAgent agent(Side::kLeft, "Red", 2);
  for (int i = 0; i < 30; ++i) wm.update(agent.cycle({{-6, 3}, 0}, std::nullopt));
  ASSERT_LT((wm.state().self.pose.position - Eigen::Vector2d(-6, 3)).norm(), 0.1);
  // (beam -3 -1 0): the model is told, and the next sightings confirm it.
  wm.notify_beam({{-3, -1}, 0});
  EXPECT_LT((wm.state().self.pose.position - Eigen::Vector2d(-3, -1)).norm(), 0.2);
  for (int i = 0; i < 10; ++i) wm.update(agent.cycle({{-3.03, -0.98}, 0.05}, std::nullopt));
  EXPECT_LT((wm.state().self.pose.position - Eigen::Vector2d(-3.03, -0.98)).norm(), 0.06);
  // A teammate's say, heard with our team label; the same text from the opponents is ignored.
  TeamMessage m;
  m.unum = 9;
  m.time_s = 0.5;
  m.pose = {{4, -4}, 1};
  m.ball = Eigen::Vector2d(1, 1);
  const auto text = *encode_team_message(m, {});
  auto p = agent.cycle({{-3.03, -0.98}, 0.05}, std::nullopt);
  p.heard.push_back({"Other", 0.6, false, 0.3, text});
  EXPECT_TRUE(wm.update(p).heard_this_cycle.empty());
  EXPECT_FALSE(wm.state().teammates[8].known());
  p = agent.cycle({{-3.03, -0.98}, 0.05}, std::nullopt);
  p.heard.push_back({"Red", 0.6, false, 0.3, text});
  const WorldState& w = wm.update(p);
  ASSERT_EQ(w.heard_this_cycle.size(), 1u);
  EXPECT_LT((w.teammates[8].position - Eigen::Vector2d(4, -4)).norm(), 0.05);
  // We have never seen the ball, so the teammate's report is taken.
  EXPECT_TRUE(w.ball.known);
  EXPECT_LT((w.ball.position - Eigen::Vector2d(1, 1)).norm(), 0.05);
}

}  // namespace
}  // namespace ssl::agent
