#pragma once
// The in-process side of one match on one sync-mode server: every robot (learning players and
// scripted opponents alike) is an agent connection running the agent's own pipeline
// (behaviors::Player: world model, decision, behaviours), and one monitor connection reads the
// ground truth and sends the trainer commands. A cycle is lock-step: every robot receives its
// percept, thinks and answers with (syn), so the server advances exactly one 20 ms step.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/field/pose2.hpp"
#include "behaviors/player/player.hpp"
#include "core/expected.hpp"
#include "server_bridge/net/agent_connection.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "ssl_gym/pool/port_pair.hpp"

namespace ssl::gym {

struct RobotSpec {
  std::string team;
  int unum = 1;
  int type = 0;
  behaviors::Decider decide;
};

struct SessionOptions {
  std::chrono::milliseconds receive_timeout{2000};  // a server silent this long has failed
  std::chrono::milliseconds join_timeout{10000};
};

class MatchSession {
 public:
  // Connects every robot and the monitor and completes every handshake together (a sync-mode
  // server waits for each robot's (syn) once it has one, so the robots join in one lock-step
  // loop rather than one after another). An error says which robot and what failed.
  static core::Expected<std::unique_ptr<MatchSession>, std::string> open(PortPair ports, std::vector<RobotSpec> robots,
                                                                         SessionOptions options = {});

  // One lock-step cycle. `trainer` (trainer commands, may be empty) goes out before the robots'
  // answers so the server applies it at the start of the step they release. An error means
  // the match is broken (a connection closed or timed out).
  core::Expected<core::Ok, std::string> cycle(const std::string& trainer = {});

  int size() const { return static_cast<int>(robots_.size()); }
  behaviors::Player& player(int i) { return *robots_[static_cast<std::size_t>(i)].player; }
  const behaviors::Player& player(int i) const { return *robots_[static_cast<std::size_t>(i)].player; }
  server_bridge::Side side(int i) const { return robots_[static_cast<std::size_t>(i)].side; }
  int unum(int i) const { return robots_[static_cast<std::size_t>(i)].unum; }
  const server_bridge::MonitorState& monitor() const { return monitor_->state(); }
  std::uint64_t cycles() const { return cycles_; }

  // Closes robot i's connection as a network fault would (the fault tests).
  void drop_connection(int i);

 private:
  enum class Phase { kScene, kInit, kPlaying };
  struct Robot {
    RobotSpec spec;
    std::optional<server_bridge::AgentConnection> connection;
    server_bridge::PerceptDecoder decoder;
    server_bridge::Percept percept;
    server_bridge::Percept skipped_percept;  // the messages skipped behind the newest, for what they said
    std::unique_ptr<behaviors::Player> player;
    Phase phase = Phase::kScene;
    int unum = 0;
    server_bridge::Side side = server_bridge::Side::kUnknown;
    std::string message;
  };
  MatchSession() = default;
  core::Expected<core::Ok, std::string> receive(Robot& r);
  core::Expected<core::Ok, std::string> answer(Robot& r);

  std::vector<Robot> robots_;
  std::optional<server_bridge::MonitorClient> monitor_;
  std::uint64_t cycles_ = 0;
};

// The pose of a robot in its own team frame (protocol.md 6.3: the right team's x and y are
// mirrored) from a global pose, and the reverse is the same map.
agent::Pose2 to_team_frame(const agent::Pose2& global, server_bridge::Side side);

}  // namespace ssl::gym
