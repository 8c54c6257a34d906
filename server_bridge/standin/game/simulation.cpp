#include "server_bridge/standin/game/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/logging/logging.hpp"
#include "core/text/parse_number.hpp"
#include "server_bridge/codec/sexp_parser.hpp"
#include "server_bridge/codec/sexp_writer.hpp"
#include "server_bridge/effector/action.hpp"
#include "server_bridge/standin/game/scene_graph_writer.hpp"
#include "server_bridge/standin/sense/agent_message_writer.hpp"

namespace ssl::standin {

using server_bridge::PlayMode;
using server_bridge::Side;

struct Simulation::Client {
  std::vector<AgentCommands> pending;
  int robot = -1;
  Side side = Side::kUnknown;
  int team = -1;
  int unum = 0;
  bool announce = false;  // the next GS carries unum and team, once (protocol.md 3.5)
  int queries = 0;        // perceptor queries; vision fires on every third (protocol.md 13.6)
  std::string percept;
};

struct Simulation::SceneCache {
  SceneGraphWriter writer;
};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kMaxPendingMessages = 64;  // per client and cycle; a flood beyond this is dropped

std::shared_ptr<spdlog::logger> log() { return core::logger("standin"); }

bool beam_allowed(PlayMode m) {
  return m == PlayMode::kBeforeKickOff || m == PlayMode::kGoalLeft || m == PlayMode::kGoalRight;
}

// Init slots (protocol.md 13.7): a column from (∓14.2, 9.2) down in steps of 1.2 m, wrapping
// toward the centre by 0.8 m.
Eigen::Vector3d init_slot(Side side, int index) {
  double x = -14.2;
  double y = 9.2 - 1.2 * index;
  while (y < -10) {
    y += 19.2 + 1.2;
    x += 0.8;
  }
  if (side == Side::kRight) x = -x;
  return {x, y, 0.4};
}

// The body yaw that makes a robot face `heading_rad` (0 = +x): its forward axis is +y.
double yaw_for_heading(double heading_rad) { return heading_rad - std::numbers::pi / 2; }

}  // namespace

Simulation::Simulation(SimulationOptions options)
    : options_(options), rng_(options.seed), scene_cache_(std::make_unique<SceneCache>()) {}

Simulation::~Simulation() = default;

int Simulation::add_client() {
  clients_.push_back(std::make_unique<Client>());
  return static_cast<int>(clients_.size() - 1);
}

void Simulation::remove_client(int client) {
  auto& c = clients_.at(static_cast<std::size_t>(client));
  if (!c) return;
  if (c->robot >= 0) {
    world_.remove_robot(c->robot);
    scene_changed_ = true;
  }
  if (c->team >= 0) {
    auto& unums = teams_[static_cast<std::size_t>(c->team)].unums;
    unums.erase(std::remove(unums.begin(), unums.end(), c->unum), unums.end());
  }
  c.reset();
}

int Simulation::receive(int client, std::string_view payload) {
  Client& c = *clients_.at(static_cast<std::size_t>(client));
  std::string error;
  auto commands = parse_agent_commands(payload, &error);
  if (!commands) {
    log()->warn("client {}: malformed message ignored ({})", client, error);
    return 0;
  }
  if (commands->unknown > 0) log()->debug("client {}: {} unknown effectors skipped", client, commands->unknown);
  const int syn = commands->syn;
  if (commands->scene_type) {
    // The scene is realized on receipt, so the body exists when this cycle's perceptors are
    // sampled and the first percept goes out in reply to (scene ...)(syn).
    AgentCommands scene;
    scene.scene_type = commands->scene_type;
    realize(c, scene);
    commands->scene_type.reset();
  }
  if (static_cast<int>(c.pending.size()) >= kMaxPendingMessages) {
    log()->warn("client {}: more than {} messages in one cycle, dropping", client, kMaxPendingMessages);
    return syn;
  }
  c.pending.push_back(std::move(*commands));
  return syn;
}

void Simulation::receive_trainer(std::string_view payload) { pending_trainer_.emplace_back(payload); }

bool Simulation::has_robot(int client) const {
  const auto& c = clients_.at(static_cast<std::size_t>(client));
  return c && c->robot >= 0;
}

