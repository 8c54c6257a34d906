// Referee rules on ssl-standin driven the way a trainer drives the real server: commands on the
// monitor port, outcomes read from an agent's GS and from the monitor's game state.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "running_server.hpp"
#include "server_bridge/net/agent_connection.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"

namespace ssl::standin {
namespace {

using namespace std::chrono_literals;
using server_bridge::PlayMode;
using server_bridge::Side;
namespace trainer = server_bridge::trainer;

// One agent kept cycling, and a trainer, on a sync-mode server.
class TrainerScene : public ::testing::Test {
 protected:
  void SetUp() override {
    server_bridge::AgentOptions o;
    o.connect.port = server_.agent_port();
    o.sync_mode = true;
    auto c = server_bridge::AgentConnection::open(o);
    ASSERT_TRUE(c);
    agent_ = std::make_unique<server_bridge::AgentConnection>(std::move(*c));
    auto r = server_bridge::handshake(*agent_, {0, 0, "TeamA", 5000ms}, decoder_);
    ASSERT_TRUE(r) << r.error().message;
    server_bridge::MonitorOptions mo;
    mo.connect.port = server_.monitor_port();
    auto m = server_bridge::MonitorClient::open(mo);
    ASSERT_TRUE(m);
    monitor_ = std::make_unique<server_bridge::MonitorClient>(std::move(*m));
  }

  // Sends trainer commands, then runs `cycles` agent cycles; returns the last GS.
  // (An agent message sent before this rides along with the first (syn).)
  server_bridge::GameStatePercept run(const std::string& commands, int cycles) {
    if (!commands.empty()) {
      EXPECT_TRUE(monitor_->send(commands));
      std::this_thread::sleep_for(30ms);
    }
    for (int i = 0; i < cycles; ++i) {
      EXPECT_TRUE(agent_->send("(syn)"));
      auto c = agent_->receive_cycle();
      EXPECT_TRUE(c);
      if (!c) break;
      EXPECT_FALSE(decoder_.decode(c->payload, percept_));
    }
    EXPECT_TRUE(monitor_->poll());
    return *percept_.game_state;
  }

  // Rolls the ball into the robot's feet so that the left team touched it last.
  void touch_ball() {
    const auto torso = monitor_->state().truth().robots.at(0).torso_m;
    run(trainer::ball_state({torso.x() + 0.6, torso.y(), 0.042}, {-1.5, 0, 0}), 40);
  }

  testing::RunningServer server_;
  std::unique_ptr<server_bridge::AgentConnection> agent_;
  std::unique_ptr<server_bridge::MonitorClient> monitor_;
  server_bridge::PerceptDecoder decoder_;
  server_bridge::Percept percept_;
};

TEST_F(TrainerScene, KickOffThenFirstTouchIsPlayOn) {
  EXPECT_EQ(run("", 3).play_mode, PlayMode::kBeforeKickOff);
  EXPECT_EQ(run(trainer::kick_off(Side::kLeft), 3).play_mode, PlayMode::kKickOffLeft);
  // The ball rolled into the standing robot's feet: its first touch.
  const auto torso = monitor_->state().truth().robots.at(0).torso_m;
  const auto gs = run(trainer::ball_state({torso.x() + 0.6, torso.y(), 0.042}, {-1.5, 0, 0}), 40);
  EXPECT_EQ(gs.play_mode, PlayMode::kPlayOn);
}

TEST_F(TrainerScene, GoalCountsAndTheConcedingTeamKicksOff) {
  run(trainer::play_mode(PlayMode::kPlayOn), 3);
  const auto gs = run(trainer::ball_state({14.0, 0, 0.042}, {3, 0, 0}), 60);
  EXPECT_EQ(gs.play_mode, PlayMode::kGoalLeft);
  EXPECT_EQ(gs.score_left, 1);
  EXPECT_EQ(monitor_->state().game().score_left, 1);
  // After RuleGoalPauseTime (3 s) the team that conceded kicks off.
  EXPECT_EQ(run("", 160).play_mode, PlayMode::kKickOffRight);
}

TEST_F(TrainerScene, BallOverTheSidelineIsAKickInForTheOtherTeam) {
  run(trainer::play_mode(PlayMode::kPlayOn), 3);
  touch_ball();
  const auto gs = run(trainer::ball_state({0, 9.8, 0.042}, {0, 2, 0}), 40);
  EXPECT_EQ(gs.play_mode, PlayMode::kKickInRight) << server_bridge::play_mode_name(gs.play_mode);
}

TEST_F(TrainerScene, AttackersLastOverTheGoalLineIsAGoalKick) {
  run(trainer::play_mode(PlayMode::kPlayOn), 3);
  touch_ball();
  const auto gs = run(trainer::ball_state({14.5, 4, 0.042}, {3, 0, 0}), 60);
  EXPECT_EQ(gs.play_mode, PlayMode::kGoalKickRight) << server_bridge::play_mode_name(gs.play_mode);
}

TEST_F(TrainerScene, DefendersLastOverTheirGoalLineIsACorner) {
  run(trainer::play_mode(PlayMode::kPlayOn), 3);
  touch_ball();
  const auto gs = run(trainer::ball_state({-14.5, 4, 0.042}, {-3, 0, 0}), 60);
  EXPECT_EQ(gs.play_mode, PlayMode::kCornerKickRight) << server_bridge::play_mode_name(gs.play_mode);
}

TEST_F(TrainerScene, DropBallGoesToPlayOn) {
  run(trainer::kick_off(Side::kLeft), 3);
  EXPECT_EQ(run(trainer::drop_ball(), 5).play_mode, PlayMode::kPlayOn);
}

TEST_F(TrainerScene, UntouchedKickOffIsDroppedAfterFifteenSeconds) {
  EXPECT_EQ(run(trainer::kick_off(Side::kLeft), 3).play_mode, PlayMode::kKickOffLeft);
  EXPECT_EQ(run("", 15 * 50 + 20).play_mode, PlayMode::kPlayOn);
}

TEST_F(TrainerScene, FallenPlayerIsRepositioned) {
  run(trainer::play_mode(PlayMode::kPlayOn), 3);
  // The fall_forward script: both hip pitches driven forward until the robot jack-knifes.
  EXPECT_TRUE(agent_->send("(lle3 6.0)(rle3 6.0)"));
  run("", 100);
  const auto before = monitor_->state().truth().robots.at(0).torso_m;
  ASSERT_LT(before.z(), 0.25) << "the robot did not fall";
  // 15 s on the ground (torso below 0.15 m) or 30 s not standing (below 0.25 m).
  const int limit_s = before.z() < 0.15 ? 15 : 30;
  run("", (limit_s + 1) * 50);
  const auto after = monitor_->state().truth().robots.at(0).torso_m;
  // A robot lying still does not move by itself; the referee lifts it and sets it down off
  // its spot (protocol.md 9, "Fallen robots").
  EXPECT_GT((after - before).norm(), 0.5) << "torso from " << before.transpose() << " to " << after.transpose();
}

TEST_F(TrainerScene, TimeAndScoreCommands) {
  const auto gs = run(trainer::game_time(42) + trainer::score(2, 1) + trainer::play_mode(PlayMode::kPlayOn), 3);
  EXPECT_NEAR(gs.game_time_s, 42.02, 0.05);
  EXPECT_EQ(gs.score_left, 2);
  EXPECT_EQ(gs.score_right, 1);
}

}  // namespace
}  // namespace ssl::standin

