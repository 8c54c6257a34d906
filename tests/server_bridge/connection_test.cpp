#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "fake_server.hpp"
#include "golden.hpp"
#include "server_bridge/net/agent_connection.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"

namespace ssl::server_bridge {
namespace {

using namespace std::chrono_literals;
using testing::FakeConnection;
using testing::FakeServer;

AgentOptions options_for(std::uint16_t port, bool sync = false) {
  AgentOptions o;
  o.connect.port = port;
  o.connect.attempts = 3;
  o.connect.retry_delay = 50ms;
  o.receive_timeout = 2000ms;
  o.sync_mode = sync;
  return o;
}

const std::string kNoUnum = "(time (now 0.48))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))";
const std::string kWithUnum = "(time (now 0.54))(GS (unum 3) (team right) (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))";

TEST(AgentConnection, Handshake) {
  std::string scene, init;
  FakeServer server([&](FakeConnection& c) {
    scene = c.read_frame().value_or("");
    c.send_frame(kNoUnum);
    init = c.read_frame().value_or("");
    c.send_frame(kNoUnum);
    c.send_frame(kNoUnum);
    std::this_thread::sleep_for(20ms);
    c.send_frame(kWithUnum);
  });
  auto conn = AgentConnection::open(options_for(server.port()));
  ASSERT_TRUE(conn) << conn.error().message;
  PerceptDecoder decoder;
  auto result = handshake(*conn, {2, 0, "TeamB", 3000ms}, decoder);
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(result->unum, 3);
  EXPECT_EQ(result->side, Side::kRight);
  EXPECT_EQ(scene, "(scene rsg/agent/nao/nao_hetero.rsg 2)");
  EXPECT_EQ(init, "(init (unum 0)(teamname TeamB))");
}

// The GS with unum and team comes once (protocol.md 3). An agent that falls behind in the
// handshake finds it queued with later messages, and keeping only the newest lost it: the
// agent waited out its deadline with a number the server had given it.
TEST(AgentConnection, HandshakeReadsEveryQueuedMessage) {
  FakeServer server([&](FakeConnection& c) {
    (void)c.read_frame();
    c.send_frame(kNoUnum);
    (void)c.read_frame();
    c.send_raw(encode_frame(kNoUnum) + encode_frame(kWithUnum) + encode_frame(kNoUnum) +
               encode_frame(kNoUnum));
    for (int i = 0; i < 30; ++i) {
      c.send_frame(kNoUnum);
      std::this_thread::sleep_for(10ms);
    }
  });
  auto conn = AgentConnection::open(options_for(server.port()));
  ASSERT_TRUE(conn) << conn.error().message;
  PerceptDecoder decoder;
  std::this_thread::sleep_for(50ms);  // the agent falls behind: the four arrive together
  auto result = handshake(*conn, {0, 0, "TeamB", 250ms}, decoder);
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(result->unum, 3);
  EXPECT_EQ(result->side, Side::kRight);
}

TEST(AgentConnection, SyncModeSendsSynFromTheFirstMessage) {
  std::vector<std::string> received;
  FakeServer server([&](FakeConnection& c) {
    // A sync-mode server steps (and speaks) only once the client has sent (syn).
    for (int i = 0; i < 6; ++i) {
      auto f = c.read_frame();
      if (!f) return;
      received.push_back(*f);
      c.send_frame(i < 4 ? kNoUnum : kWithUnum);
    }
  });
  auto conn = AgentConnection::open(options_for(server.port(), true));
  ASSERT_TRUE(conn);
  PerceptDecoder decoder;
  auto result = handshake(*conn, {0, 7, "TeamA", 3000ms}, decoder);
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(result->unum, 3);
  ASSERT_GE(received.size(), 5u);
  EXPECT_EQ(received[0], "(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  EXPECT_EQ(received[1], "(init (unum 7)(teamname TeamA))(syn)");
  for (std::size_t i = 2; i < received.size(); ++i) EXPECT_EQ(received[i], "(syn)");
}

TEST(AgentConnection, MergedFramesKeepTheNewestAndSplitFramesAreJoined) {
  FakeServer server([&](FakeConnection& c) {
    c.send_raw(encode_frame("(time (now 1.00))") + encode_frame("(time (now 1.02))") + encode_frame("(time (now 1.04))"));
    (void)c.read_frame();
    const std::string f = encode_frame("(time (now 1.06))");
    for (char ch : f) {
      c.send_raw(std::string(1, ch));
      std::this_thread::sleep_for(1ms);
    }
  });
  auto conn = AgentConnection::open(options_for(server.port()));
  ASSERT_TRUE(conn);
  std::this_thread::sleep_for(50ms);  // let all three arrive before the first receive
  auto first = conn->receive_cycle();
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(first->payload, "(time (now 1.04))");
  EXPECT_EQ(first->skipped, 2u);
  ASSERT_TRUE(conn->send("(syn)"));
  auto second = conn->receive_cycle();
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_EQ(second->payload, "(time (now 1.06))");
  EXPECT_EQ(conn->cycles_received(), 2u);
  EXPECT_EQ(conn->cycles_skipped(), 2u);
}

// A say is heard once, in the message of its cycle (protocol.md 7). An agent that fell behind
// keeps only the newest message, but it must still hear what the skipped ones said, in order.
TEST(AgentConnection, ACycleHearsWhatItsSkippedMessagesSaid) {
  FakeServer server([&](FakeConnection& c) {
    c.send_raw(encode_frame("(time (now 1.00))(hear TeamA 0.50 20.0 first)") +
               encode_frame("(time (now 1.02))(hear TeamA 0.52 -10.0 second)(hear TeamB 0.52 5.0 theirs)") +
               encode_frame("(time (now 1.04))(hear broken") + encode_frame("(time (now 1.06))") +
               encode_frame("(time (now 1.08))(hear TeamA 0.58 self mine)"));
    (void)c.read_frame();
    c.send_frame("(time (now 1.10))");
    (void)c.read_frame();
  });
  auto conn = AgentConnection::open(options_for(server.port()));
  ASSERT_TRUE(conn);
  std::this_thread::sleep_for(50ms);  // all five arrive before the first receive
  auto cycle = conn->receive_cycle();
  ASSERT_TRUE(cycle) << cycle.error().message;
  EXPECT_EQ(cycle->skipped, 4u);
  ASSERT_EQ(cycle->skipped_payloads.size(), 4u);
  EXPECT_EQ(cycle->skipped_payloads[0], "(time (now 1.00))(hear TeamA 0.50 20.0 first)");
  PerceptDecoder decoder;
  Percept percept, scratch;
  EXPECT_FALSE(decode_cycle(*cycle, decoder, percept, scratch));
  ASSERT_TRUE(percept.time_s);
  EXPECT_DOUBLE_EQ(*percept.time_s, 1.08);  // every other perceptor is the newest message's
  ASSERT_EQ(percept.heard.size(), 4u);      // the undecodable message adds nothing
  EXPECT_EQ(percept.heard[0].text, "first");
  EXPECT_EQ(percept.heard[1].text, "second");
  EXPECT_EQ(percept.heard[2].text, "theirs");
  EXPECT_EQ(percept.heard[2].team, "TeamB");
  EXPECT_EQ(percept.heard[3].text, "mine");
  EXPECT_TRUE(percept.heard[3].self);
  // Nothing skipped: the newest message's own words only, none carried over.
  ASSERT_TRUE(conn->send("(syn)"));
  auto next = conn->receive_cycle();
  ASSERT_TRUE(next) << next.error().message;
  EXPECT_EQ(next->skipped, 0u);
  EXPECT_TRUE(next->skipped_payloads.empty());
  EXPECT_FALSE(decode_cycle(*next, decoder, percept, scratch));
  EXPECT_TRUE(percept.heard.empty());
  ASSERT_TRUE(conn->send("(syn)"));
}

TEST(AgentConnection, ServerClosingMidMessageIsReported) {
  FakeServer server([&](FakeConnection& c) {
    c.send_raw(encode_frame("(time (now 1.00))").substr(0, 9));
    c.close();
  });
  auto conn = AgentConnection::open(options_for(server.port()));
  ASSERT_TRUE(conn);
  auto cycle = conn->receive_cycle();
  ASSERT_FALSE(cycle);
  EXPECT_EQ(cycle.error().kind, NetError::Kind::kClosed);
  EXPECT_FALSE(conn->send("(syn)"));
}

TEST(AgentConnection, SilentServerHitsTheDeadline) {
  FakeServer server([&](FakeConnection&) {});
  auto options = options_for(server.port());
  options.receive_timeout = 300ms;
  auto conn = AgentConnection::open(options);
  ASSERT_TRUE(conn);
  const auto start = std::chrono::steady_clock::now();
  auto cycle = conn->receive_cycle();
  const auto waited = std::chrono::steady_clock::now() - start;
  ASSERT_FALSE(cycle);
  EXPECT_EQ(cycle.error().kind, NetError::Kind::kTimeout);
  EXPECT_GE(waited, 290ms);
  EXPECT_LT(waited, 5s);
}

TEST(AgentConnection, RejectedInitEndsInATimeoutThatSaysWhy) {
  FakeServer server([&](FakeConnection& c) {
    while (auto f = c.read_frame()) c.send_frame(kNoUnum);
  });
  auto conn = AgentConnection::open(options_for(server.port(), true));
  ASSERT_TRUE(conn);
  PerceptDecoder decoder;
  auto result = handshake(*conn, {0, 1, "Third", 400ms}, decoder);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().kind, NetError::Kind::kTimeout);
  EXPECT_NE(result.error().message.find("did not assign a uniform number"), std::string::npos);
}

TEST(AgentConnection, OversizedFrameClosesWithAProtocolError) {
  FakeServer server([&](FakeConnection& c) { c.send_raw(std::string("\x7f\xff\xff\xff", 4)); });
  auto conn = AgentConnection::open(options_for(server.port()));
  ASSERT_TRUE(conn);
  auto cycle = conn->receive_cycle();
  ASSERT_FALSE(cycle);
  EXPECT_EQ(cycle.error().kind, NetError::Kind::kProtocol);
  EXPECT_NE(cycle.error().message.find("exceeds the limit"), std::string::npos);
}

TEST(AgentConnection, ConnectFailsCleanlyAndRetriesUntilTheServerIsUp) {
  std::uint16_t port = 0;
  {
    FakeServer probe([](FakeConnection&) {});
    port = probe.port();
    // Connect once so the probe's accept returns and the port is released.
    auto c = FramedSocket::connect({"127.0.0.1", port});
    ASSERT_TRUE(c);
  }
  auto options = options_for(port);
  options.connect.attempts = 2;
  auto refused = AgentConnection::open(options);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, NetError::Kind::kConnect);
  EXPECT_NE(refused.error().message.find("after 2 attempts"), std::string::npos);