const std::string& Simulation::percept(int client) const { return clients_.at(static_cast<std::size_t>(client))->percept; }

std::size_t Simulation::robot_count() const {
  return static_cast<std::size_t>(
      std::count_if(clients_.begin(), clients_.end(), [](const auto& c) { return c && c->robot >= 0; }));
}

Simulation::Client* Simulation::find_robot(Side side, int unum) {
  for (auto& c : clients_) {
    if (c && c->robot >= 0 && c->side == side && c->unum == unum) return c.get();
  }
  return nullptr;
}

void Simulation::set_play_mode(PlayMode mode) {
  if (mode == PlayMode::kUnknown) return;
  play_mode_ = mode;
}

void Simulation::realize(Client& c, const AgentCommands& cmd) {
  if (cmd.scene_type) {
    if (c.robot >= 0) {
      log()->warn("a second (scene ...) from the same agent is ignored");
    } else if (*cmd.scene_type < 0 || *cmd.scene_type >= server_bridge::kNaoTypeCount) {
      log()->warn("(scene ...) with unknown robot type {} ignored", *cmd.scene_type);
    } else {
      c.robot = world_.add_robot(server_bridge::nao_model(*cmd.scene_type), {0, -1, 1.5});
      scene_changed_ = true;
    }
  }
  if (cmd.init && c.robot >= 0 && c.team < 0) {
    const auto& [unum_asked, team_name] = *cmd.init;
    int team = -1;
    for (int t = 0; t < 2 && team < 0; ++t) {
      auto& slot = teams_[static_cast<std::size_t>(t)];
      if (slot.name.empty()) slot.name = team_name;  // first name seen is Left, the second Right
      if (slot.name == team_name) team = t;
    }
    if (team < 0) {
      log()->warn("init for a third team '{}' refused", team_name);
    } else {
      auto& unums = teams_[static_cast<std::size_t>(team)].unums;
      int unum = unum_asked;
      if (unum == 0) {
        for (int u = 1; u <= 11 && unum == 0; ++u) {
          if (std::find(unums.begin(), unums.end(), u) == unums.end()) unum = u;
        }
      }
      if (unum < 1 || unum > 11 || std::find(unums.begin(), unums.end(), unum) != unums.end()) {
        log()->warn("init refused: team '{}' has no free uniform number {}", team_name, unum_asked);
      } else {
        const int index = static_cast<int>(unums.size());
        unums.push_back(unum);
        c.team = team;
        c.side = team == 0 ? Side::kLeft : Side::kRight;
        c.unum = unum;
        c.announce = true;
        world_.move_robot(c.robot, init_slot(c.side, index), yaw_for_heading(c.side == Side::kLeft ? 0 : std::numbers::pi));
        world_.set_collides_with_robots(c.robot, true);
        scene_changed_ = true;
      }
    }
  }
  if (cmd.beam && c.robot >= 0 && c.side != Side::kUnknown) {
    if (!beam_allowed(play_mode_)) {
      log()->debug("beam refused in {}", server_bridge::play_mode_name(play_mode_));
    } else {
      // protocol.md 6.3 / 13.7: own-team frame, clamped to the own half, noise, mirrored.
      double x = std::clamp((*cmd.beam)[0], -15.0, 0.0);
      double y = std::clamp((*cmd.beam)[1], -10.0, 10.0);
      double rot = (*cmd.beam)[2];
      if (options_.noise) {
        std::uniform_real_distribution<double> u(-1, 1);
        x += 0.05 * u(rng_);
        y += 0.05 * u(rng_);
        rot += 10 * u(rng_);
      }
      double heading = rot * kDeg;
      if (c.side == Side::kRight) {
        x = -x;
        y = -y;
        heading += std::numbers::pi;
      }
      world_.move_robot(c.robot, {x, y, 0.4}, yaw_for_heading(heading));
    }
  }
  if (c.robot >= 0) {
    for (const auto& [joint, v] : cmd.joints) world_.command_joint(c.robot, joint, v);
  }
  if (cmd.say) {
    if (auto err = server_bridge::say_error(*cmd.say)) log()->info("say dropped: {}", *err);
  }
}

