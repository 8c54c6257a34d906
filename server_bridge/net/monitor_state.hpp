#pragma once
// What a monitor connection learns (protocol.md 10): the field parameters and play-mode list of
// the header, the game state, and ground truth (ball, robots) from the scene graph. The graph
// comes whole in the header and whenever its structure changes (RSG), and as partial updates
// (RDS) in between that carry the same nodes in the same order, each with a new transform only
// if it moved; this class keeps the tree and applies both.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/expected.hpp"
#include "server_bridge/codec/sexp_parser.hpp"
#include "server_bridge/net/foul.hpp"
#include "server_bridge/percept/play_mode.hpp"

namespace ssl::server_bridge {

struct MonitorGameState {
  // The game time, as in the agents' GS (t ...): it stands still in BeforeKickOff and GameOver
  // and jumps on a trainer (time ...), so it is no clock for "a new update" or rates; see
  // MonitorState::updates().
  double time_s = 0;
  int half = 1;
  int score_left = 0;
  int score_right = 0;
  PlayMode play_mode = PlayMode::kUnknown;
  std::string team_left;
  std::string team_right;
};

struct RobotTruth {
  Side side = Side::kUnknown;
  int unum = 0;
  int robot_type = -1;               // from the torso mesh name
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d torso_rotation = Eigen::Matrix3d::Identity();  // robot frame (+y forward) to world
  double heading_rad = 0;            // where the robot's forward axis points, 0 = +x
  Eigen::Vector3d head_m = Eigen::Vector3d::Zero();
  double uprightness = 1;            // z of the torso's up axis: 1 upright, 0 lying
};

struct GroundTruth {
  std::optional<Eigen::Vector3d> ball_m;
  std::vector<RobotTruth> robots;  // in scene order
};

enum class MonitorUpdate { kHeader, kFullScene, kPartialScene, kGameStateOnly };

class MonitorState {
 public:
  // Applies one monitor message. An error (malformed text, a partial update that does not
  // match the tree) leaves the previous state but for updates(); the client should then ask
  // for a full state.
  core::Expected<MonitorUpdate, std::string> apply(std::string_view payload);

  bool has_header() const { return has_header_; }
  bool has_scene() const { return !nodes_.empty(); }
  const std::map<std::string, double, std::less<>>& parameters() const { return parameters_; }
  std::optional<double> parameter(std::string_view name) const;
  const std::vector<std::string>& play_modes() const { return play_modes_; }
  const MonitorGameState& game() const { return game_; }
  // The messages received since the header. The server sends one every monitor step, 0.04 s of
  // simulation time (protocol.md 10), whatever the play mode: a clock that always advances and
  // that every server provides alike, where the game time may stand still. A message that did
  // not apply counts too, as the server's step happened all the same. sim_time_estimate_s() is
  // the simulation time since the header, in whole monitor steps.
  static constexpr double kUpdatePeriod_s = 0.04;
  long updates() const { return updates_; }
  double sim_time_estimate_s() const { return static_cast<double>(updates_) * kUpdatePeriod_s; }
  const GroundTruth& truth() const { return truth_; }
  // The (foul ...) items received, in order (each foul is sent once, by the next message): the
  // most recent kMaxKeptFouls or more, as a long-running client keeps only those.
  static constexpr std::size_t kMaxKeptFouls = 4096;
  const std::vector<Foul>& fouls() const { return fouls_; }
  int unknown_items() const { return unknown_items_; }

 private:
  struct Node {
    int parent = -1;
    int depth = 0;
    bool transform = false;  // a TRF node
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    std::string mesh;       // StaticMesh "load" argument
    std::string materials;  // resetMaterials arguments
  };

  core::Expected<MonitorUpdate, std::string> read(std::string_view payload);
  void apply_game_items(const SexpView& items);
  std::optional<std::string> read_full(const SexpView& graph);
  std::optional<std::string> read_partial(const SexpView& graph);
  void compute_truth();

  bool has_header_ = false;
  std::map<std::string, double, std::less<>> parameters_;
  std::vector<std::string> play_modes_;
  MonitorGameState game_;
  long updates_ = 0;
  std::vector<Node> nodes_;  // depth-first order
  GroundTruth truth_;
  std::vector<Foul> fouls_;
  int unknown_items_ = 0;
  SexpDocument doc_;
};

}  // namespace ssl::server_bridge
