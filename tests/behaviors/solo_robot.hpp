#pragma once
// One robot of ours on an in-process stand-in in sync mode, with a trainer connection for
// setting up scenes and reading ground truth (tests and benchmarks only: the agent itself never
// sees it).
#include <array>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "behaviors/motion/joint_targets.hpp"
#include "behaviors/player/player.hpp"
#include "server_bridge/effector/action.hpp"
#include "server_bridge/net/agent_connection.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"
#include "server_bridge/standin/server/standin_server.hpp"

namespace ssl::behaviors::testing {

class InProcessServer {
 public:
  explicit InProcessServer(standin::SimulationOptions sim = {}) {
    standin::ServerOptions o;
    o.sync = true;
    o.real_time = false;
    o.agent_port = 0;
    o.monitor_port = 0;
    server_ = std::make_unique<standin::StandinServer>(o, sim);
    thread_ = std::thread([this] { server_->run(stop_); });
  }
  ~InProcessServer() {
    stop_ = true;
    thread_.join();
  }
  std::uint16_t agent_port() const { return server_->agent_port(); }
  std::uint16_t monitor_port() const { return server_->monitor_port(); }
  const standin::StandinServer& server() const { return *server_; }

 private:
  std::unique_ptr<standin::StandinServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The hetero types of the two teams of a game, by unum - 1: the CI game's 3 v 3 mix, and
// agent/start.sh's 11 (TYPES there), which the league's quotas accept.
inline std::vector<std::vector<int>> ci_game_types() { return {{0, 1, 2}, {3, 4, 0}}; }
inline std::vector<std::vector<int>> full_team_types() {
  return std::vector<std::vector<int>>(2, {0, 0, 0, 0, 0, 1, 1, 2, 2, 3, 4});
}

inline standin::SimulationOptions quiet_sim() {
  standin::SimulationOptions s;
  s.referee = false;  // the play mode stays what the trainer sets
  return s;
}

class SoloRobot {
 public:
  // SSL_SKILLS_DIR=dir loads dir/skills_typeN.xml instead of the shipped parameters (tuning).
  static const SkillParams& params_for(int type) {
    static std::array<std::optional<SkillParams>, 5> loaded;
    const char* dir = std::getenv("SSL_SKILLS_DIR");
    if (!dir) return default_skill_params(type);
    auto& p = loaded[static_cast<std::size_t>(type)];
    if (!p) p = load_skill_params(std::string(dir) + "/skills_type" + std::to_string(type) + ".xml");
    return *p;
  }
  // `params`, when given, is what the player plays by instead (it must outlive the robot).
  SoloRobot(int type, Decider decide, standin::SimulationOptions sim = quiet_sim(),
            agent::CommLayout comm = {}, const SkillParams* params = nullptr)
      : server_(sim),
        type_(type),
        player_(type, "Solo", params ? *params : params_for(type), std::move(decide), comm) {
    server_bridge::AgentOptions o;
    o.connect.port = server_.agent_port();
    o.sync_mode = true;
    auto c = server_bridge::AgentConnection::open(o);
    if (!c) throw std::runtime_error(c.error().message);
    connection_.emplace(std::move(*c));
    auto h = server_bridge::handshake(*connection_, {type, 1, "Solo", std::chrono::milliseconds(5000)}, decoder_);
    if (!h) throw std::runtime_error(h.error().message);
    percept_ = h->percept;
    server_bridge::MonitorOptions mo;
    mo.connect.port = server_.monitor_port();
    auto m = server_bridge::MonitorClient::open(mo);
    if (!m) throw std::runtime_error(m.error().message);
    monitor_.emplace(std::move(*m));
  }

  // Runs one cycle: the player's own action, or `raw` instead (the player still perceives).
  void cycle(const std::optional<server_bridge::Action>& raw = std::nullopt) {
    server_bridge::Action a = player_.think(percept_);
    if (raw) a = *raw;
    send_and_receive(a);
  }
  // Runs one cycle with the action `make` returns after the player has perceived this cycle's
  // message: a tuner driving the joints from the world model sees what the player's own
  // skills see. (A raw action made before cycle() is a cycle behind: its P control reads the
  // joint angles and tilt of the message before, which the skills never do.)
  template <class Make>
  void cycle_with(Make&& make) {
    player_.think(percept_);
    send_and_receive(make());
  }
  // cycle_with for joint targets: `make_targets` (after the player has perceived the cycle)
  // tracked by the controller `gains`, as the player's skills are.
  template <class MakeTargets>
  void cycle_tracked(MakeTargets&& make_targets, const ControlGains& gains, ControlHistory& history) {
    cycle_with([&] {
      const JointTargets t = make_targets();
      server_bridge::Action a;
      write_commands(track(t, player_.world().self.joints, player_.model(), gains, history), player_.model(),
                     a);
      return a;
    });
  }
  void run(int cycles) {
    for (int i = 0; i < cycles; ++i) cycle();
  }
  // A trainer command, realized at the start of the next step.
  void trainer(const std::string& cmd) {
    if (!monitor_->send(cmd)) throw std::runtime_error("trainer send failed");
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    cycle();
  }
  server_bridge::RobotTruth truth() {
    drain_monitor();
    const auto& robots = monitor_->state().truth().robots;
    if (robots.empty()) throw std::runtime_error("no robot in the monitor's scene");
    return robots[0];
  }
  std::optional<Eigen::Vector3d> ball_truth() {
    truth();
    return monitor_->state().truth().ball_m;
  }
  // Places the robot upright at (x, y) facing `heading` and lets it settle in the stand pose.
  void place(double x, double y, double heading_rad, double torso_z = 0.4) {
    trainer(server_bridge::trainer::agent_move(1, server_bridge::Side::kLeft, {x, y, torso_z}, heading_rad));
  }
  Player& player() { return player_; }
  int type() const { return type_; }
  server_bridge::MonitorClient& monitor() { return *monitor_; }
  const server_bridge::Action& last_action() const { return last_action_; }

 private:
  void send_and_receive(const server_bridge::Action& a) {
    last_action_ = a;
    std::string msg;
    auto r = server_bridge::encode_action(a, player_.model(), true, msg);
    if (!r) throw std::runtime_error(r.error());
    if (!connection_->send(msg)) throw std::runtime_error("send failed");
    auto c = connection_->receive_cycle();
    if (!c) throw std::runtime_error(c.error().message);
    if (auto err = decoder_.decode(c->payload, percept_)) throw std::runtime_error(err->message);
    // Read every cycle, so that the server's monitor writes never back up: the update of the
    // step before this percept is then always here, and truth() is never behind.
    drain_monitor();
  }
  void drain_monitor() {
    auto p = monitor_->poll();
    if (!p) throw std::runtime_error(p.error().message);
  }

  InProcessServer server_;
  int type_;
  Player player_;
  std::optional<server_bridge::AgentConnection> connection_;
  server_bridge::PerceptDecoder decoder_;
  server_bridge::Percept percept_;
  server_bridge::Action last_action_;
  std::optional<server_bridge::MonitorClient> monitor_;
};

}  // namespace ssl::behaviors::testing
