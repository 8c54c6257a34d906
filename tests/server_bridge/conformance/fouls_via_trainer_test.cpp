// The referee's fouls on ssl-standin with real robots, set up by a trainer on the monitor port
// and read back from the monitor: the (foul ...) items, touching groups, the safe-reposition
// search and the GoalBox (protocol.md 9, 10, 13.2).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <numbers>
#include <string>
#include <thread>

#include "running_server.hpp"
#include "server_bridge/net/agent_connection.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"

namespace ssl::standin {
namespace {

using namespace std::chrono_literals;
using server_bridge::Foul;
using server_bridge::FoulType;
using server_bridge::PlayMode;
using server_bridge::Side;
namespace trainer = server_bridge::trainer;

struct PlayerSpec {
  std::string team;
  int unum = 0;
};

// Several agents stepped in lockstep on a sync-mode server, and a trainer.
class FoulScene : public ::testing::Test {
 protected:
  void join(const std::vector<PlayerSpec>& players) {
    for (std::size_t i = 0; i < players.size(); ++i) {
      server_bridge::AgentOptions o;
      o.connect.port = server_.agent_port();
      o.sync_mode = true;
      auto c = server_bridge::AgentConnection::open(o);
      ASSERT_TRUE(c);
      agents_.push_back(std::make_unique<server_bridge::AgentConnection>(std::move(*c)));
    }
    send_all([](std::size_t) { return std::string("(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)"); });
    receive_all();
    send_all([&](std::size_t i) {
      return "(init (unum " + std::to_string(players[i].unum) + ")(teamname " + players[i].team + "))(syn)";
    });
    receive_all();
    server_bridge::MonitorOptions mo;
    mo.connect.port = server_.monitor_port();
    auto m = server_bridge::MonitorClient::open(mo);
    ASSERT_TRUE(m);
    monitor_ = std::make_unique<server_bridge::MonitorClient>(std::move(*m));
    run("", 10);
    ASSERT_EQ(monitor_->state().truth().robots.size(), players.size());
  }

  // Sends trainer commands, then runs `cycles` cycles of every agent sending `message`.
  void run(const std::string& commands, int cycles, const std::string& message = "") {
    if (!commands.empty()) {
      EXPECT_TRUE(monitor_->send(commands));
      std::this_thread::sleep_for(30ms);
    }
    for (int i = 0; i < cycles; ++i) {
      send_all([&](std::size_t) { return message + "(syn)"; });
      receive_all();
    }
    EXPECT_TRUE(monitor_->poll());
  }
  // The monitor trails the agents: a few more cycles, then read until nothing more arrives (the
  // server steps only when the agents sync, so the stream ends; a slow sanitizer build can leave
  // tens of cycles still in flight when the agents are done).
  void settle() {
    run("", 6);
    // Until the monitor shows the game time the agents were last sent (it sends every second
    // cycle, hence the margin): under load the stream can pause for longer than the quiet
    // spell below with many cycles still to come.
    const double agents_time = agents_game_time();
    for (int i = 0; i < 1000 && monitor_->state().game().time_s < agents_time - 0.05; ++i) {
      std::this_thread::sleep_for(10ms);
      ASSERT_TRUE(monitor_->poll());
    }
    for (int quiet = 0, i = 0; quiet < 3 && i < 200; ++i) {
      std::this_thread::sleep_for(10ms);
      auto more = monitor_->poll();
      ASSERT_TRUE(more);
      quiet = *more ? 0 : quiet + 1;
    }
  }

  const server_bridge::RobotTruth& truth(Side side, int unum) {
    for (const auto& r : monitor_->state().truth().robots) {
      if (r.side == side && r.unum == unum) return r;
    }
    throw std::out_of_range("no such robot on the monitor");
  }
  std::vector<Foul> fouls_of(FoulType type) const {
    std::vector<Foul> out;
    for (const Foul& f : monitor_->state().fouls()) {
      if (f.type == type) out.push_back(f);
    }
    return out;
  }

  testing::RunningServer server_;
  std::vector<std::unique_ptr<server_bridge::AgentConnection>> agents_;
  std::unique_ptr<server_bridge::MonitorClient> monitor_;

