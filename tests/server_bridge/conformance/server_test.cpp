// ssl-standin end to end: our own agent connection and monitor client against the server, in
// sync mode on loopback.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <mutex>
#include <thread>

#include "running_server.hpp"
#include "server_bridge/effector/action.hpp"
#include "server_bridge/net/agent_connection.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"

namespace ssl::standin {
namespace {

using namespace std::chrono_literals;
using server_bridge::AgentConnection;
using server_bridge::AgentOptions;
using server_bridge::Percept;
using server_bridge::PerceptDecoder;
using server_bridge::PlayMode;
using server_bridge::Side;
using testing::RunningServer;

AgentConnection connect(std::uint16_t port, bool sync = true) {
  AgentOptions o;
  o.connect.port = port;
  o.sync_mode = sync;
  auto c = AgentConnection::open(o);
  EXPECT_TRUE(c) << c.error().message;
  return std::move(*c);
}

core::Expected<server_bridge::MonitorClient, server_bridge::NetError> open_monitor(std::uint16_t port) {
  server_bridge::MonitorOptions mo;
  mo.connect.port = port;
  return server_bridge::MonitorClient::open(mo);
}

struct Agent {
  AgentConnection connection;
  PerceptDecoder decoder;
  Percept percept;
  int unum = 0;
  Side side = Side::kUnknown;