void Simulation::apply_trainer(std::string_view payload) {
  server_bridge::SexpDocument doc;
  if (auto err = doc.parse(payload)) {
    log()->warn("malformed trainer message ignored (byte {}: {})", err->offset, err->message);
    return;
  }
  using server_bridge::SexpView;
  auto vec3 = [](const SexpView& l) -> std::optional<Eigen::Vector3d> {
    const auto x = core::parse_double(l.child(1).atom());
    const auto y = core::parse_double(l.child(2).atom());
    const auto z = core::parse_double(l.child(3).atom());
    if (!x || !y || !z) return std::nullopt;
    return Eigen::Vector3d(*x, *y, *z);
  };
  auto side_of = [](std::string_view t) {
    return t == "Left" ? Side::kLeft : t == "Right" ? Side::kRight : Side::kUnknown;
  };
  for (const SexpView cmd : doc.root()) {
    const std::string_view name = cmd.head();
    if (name == "playMode") {
      const PlayMode m = server_bridge::play_mode_from_name(cmd.child(1).atom());
      if (m == PlayMode::kUnknown) log()->warn("trainer: unknown play mode '{}'", cmd.child(1).atom());
      set_play_mode(m);
    } else if (name == "kickOff") {
      const Side s = side_of(cmd.child(1).atom());
      set_play_mode(s == Side::kRight ? PlayMode::kKickOffRight : PlayMode::kKickOffLeft);
    } else if (name == "ball") {
      if (auto p = vec3(cmd.find("pos"))) world_.set_ball_position(*p);
      if (auto v = vec3(cmd.find("vel"))) world_.set_ball_velocity(*v);
    } else if (name == "agent") {
      const auto unum = core::parse_int(cmd.find("unum").child(1).atom());
      Client* c = unum ? find_robot(side_of(cmd.find("team").child(1).atom()), *unum) : nullptr;
      if (!c) {
        log()->warn("trainer: no such agent in '{}'", payload);
        continue;
      }
      if (auto p = vec3(cmd.find("pos"))) world_.translate_robot(c->robot, *p);
      const SexpView move = cmd.find("move");
      if (auto p = vec3(move)) {
        if (auto ang = core::parse_double(move.child(4).atom())) world_.move_robot(c->robot, *p, *ang * kDeg);
      }
    } else if (name == "time") {
      if (auto t = core::parse_double(cmd.child(1).atom()); t && *t >= 0) game_time_s_ = *t;
    } else if (name == "score") {
      if (auto l = core::parse_int(cmd.find("left").child(1).atom())) score_left_ = *l;
      if (auto r = core::parse_int(cmd.find("right").child(1).atom())) score_right_ = *r;
    } else if (name == "reqfullstate") {
      scene_changed_ = true;
    } else if (name == "killsim") {
      quit_requested_ = true;
    } else {
      log()->debug("trainer command '{}' ignored", name);
    }
  }
}

void Simulation::step() {
  // The real server's cycle order (SimulationServer::Cycle): sense, then act, then step. The
  // perceptors therefore describe the state after the previous step, and what an agent sends in
  // reply to percept k shows in percept k+2, as the captured traces measure.
  for (auto& c : clients_) {
    if (c && c->robot >= 0) sense(*c);
  }
  for (const auto& t : pending_trainer_) apply_trainer(t);
  pending_trainer_.clear();
  for (auto& c : clients_) {
    if (!c) continue;
    for (const auto& cmd : c->pending) realize(*c, cmd);
    c->pending.clear();
  }
  if (options_.referee && play_mode_ == PlayMode::kBeforeKickOff) {
    world_.place_ball({0, 0, kBallRadiusM});  // held at the centre until the kick-off
  }
  world_.step();
  time_s_ += kStepS;
  if (play_mode_ != PlayMode::kBeforeKickOff && play_mode_ != PlayMode::kGameOver) game_time_s_ += kStepS;
  if (options_.referee && (play_mode_ == PlayMode::kKickOffLeft || play_mode_ == PlayMode::kKickOffRight)) {
    for (auto& c : clients_) {
      if (c && c->robot >= 0 && world_.touched_ball(c->robot)) set_play_mode(PlayMode::kPlayOn);
    }
  }
}

