#pragma once
// The stand-in's game: the physics world, the connected agents with their robots and teams, the
// play mode and the clock, and what each agent and monitor is told every cycle. It knows
// nothing of sockets: the server feeds it messages and sends what it produces, so the whole
// game can be stepped and tested in-process, and is deterministic for a seed.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "server_bridge/percept/play_mode.hpp"
#include "server_bridge/standin/game/agent_commands.hpp"
#include "server_bridge/standin/game/scene_graph_writer.hpp"
#include "server_bridge/standin/physics/physics_world.hpp"
#include "server_bridge/standin/rules/referee.hpp"
#include "server_bridge/standin/rules/rule_params.hpp"
#include "server_bridge/standin/rules/self_collision.hpp"
#include "server_bridge/standin/rules/team_roster.hpp"
#include "server_bridge/standin/sense/hearing_router.hpp"
#include "server_bridge/standin/sense/sense_frame.hpp"
#include "server_bridge/standin/sense/vision_sensor.hpp"

namespace ssl::standin {

struct SimulationOptions {
  std::uint64_t seed = 0;
  bool noise = true;          // vision and beam noise (protocol.md 5.1, 6.3)
  bool ground_truth = false;  // mypos / myorien / ballpos in See
  bool referee = true;        // false: hold whatever play mode the trainer sets
  bool tree_solver = true;    // false: ODE's dense LCP steps every robot (PhysicsWorld::set_tree_solver)
};

class Simulation {
 public:
  explicit Simulation(SimulationOptions options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // A client connected to the agent port; it has no robot until it sends (scene ...).
  int add_client();
  // The client's connection closed: its robot leaves the field.
  void remove_client(int client);
  // One message from a client, realized at the start of the next step. Returns the number of
  // (syn) it carried. Malformed messages are logged and ignored.
  int receive(int client, std::string_view payload);
  // Trainer commands from the monitor port, realized at the start of the next step.
  void receive_trainer(std::string_view payload);

  // One cycle: sample the perceptors, realize what arrived, step the physics, run the referee.
  void step() {
    perceive();
    advance();
  }
  // The cycle's two halves. What perceive() writes for each client is fixed before any of the
  // cycle's commands acts, so a server may send it before advance() and let the agents think
  // while the physics runs: the same bytes, earlier.
  void perceive();
  void advance();

  // What the client is told at the start of the next cycle; empty when nothing (no robot yet).
  const std::string& percept(int client) const;
  bool has_robot(int client) const;
  // A trainer (kill ...) took this client's robot off the field; the server closes it.
  bool killed(int client) const;

  // A new monitor's first message. Like every monitor message it carries the fouls recorded
  // since the last one sent to any monitor (the server's single SoccerRuleItem), so it
  // takes them from the others.
  std::string monitor_header();
  // The periodic monitor message: changed game items, new fouls, and the scene graph, whole
  // when its structure changed since the last call (or `full`), else only the transforms that
  // moved.
  std::string monitor_update(bool full);
  // The fouls recorded so far, numbered from 1 (SoccerRuleAspect::GetFouls): all that no monitor
  // message has carried yet, and of the others the most recent kKeptFouls.
  static constexpr std::size_t kKeptFouls = 4096;
  const std::deque<server_bridge::Foul>& fouls() const { return fouls_; }
  int fouls_recorded() const { return fouls_recorded_; }

  double time_s() const { return time_s_; }
  double game_time_s() const { return referee_.game_time_s(); }
  server_bridge::PlayMode play_mode() const { return referee_.play_mode(); }
  int score_left() const { return referee_.score_left(); }
  int score_right() const { return referee_.score_right(); }
  const PhysicsWorld& world() const { return world_; }
  std::size_t robot_count() const;
  bool quit_requested() const { return quit_requested_; }

 private:
  struct Client;
  struct SceneCache;
  void realize(Client& c, const AgentCommands& cmd);
  void apply_trainer(std::string_view payload);
  void sense(Client& c, const VisionWorld& seen, std::vector<server_bridge::HeardMessage> heard);
  void route_says(std::vector<std::vector<server_bridge::HeardMessage>>& heard);
  void apply(const RefereeActions& actions);
  std::vector<CommittedFoul> check_self_collisions();
  void record_fouls(const std::vector<CommittedFoul>& fouls);
  void append_new_fouls(std::string& items);
  void append_pass_mode_score_wait(std::string& items) const;
  RefereeView referee_view() const;
  VisionWorld vision_world() const;
  Client* find_robot(server_bridge::Side side, int unum);
  SceneSnapshot snapshot() const;

  SimulationOptions options_;
  RuleParams params_;
  PhysicsWorld world_;
  std::mt19937_64 rng_;
  std::vector<std::unique_ptr<Client>> clients_;  // null after removal
  TeamRoster roster_;
  Referee referee_;
  SelfCollisionRule self_collision_;
  HearingRouter hearing_;
  std::vector<SayCommand> says_;  // said in the last act phase, heard at the next sense
  std::optional<std::pair<server_bridge::Side, int>> selected_;  // the trainer's (select ...)
  std::vector<std::string> pending_trainer_;
  double time_s_ = 0;
  bool quit_requested_ = false;
  bool scene_changed_ = true;
  std::unique_ptr<SceneCache> scene_cache_;
  std::deque<server_bridge::Foul> fouls_;
  int fouls_recorded_ = 0;
  std::size_t fouls_unreported_ = 0;  // the last entries of fouls_, not yet in a monitor message
  struct Reported {
    server_bridge::PlayMode play_mode = server_bridge::PlayMode::kUnknown;
    int score_left = -1;
    int score_right = -1;
    int half = -1;
    std::string team_left, team_right;
  } reported_;
};

}  // namespace ssl::standin