  Agent(std::uint16_t port, const std::string& team, int type = 0, int unum_wanted = 0) : connection(connect(port)) {
    auto r = server_bridge::handshake(connection, {type, unum_wanted, team, 5000ms}, decoder);
    EXPECT_TRUE(r) << r.error().message;
    if (r) {
      unum = r->unum;
      side = r->side;
      percept = r->percept;
    }
  }
  // Sends `message` (with (syn)) and decodes the next percept.
  void cycle(const std::string& message = "") {
    ASSERT_TRUE(connection.send(message + "(syn)"));
    auto c = connection.receive_cycle();
    ASSERT_TRUE(c) << c.error().message;
    const auto err = decoder.decode(c->payload, percept);
    ASSERT_FALSE(err) << err->message;
  }
};

// An agent on its own thread that keeps answering every percept with (syn), as every agent of a
// sync-mode game must, so that tests can hold several.
class AgentRunner {
 public:
  AgentRunner(std::uint16_t port, std::string team, int type = 0, int unum = 0)
      : thread_([this, port, team, type, unum] {
          Agent a(port, team, type, unum);
          {
            std::lock_guard lock(mutex_);
            unum_ = a.unum;
            side_ = a.side;
            joined_ = a.side != Side::kUnknown;
          }
          while (!stop_ && joined_) {
            if (!a.connection.send("(syn)")) break;
            if (!a.connection.receive_cycle()) break;
            ++cycles_;
          }
        }) {}
  ~AgentRunner() {
    stop_ = true;
    thread_.join();
  }
  void wait_cycles(int n) {
    const int target = cycles_ + n;
    for (int i = 0; i < 500 && cycles_ < target; ++i) std::this_thread::sleep_for(10ms);
  }
  bool joined() {
    for (int i = 0; i < 500; ++i) {
      {
        std::lock_guard lock(mutex_);
        if (side_ != Side::kUnknown || finished_handshake()) return joined_;
      }
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
  int unum() {
    std::lock_guard lock(mutex_);
    return unum_;
  }
  Side side() {
    std::lock_guard lock(mutex_);
    return side_;
  }

 private:
  bool finished_handshake() const { return unum_ != 0; }
  std::mutex mutex_;
  int unum_ = 0;
  Side side_ = Side::kUnknown;
  bool joined_ = false;
  std::atomic<bool> stop_{false};
  std::atomic<int> cycles_{0};
  std::thread thread_;
};

TEST(StandinServer, HandshakeAndCyclesInSyncMode) {
  RunningServer server;
  Agent a(server.agent_port(), "TeamA");
  EXPECT_EQ(a.unum, 1);
  EXPECT_EQ(a.side, Side::kLeft);
  double last_time = *a.percept.time_s;
  for (int i = 0; i < 30; ++i) {
    a.cycle();
    EXPECT_NEAR(*a.percept.time_s - last_time, 0.02, 1e-9);  // each (syn) releases exactly one step
    last_time = *a.percept.time_s;
  }
  EXPECT_EQ(a.percept.game_state->play_mode, PlayMode::kBeforeKickOff);
  EXPECT_FALSE(a.percept.game_state->unum);  // announced once only
  int joints = 0;
  for (const auto& j : a.percept.joint_angle_rad) joints += j.has_value();
  EXPECT_EQ(joints, 22);
  EXPECT_TRUE(a.percept.force[0] && a.percept.force[1]) << "standing at the init slot";
  EXPECT_NEAR(a.percept.accel_m_s2->z(), 9.81, 0.2);
}

TEST(StandinServer, TeamsUnumsAndQuotas) {
  RunningServer server;
  AgentRunner a1(server.agent_port(), "Alpha");
  ASSERT_TRUE(a1.joined());
  AgentRunner b1(server.agent_port(), "Beta", 0, 5);
  ASSERT_TRUE(b1.joined());
  EXPECT_EQ(a1.side(), Side::kLeft);
  EXPECT_EQ(b1.side(), Side::kRight);
  EXPECT_EQ(b1.unum(), 5);
  PerceptDecoder d;
  {
    AgentConnection third = connect(server.agent_port());
    auto r = server_bridge::handshake(third, {0, 0, "Gamma", 600ms}, d);
    EXPECT_FALSE(r) << "a third team must be refused";
  }
  {
    AgentConnection dup = connect(server.agent_port());
    auto r = server_bridge::handshake(dup, {0, 5, "Beta", 600ms}, d);
    EXPECT_FALSE(r) << "a taken uniform number must be refused";
  }
  a1.wait_cycles(5);  // the refused clients' departure does not stall the others
}

TEST(StandinServer, TrainerPlayModeShowsTwoPerceptsLater) {
  RunningServer server;
  Agent a(server.agent_port(), "TeamA");
  auto monitor = open_monitor(server.monitor_port());
  ASSERT_TRUE(monitor) << monitor.error().message;
  EXPECT_EQ(monitor->state().parameter("FieldLength"), 30.0);
  for (int i = 0; i < 3; ++i) a.cycle();
  ASSERT_TRUE(monitor->send(server_bridge::trainer::play_mode(PlayMode::kPlayOn)));
  std::this_thread::sleep_for(50ms);  // let the command reach the server before the agent's (syn)
  a.cycle();
  EXPECT_EQ(a.percept.game_state->play_mode, PlayMode::kBeforeKickOff);
  a.cycle();
  EXPECT_EQ(a.percept.game_state->play_mode, PlayMode::kPlayOn);
}

TEST(StandinServer, MonitorGroundTruthFollowsTheRobot) {
  RunningServer server;
  Agent a(server.agent_port(), "TeamA");
  auto monitor = open_monitor(server.monitor_port());
  ASSERT_TRUE(monitor);
  a.cycle("(beam -3 2 0)");
  for (int i = 0; i < 30; ++i) a.cycle();
  ASSERT_TRUE(monitor->poll());
  const auto& truth = monitor->state().truth();
  ASSERT_EQ(truth.robots.size(), 1u);
  EXPECT_NEAR(truth.robots[0].torso_m.x(), -3, 0.1);
  EXPECT_NEAR(truth.robots[0].torso_m.y(), 2, 0.1);
  EXPECT_LT(std::abs(truth.robots[0].heading_rad), 11 * std::numbers::pi / 180);  // beam noise ≤ 10°
  EXPECT_EQ(truth.robots[0].unum, 1);
  EXPECT_EQ(truth.robots[0].side, Side::kLeft);
  ASSERT_TRUE(truth.ball_m);
  EXPECT_NEAR(truth.ball_m->norm(), 0.042, 0.01);
  EXPECT_EQ(monitor->resyncs(), 0);
}

// The monitor's (time ...) is the game time (the real server's BeforeKickOff update says 0);
// the client's count of updates runs all the same.
TEST(StandinServer, MonitorTimeIsTheGameTime) {
  RunningServer server;
  Agent a(server.agent_port(), "TeamA");
  auto monitor = open_monitor(server.monitor_port());
  ASSERT_TRUE(monitor);
  for (int i = 0; i < 20; ++i) a.cycle();
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(monitor->poll());
  EXPECT_EQ(monitor->state().game().time_s, 0.0);
  const long before = monitor->state().updates();
  EXPECT_GE(before, 9);
  ASSERT_TRUE(monitor->send(server_bridge::trainer::play_mode(PlayMode::kPlayOn)));
  std::this_thread::sleep_for(50ms);
  for (int i = 0; i < 20; ++i) a.cycle();
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(monitor->poll());
  EXPECT_GE(monitor->state().updates(), before + 9);
  EXPECT_GT(monitor->state().game().time_s, 0.3);
  EXPECT_NEAR(monitor->state().game().time_s, a.percept.game_state->game_time_s, 0.05) << "the agents' clock";
}

TEST(StandinServer, BeamIsRefusedInPlayOn) {
  RunningServer server;
  Agent a(server.agent_port(), "TeamA");
  auto monitor = open_monitor(server.monitor_port());
  ASSERT_TRUE(monitor);
  ASSERT_TRUE(monitor->send(server_bridge::trainer::play_mode(PlayMode::kPlayOn)));
  std::this_thread::sleep_for(50ms);
  for (int i = 0; i < 3; ++i) a.cycle();
  a.cycle("(beam -3 2 0)");
  for (int i = 0; i < 10; ++i) a.cycle();
  ASSERT_TRUE(monitor->poll());
  EXPECT_NEAR(monitor->state().truth().robots[0].torso_m.x(), -14.2, 0.1);  // still at its init slot
}

TEST(StandinServer, BadClientsDoNotStopTheGame) {
  RunningServer server;
  Agent a(server.agent_port(), "TeamA");
  // A client that connects and says nothing is not waited for in sync mode.
  auto silent = server_bridge::FramedSocket::connect({"127.0.0.1", server.agent_port()});
  ASSERT_TRUE(silent);
  // One that sends garbage, then an oversized frame.
  auto garbage = server_bridge::FramedSocket::connect({"127.0.0.1", server.agent_port()});
  ASSERT_TRUE(garbage);
  ASSERT_TRUE((*garbage)->send("(((( not an s-expression"));
  ASSERT_TRUE((*garbage)->send("(lle3 nan)(unknowneffector 1)(say (nested))(syn)"));
  for (int i = 0; i < 20; ++i) a.cycle();
  // Over the agent frame limit: the server cuts the client off (the write may already fail).
  (void)(*garbage)->send(std::string(100 * 1024, 'x'));
  for (int i = 0; i < 20; ++i) a.cycle();
  auto gone = (*garbage)->receive(500ms);
  EXPECT_FALSE(gone);
  // A client that floods messages.
  auto flood = server_bridge::FramedSocket::connect({"127.0.0.1", server.agent_port()});
  ASSERT_TRUE(flood);
  for (int i = 0; i < 2000; ++i) {
    if (!(*flood)->send("(he1 0.1)(syn)")) break;
  }
  for (int i = 0; i < 20; ++i) a.cycle();
  EXPECT_TRUE(a.percept.time_s);
}

TEST(StandinServer, SayIsHeardAndOverTwentyCharactersIsDropped) {
  RunningServer server;
  Agent a(server.agent_port(), "TeamA");
  auto heard_within = [&](int cycles) {
    std::vector<server_bridge::HeardMessage> all;
    for (int i = 0; i < cycles; ++i) {
      a.cycle();
      all.insert(all.end(), a.percept.heard.begin(), a.percept.heard.end());
    }
    return all;
  };
  a.cycle("(say hello_from_A1)");
  auto heard = heard_within(4);
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_TRUE(heard[0].self);
  EXPECT_EQ(heard[0].team, "TeamA");
  EXPECT_EQ(heard[0].text, "hello_from_A1");
  a.cycle("(say this_message_is_too_long)");
  EXPECT_TRUE(heard_within(4).empty());
}

TEST(StandinServer, ElevenAgentsJoiningAtOnce) {
  RunningServer server;
  std::vector<std::unique_ptr<AgentRunner>> team;
  for (int i = 0; i < 11; ++i) team.push_back(std::make_unique<AgentRunner>(server.agent_port(), "Eleven", i % 5));
  std::vector<int> unums;
  for (auto& a : team) {
    ASSERT_TRUE(a->joined());
    unums.push_back(a->unum());
  }
  std::sort(unums.begin(), unums.end());
  for (int i = 0; i < 11; ++i) EXPECT_EQ(unums[static_cast<std::size_t>(i)], i + 1);
  team.front()->wait_cycles(50);  // and they play on
}

}  // namespace
}  // namespace ssl::standin