 private:
  template <typename F>
  void send_all(F message) {
    for (std::size_t i = 0; i < agents_.size(); ++i) EXPECT_TRUE(agents_[i]->send(message(i)));
  }
  void receive_all() {
    for (auto& a : agents_) {
      auto c = a->receive_cycle();
      EXPECT_TRUE(c);
      if (c) last_payload_ = c->payload;
    }
  }
  // The game time in the last message an agent received: (GS ... (t 12.34) ...).
  double agents_game_time() const {
    const auto gs = last_payload_.find("(GS");
    const auto t = gs == std::string::npos ? gs : last_payload_.find("(t ", gs);
    return t == std::string::npos ? 0.0 : std::strtod(last_payload_.c_str() + t + 3, nullptr);
  }
  std::string last_payload_;
};

TEST_F(FoulScene, AFallenPlayersFoulReachesTheMonitorInEveryCycleOfItsHold) {
  join({{"TeamA", 2}});
  run(trainer::play_mode(PlayMode::kPlayOn) + trainer::agent_move(2, Side::kLeft, {-2.5, 1, 0.4}, 0), 3);
  run("", 100, "(lle3 6.0)(rle3 6.0)");  // the fall_forward script
  ASSERT_LT(truth(Side::kLeft, 2).torso_m.z(), 0.25) << "the robot did not fall";
  EXPECT_TRUE(monitor_->state().fouls().empty());
  run("", 31 * 50);  // 15 s on the ground or 30 s not standing, then the 0.5 s hold
  settle();
  const auto& fouls = monitor_->state().fouls();
  ASSERT_EQ(fouls.size(), 26u) << "one per cycle of the hold, and the last as it is put down";
  for (std::size_t i = 0; i < fouls.size(); ++i) {
    EXPECT_EQ(fouls[i], (Foul{static_cast<int>(i + 1), FoulType::kIncapable, Side::kLeft, 2})) << i;
  }
  EXPECT_NEAR(truth(Side::kLeft, 2).torso_m.x(), -0.6 * 5, 0.3);
  EXPECT_NEAR(truth(Side::kLeft, 2).torso_m.y(), -10.5, 0.3);
}

TEST_F(FoulScene, ARepositionedPlayerIsNotPutOntoAnother) {
  join({{"TeamA", 2}, {"TeamA", 3}});
  // L3 stands on the spot beside the field where L2 will be put (the ball is at the centre,
  // y >= 0, so the far sideline: x = -0.6 * (7 - 2), y = -10.5).
  run(trainer::play_mode(PlayMode::kPlayOn) + trainer::agent_move(2, Side::kLeft, {-2.5, 1, 0.4}, 0) +
          trainer::agent_move(3, Side::kLeft, {-3, -10.5, 0.4}, 0),
      3);
  EXPECT_TRUE(agents_[0]->send("(lle3 6.0)(rle3 6.0)(syn)"));
  EXPECT_TRUE(agents_[1]->send("(syn)"));
  for (auto& a : agents_) EXPECT_TRUE(a->receive_cycle());
  run("", 31 * 50 + 100);
  settle();
  ASSERT_EQ(fouls_of(FoulType::kIncapable).size(), 26u);
  const Eigen::Vector3d l2 = truth(Side::kLeft, 2).torso_m;
  const Eigen::Vector3d l3 = truth(Side::kLeft, 3).torso_m;
  EXPECT_NEAR(l3.x(), -3, 0.1);
  EXPECT_NEAR(l3.y(), -10.5, 0.1);
  // One AgentRadius step (or two) along the sideline, clear of L3.
  EXPECT_GT((l2 - l3).head<2>().norm(), 0.5) << l2.transpose();
  EXPECT_LT((l2 - l3).head<2>().norm(), 1.0) << l2.transpose();
  EXPECT_NEAR(l2.y(), -10.5, 0.5);
}

TEST_F(FoulScene, ThreeRobotsTouchingIsAFoul) {
  join({{"TeamA", 2}, {"TeamA", 3}, {"TeamB", 2}});
  run(trainer::play_mode(PlayMode::kPlayOn) + trainer::ball_position({5, 5, 0.042}), 10);
  // Side by side facing +x, 0.25 m apart: each neighbour's upper arms overlap by about 4 cm.
  run(trainer::agent_move(2, Side::kLeft, {-3, 0, 0.4}, 0) + trainer::agent_move(3, Side::kLeft, {-3, 0.25, 0.4}, 0) +
          trainer::agent_move(2, Side::kRight, {-3, -0.25, 0.4}, 0),
      10);
  settle();
  const auto touching = fouls_of(FoulType::kTouching);
  ASSERT_FALSE(touching.empty());
  // The left team has two of the three: one of its players steps out of the group.
  EXPECT_EQ(touching.front().side, Side::kLeft);
  EXPECT_EQ(monitor_->state().fouls().size(), touching.size()) << "no other foul";
  EXPECT_EQ(monitor_->state().game().play_mode, PlayMode::kPlayOn);
}

TEST_F(FoulScene, TwoRobotsTouchingIsAllowed) {
  join({{"TeamA", 2}, {"TeamB", 2}});
  run(trainer::play_mode(PlayMode::kPlayOn) + trainer::ball_position({5, 5, 0.042}), 10);
  run(trainer::agent_move(2, Side::kLeft, {-3, 0, 0.4}, 0) + trainer::agent_move(2, Side::kRight, {-3, 0.25, 0.4}, 0),
      50);
  settle();
  EXPECT_TRUE(monitor_->state().fouls().empty());
}

// L2 and R2 face each other `gap` apart, well away from the ball; L2 runs `command` for 60
// cycles while R2 stands.
class ChargeScene : public FoulScene {
 protected:
  void lunge(double gap, const std::string& command) {
    join({{"TeamA", 2}, {"TeamB", 2}});
    run(trainer::play_mode(PlayMode::kPlayOn) + trainer::ball_position({5, 5, 0.042}), 10);
    run(trainer::agent_move(2, Side::kLeft, {-3, 0, 0.4}, 0) +
            trainer::agent_move(2, Side::kRight, {-3 + gap, 0, 0.4}, std::numbers::pi),
        60);
    for (int i = 0; i < 60; ++i) {
      EXPECT_TRUE(agents_[0]->send(command + "(syn)"));
      EXPECT_TRUE(agents_[1]->send("(syn)"));
      for (auto& a : agents_) EXPECT_TRUE(a->receive_cycle());
    }
    settle();
  }
};

TEST_F(ChargeScene, TippingIntoAStandingOpponentIsCharging) {
  // Both ankles driven forward: L2 tips over its toes like a board, its torso still high and
  // moving at about 0.7 m/s when its head reaches R2.
  lunge(0.45, "(lle5 3)(rle5 3)");
  const auto charging = fouls_of(FoulType::kCharging);
  ASSERT_FALSE(charging.empty());
  EXPECT_EQ(charging.front(), (Foul{1, FoulType::kCharging, Side::kLeft, 2}));
  EXPECT_EQ(monitor_->state().fouls().size(), charging.size()) << "no other foul";
  // Held in the air for FoulHoldTime, then put beside the field away from the ball.
  run("", 30);
  settle();
  EXPECT_EQ(fouls_of(FoulType::kCharging).size(), 26u);
  EXPECT_NEAR(truth(Side::kLeft, 2).torso_m.x(), -0.6 * 5, 0.3);
  EXPECT_NEAR(truth(Side::kLeft, 2).torso_m.y(), -10.5, 0.3);
  EXPECT_NEAR(truth(Side::kRight, 2).torso_m.x(), -2.55, 0.1) << "the opponent is left where it is";
  EXPECT_EQ(monitor_->state().game().play_mode, PlayMode::kPlayOn);
}

TEST_F(ChargeScene, FallingOntoAnOpponentIsNotCharging) {
  // The hips driven forward: L2 jack-knifes slowly and is below the standing height (torso
  // 0.25 m) by the time it reaches R2.
  lunge(0.5, "(lle3 6.0)(rle3 6.0)");
  EXPECT_TRUE(monitor_->state().fouls().empty());
}

TEST_F(FoulScene, TheGoalBoxCountsABallHalfOverTheLine) {
  join({{"TeamA", 2}});
  run(trainer::play_mode(PlayMode::kPlayOn), 3);
  // Centre 2 cm past the line: not fully over it, but touching the GoalBox, whose front face
  // is one ball radius behind the line.
  run(trainer::ball_position({14.98, 0, 0.042}), 10);
  EXPECT_EQ(monitor_->state().game().play_mode, PlayMode::kPlayOn) << "still in front of the line";
  run(trainer::ball_position({15.02, 0, 0.042}), 10);
  EXPECT_EQ(monitor_->state().game().play_mode, PlayMode::kGoalLeft);
  EXPECT_EQ(monitor_->state().game().score_left, 1);
}

}  // namespace
}  // namespace ssl::standin