namespace ssl::standin {
namespace {

TEST_F(TrainerScene, ReposMovesTheRobotOffTheFieldAwayFromTheBall) {
  run(server_bridge::trainer::play_mode(PlayMode::kPlayOn), 3);
  run(server_bridge::trainer::repos(1, Side::kLeft), 5);
  // The monitor stream trails the agent's by a few cycles; wait for it to show the move.
  Eigen::Vector3d torso = monitor_->state().truth().robots.at(0).torso_m;
  for (int i = 0; i < 50 && torso.x() < -10; ++i) {
    run("", 2);
    torso = monitor_->state().truth().robots.at(0).torso_m;
  }
  EXPECT_NEAR(torso.x(), -3.6, 0.05);            // -0.6 * (7 - unum)
  EXPECT_NEAR(std::abs(torso.y()), 10.5, 0.05);  // just outside the sideline
}

TEST_F(TrainerScene, AfterPassModeTheMonitorCountsDownTheWaitBeforeTheTeamMayScore) {
  run(trainer::play_mode(PlayMode::kPlayOn) + trainer::agent_move(1, Side::kLeft, {-3, 0, 0.4}, 0), 5);
  run(trainer::ball_state({-2.75, 0, 0.042}, {0, 0, 0}), 20);  // still, 0.25 m in front of the torso
  EXPECT_FALSE(monitor_->state().parameter("pass_mode_score_wait_left"));
  EXPECT_TRUE(agent_->send("(pass)"));
  EXPECT_EQ(run("", 5).play_mode, PlayMode::kPassLeft);
  // PassModeDuration 4 s without a touch, then PlayOn: the team may not score for
  // PassModeScoreWaitTime 10 s after its last cycle in pass mode.
  EXPECT_EQ(run("", 200).play_mode, PlayMode::kPlayOn);
  run("", 50);
  const auto wait = monitor_->state().parameter("pass_mode_score_wait_left");
  ASSERT_TRUE(wait);
  EXPECT_GT(*wait, 8.5);
  EXPECT_LT(*wait, 9.5);
  EXPECT_FALSE(monitor_->state().parameter("pass_mode_score_wait_right"));
}

TEST_F(TrainerScene, SelectedRobotCanBeKilled) {
  run(server_bridge::trainer::select(1, Side::kLeft) + server_bridge::trainer::kill_selected(), 0);
  bool closed = false;
  for (int i = 0; i < 20 && !closed; ++i) {
    if (!agent_->send("(syn)")) closed = true;
    if (!closed && !agent_->receive_cycle()) closed = true;
  }
  EXPECT_TRUE(closed) << "a killed agent's connection is closed";
}

}  // namespace
}  // namespace ssl::standin