  // A server that comes up while the client is retrying is reached.
  std::unique_ptr<FakeServer> late;
  std::thread starter([&] {
    std::this_thread::sleep_for(150ms);
    late = std::make_unique<FakeServer>([](FakeConnection& c) { c.send_frame(kNoUnum); }, port);
  });
  options.connect.attempts = 40;
  options.connect.retry_delay = 25ms;
  auto conn = AgentConnection::open(options);
  starter.join();
  ASSERT_TRUE(conn) << conn.error().message;
  EXPECT_TRUE(conn->receive_cycle());
}

TEST(MonitorClient, ReadsHeaderUpdatesAndSendsCommands) {
  std::string command;
  FakeServer server([&](FakeConnection& c) {
    c.send_frame(testing::golden("monitor_header_4_agents"));
    c.send_frame(testing::golden("monitor_update_static_beforekickoff"));
    command = c.read_frame().value_or("");
    c.send_frame(testing::golden("monitor_update_playon_0"));
  });
  MonitorOptions options;
  options.connect.port = server.port();
  auto monitor = MonitorClient::open(options);
  ASSERT_TRUE(monitor) << monitor.error().message;
  EXPECT_EQ(monitor->state().truth().robots.size(), 4u);
  auto update = monitor->update();
  ASSERT_TRUE(update) << update.error().message;
  EXPECT_EQ(*update, MonitorUpdate::kPartialScene);
  ASSERT_TRUE(monitor->send(trainer::play_mode(PlayMode::kPlayOn) + trainer::kick_off(Side::kLeft)));
  update = monitor->update();
  ASSERT_TRUE(update) << update.error().message;
  EXPECT_NEAR(monitor->state().game().time_s, 0.16, 1e-9);
  EXPECT_EQ(command, "(playMode PlayOn)(kickOff Left)");
  EXPECT_EQ(monitor->resyncs(), 0);
}

TEST(MonitorClient, UpdateOneAppliesOneQueuedUpdateAtATime) {
  FakeServer server([&](FakeConnection& c) {
    c.send_frame(testing::golden("monitor_header_4_agents"));
    c.send_frame(testing::golden("monitor_update_playon_0"));              // time 0.16
    c.send_frame(testing::golden("monitor_update_static_beforekickoff"));  // time 0
    (void)c.read_frame();  // hold the connection until the client is done
  });
  MonitorOptions options;
  options.connect.port = server.port();
  auto monitor = MonitorClient::open(options);
  ASSERT_TRUE(monitor) << monitor.error().message;
  std::this_thread::sleep_for(100ms);  // both updates are queued now
  ASSERT_TRUE(monitor->update_one());
  EXPECT_NEAR(monitor->state().game().time_s, 0.16, 1e-9) << "the second update is not applied yet";
  ASSERT_TRUE(monitor->update_one());
  EXPECT_EQ(monitor->state().game().time_s, 0.0);
  ASSERT_TRUE(monitor->send("(done)"));
}

TEST(MonitorClient, AStaleSceneAsksForAFullState) {
  std::string request;
  FakeServer server([&](FakeConnection& c) {
    c.send_frame(testing::golden("monitor_header_no_agents"));
    c.send_frame(testing::golden("monitor_update_playon_0"));  // four robots the client never saw
    request = c.read_frame().value_or("");
  });
  MonitorOptions options;
  options.connect.port = server.port();
  auto monitor = MonitorClient::open(options);
  ASSERT_TRUE(monitor);
  ASSERT_TRUE(monitor->update());
  EXPECT_EQ(monitor->resyncs(), 1);
  server.finish();
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(request, "(reqfullstate)");
}

}  // namespace
}  // namespace ssl::server_bridge