void Simulation::sense(Client& c) {
  SenseFrame f;
  f.time_s = time_s_;
  if (c.announce) {
    f.game_state.unum = c.unum;
    f.game_state.side = c.side;
    c.announce = false;
  }
  f.game_state.score_left = score_left_;
  f.game_state.score_right = score_right_;
  f.game_state.game_time_s = game_time_s_;
  f.game_state.play_mode = play_mode_;
  f.gyro_rad_s = world_.gyro_rad_s(c.robot);
  f.accel_m_s2 = world_.accelerometer_m_s2(c.robot);
  for (std::size_t j = 0; j < server_bridge::kJointCount; ++j) {
    f.joint_angle_rad[j] = world_.joint_angle_rad(c.robot, static_cast<server_bridge::JointId>(j));
  }
  const auto& model = world_.model(c.robot);
  const auto& touch = world_.touch_sensors(c.robot);
  for (std::size_t t = 0; t < touch.size(); ++t) {
    if (!touch[t].measured) continue;
    for (std::size_t k = 0; k < server_bridge::kFootCount; ++k) {
      if (server_bridge::kFootNames[k] == model.touch_sensors[t].name) {
        f.force[k] = server_bridge::ForceResistance{touch[t].centre_m, touch[t].force_n};
      }
    }
  }
  ++c.queries;
  write_agent_message(f, c.percept);
}

SceneSnapshot Simulation::snapshot() const {
  SceneSnapshot scene;
  scene.ball_m = world_.ball_position();
  for (const auto& c : clients_) {
    if (!c || c->robot < 0) continue;
    SceneRobot r{c->side, c->unum, &world_.model(c->robot), {}};
    for (std::size_t b = 0; b < r.model->bodies.size(); ++b) r.bodies.push_back(world_.body_pose(c->robot, static_cast<int>(b)));
    scene.robots.push_back(std::move(r));
  }
  return scene;
}

std::string Simulation::monitor_header() const {
  std::string out =
      "((FieldLength 30)(FieldWidth 20)(FieldHeight 40)(GoalWidth 2.1)(GoalDepth 0.6)(GoalHeight 0.8)(BorderSize 0)"
      "(FreeKickDistance 2)(WaitBeforeKickOff 30)(AgentRadius 0.4)(BallRadius 0.042)(BallMass 0.026)"
      "(RuleGoalPauseTime 3)(RuleKickInPauseTime 1)(RuleHalfTime 300)(PassModeMinOppBallDist 1)(PassModeDuration 4)"
      "(play_modes";
  for (std::size_t i = 0; i < server_bridge::kPlayModeCount; ++i) {
    out += ' ';
    out += server_bridge::kPlayModeNames[i];
  }
  out += ")(time " + server_bridge::format_number(time_s_) + ")";
  if (!teams_[0].name.empty()) out += "(team_left " + teams_[0].name + ")";
  if (!teams_[1].name.empty()) out += "(team_right " + teams_[1].name + ")";
  out += "(half " + std::to_string(half_) + ")(score_left " + std::to_string(score_left_) + ")(score_right " +
         std::to_string(score_right_) + ")(play_mode " + std::to_string(static_cast<int>(play_mode_)) + "))";
  const SceneSnapshot scene = snapshot();
  SceneGraphWriter fresh;  // a header always carries the whole graph
  fresh.write(scene, true, out);
  return out;
}

std::string Simulation::monitor_update(bool full) {
  std::string out = "((time " + server_bridge::format_number(time_s_) + ")";
  if (reported_.play_mode != play_mode_) out += "(play_mode " + std::to_string(static_cast<int>(play_mode_)) + ")";
  if (reported_.score_left != score_left_) out += "(score_left " + std::to_string(score_left_) + ")";
  if (reported_.score_right != score_right_) out += "(score_right " + std::to_string(score_right_) + ")";
  if (reported_.half != half_) out += "(half " + std::to_string(half_) + ")";
  if (reported_.team_left != teams_[0].name && !teams_[0].name.empty()) out += "(team_left " + teams_[0].name + ")";
  if (reported_.team_right != teams_[1].name && !teams_[1].name.empty()) out += "(team_right " + teams_[1].name + ")";
  out += ')';
  reported_ = {play_mode_, score_left_, score_right_, half_, teams_[0].name, teams_[1].name};
  scene_cache_->writer.write(snapshot(), full || scene_changed_, out);
  scene_changed_ = false;
  return out;
}

}  // namespace ssl::standin
