#include "server_bridge/standin/game/simulation.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

#include "core/logging/logging.hpp"
#include "core/text/parse_number.hpp"
#include "server_bridge/codec/sexp_parser.hpp"
#include "server_bridge/codec/sexp_writer.hpp"
#include "server_bridge/effector/action.hpp"
#include "server_bridge/standin/game/scene_graph_writer.hpp"
#include "server_bridge/standin/rules/beam_rule.hpp"
#include "server_bridge/standin/rules/reposition.hpp"
#include "server_bridge/standin/sense/agent_message_writer.hpp"
#include "server_bridge/standin/sense/vision_sensor.hpp"

namespace ssl::standin {

using server_bridge::PlayMode;
using server_bridge::Side;

struct Simulation::Client {
  std::vector<AgentCommands> pending;
  int robot = -1;
  int robot_type = 0;
  Side side = Side::kUnknown;
  int unum = 0;
  bool announce = false;  // the next GS carries unum and team, once (protocol.md 3.5)
  int queries = 0;        // perceptor queries; vision fires on every third (protocol.md 13.6)
  Eigen::Vector3d calibration_m = Eigen::Vector3d::Zero();  // the camera's constant error
  bool pass_requested = false;
  bool killed = false;
  std::string percept;
};

struct Simulation::SceneCache {
  SceneGraphWriter writer;
};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kMaxPendingMessages = 64;  // per client and cycle; a flood beyond this is dropped

std::shared_ptr<spdlog::logger> log() { return core::logger("standin"); }

// Robot parts a camera sees others by (protocol.md 5.1), in SeenPart order.
constexpr std::array<const char*, server_bridge::kSeenPartCount> kSeenBodies{"head", "rlowerarm", "llowerarm", "rfoot",
                                                                             "lfoot"};

RuleParams rule_params(const SimulationOptions& o) {
  RuleParams p;
  if (!o.noise) {
    p.beam_noise_xy = 0;
    p.beam_noise_angle_deg = 0;
  }
  return p;
}

}  // namespace

Simulation::Simulation(SimulationOptions options)
    : options_(options),
      params_(rule_params(options)),
      rng_(options.seed),
      referee_(params_, options.seed ^ 0x5eed, options.referee ? RefereeMode::kOn : RefereeMode::kOff),
      self_collision_(SelfCollisionParams{.step_s = params_.step_s}),
      scene_cache_(std::make_unique<SceneCache>()) {
  world_.set_tree_solver(options.tree_solver);
}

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
    self_collision_.forget(c->robot);
    scene_changed_ = true;
  }
  if (c->side != Side::kUnknown) {
    roster_.leave(c->side, c->unum, c->robot_type);
    hearing_.remove(c->side, c->unum);
  }
  c.reset();
}

int Simulation::receive(int client, std::string_view payload) {
  if (client < 0 || static_cast<std::size_t>(client) >= clients_.size() || !clients_[static_cast<std::size_t>(client)]) return 0;
  Client& c = *clients_[static_cast<std::size_t>(client)];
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

bool Simulation::killed(int client) const {
  const auto& c = clients_.at(static_cast<std::size_t>(client));
  return c && c->killed;
}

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

void Simulation::realize(Client& c, const AgentCommands& cmd) {
  if (cmd.scene_type) {
    if (c.robot >= 0) {
      log()->warn("a second (scene ...) from the same agent is ignored");
    } else if (*cmd.scene_type < 0 || *cmd.scene_type >= server_bridge::kNaoTypeCount) {
      log()->warn("(scene ...) with unknown robot type {} ignored", *cmd.scene_type);
    } else {
      c.robot = world_.add_robot(server_bridge::nao_model(*cmd.scene_type), {0, -1, 1.5});
      c.robot_type = *cmd.scene_type;
      VisionNoise noise;
      noise.enabled = options_.noise;
      c.calibration_m = draw_calibration_offset(noise, rng_);
      scene_changed_ = true;
    }
  }
  if (cmd.init && c.robot >= 0 && c.side == Side::kUnknown) {
    const auto& [unum, team] = *cmd.init;
    const InitResult r = roster_.init(team, unum, c.robot_type);
    if (!r.ok()) {
      log()->warn("init of '{}' unum {} refused (reason {})", team, unum, static_cast<int>(*r.rejection));
    } else {
      c.side = r.side;
      c.unum = r.unum;
      c.announce = true;
      world_.move_robot(c.robot, r.torso_m, r.yaw_rad);
      world_.set_collides_with_robots(c.robot, true);
      scene_changed_ = true;
    }
  }
  if (cmd.beam && c.robot >= 0) {
    const BeamRequest request{(*cmd.beam)[0], (*cmd.beam)[1], (*cmd.beam)[2]};
    if (auto placed = beam_placement(request, c.side, referee_.play_mode(), params_, rng_)) {
      world_.move_robot(c.robot, placed->torso_m, placed->yaw_rad);
    } else {
      log()->debug("beam refused in {}", server_bridge::play_mode_name(referee_.play_mode()));
    }
  }
  if (c.robot >= 0) {
    for (const auto& [joint, v] : cmd.joints) world_.command_joint(c.robot, joint, v);
  }
  if (cmd.say && c.side != Side::kUnknown) says_.push_back({c.side, c.unum, *cmd.say});
  if (cmd.pass) c.pass_requested = true;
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
      if (m == PlayMode::kUnknown) {
        log()->warn("trainer: unknown play mode '{}'", cmd.child(1).atom());
      } else {
        apply(referee_.apply(trainer::SetPlayMode{m}, referee_view()));
      }
    } else if (name == "kickOff") {
      apply(referee_.apply(trainer::KickOff{side_of(cmd.child(1).atom())}, referee_view()));
    } else if (name == "dropBall") {
      apply(referee_.apply(trainer::DropBall{}, referee_view()));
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
      if (auto t = core::parse_double(cmd.child(1).atom()); t && *t >= 0) {
        apply(referee_.apply(trainer::SetTime{*t}, referee_view()));
      }
    } else if (name == "score") {
      const auto l = core::parse_int(cmd.find("left").child(1).atom());
      const auto r = core::parse_int(cmd.find("right").child(1).atom());
      apply(referee_.apply(trainer::SetScore{l.value_or(referee_.score_left()), r.value_or(referee_.score_right())},
                           referee_view()));
    } else if (name == "select" || name == "kill" || name == "repos") {
      // The robot named by (unum N)(team T), or else the selected one (protocol.md 10).
      std::optional<std::pair<Side, int>> who;
      if (const auto unum = core::parse_int(cmd.find("unum").child(1).atom())) {
        who = std::make_pair(side_of(cmd.find("team").child(1).atom()), *unum);
      }
      if (name == "select") {
        if (!who) {
          // (select) cycles to the next robot in joining order.
          std::vector<std::pair<Side, int>> order;
          for (const auto& c : clients_) {
            if (c && c->robot >= 0 && c->side != Side::kUnknown) order.emplace_back(c->side, c->unum);
          }
          auto at = selected_ ? std::find(order.begin(), order.end(), *selected_) : order.end();
          selected_ = order.empty() ? std::nullopt
                      : (at == order.end() || at + 1 == order.end()) ? std::optional(order.front())
                                                                     : std::optional(*(at + 1));
        } else {
          selected_ = who->second < 0 ? std::nullopt : who;
        }
        continue;
      }
      if (!who) who = selected_;
      Client* c = who ? find_robot(who->first, who->second) : nullptr;
      if (!c) {
        log()->warn("trainer: no such agent in '{}'", payload);
        continue;
      }
      if (name == "kill") {
        c->killed = true;  // the server closes the connection, and the robot leaves with it
      } else {
        world_.translate_robot(c->robot, reposition_outside_position(c->side, c->unum, world_.ball_position().y(), params_));
      }
    } else if (name == "reqfullstate") {
      scene_changed_ = true;
    } else if (name == "killsim") {
      quit_requested_ = true;
    } else {
      log()->debug("trainer command '{}' ignored", name);
    }
  }
}

// The real server's cycle order (SimulationServer::Cycle): sense, then act, then step. The
// perceptors therefore describe the state after the previous step, and what an agent sends in
// reply to percept k shows in percept k+2, as the captured traces measure.
void Simulation::perceive() {
  std::vector<std::vector<server_bridge::HeardMessage>> heard;
  route_says(heard);
  const VisionWorld seen = vision_world();
  for (std::size_t i = 0; i < clients_.size(); ++i) {
    auto& c = clients_[i];
    if (c && c->robot >= 0) sense(*c, seen, std::move(heard[i]));
  }
}

void Simulation::advance() {
  const PlayMode before = referee_.play_mode();
  for (const auto& t : pending_trainer_) apply_trainer(t);
  pending_trainer_.clear();
  for (auto& c : clients_) {
    if (!c) continue;
    for (const auto& cmd : c->pending) realize(*c, cmd);
    c->pending.clear();
  }
  world_.step();
  for (const int robot : world_.robots_restored_last_step())
    log()->warn(
        "robot {}: the physics solver failed at {:.2f} s; robot put back where the step found it, at rest",
        robot, time_s_);
  time_s_ += kStepS;
  const RefereeActions actions = referee_.step(referee_view());
  apply(actions);
  // The rule aspect records self-collision fouls before the ones its foul pass enforces.
  record_fouls(check_self_collisions());
  record_fouls(actions.fouls);
  if (referee_.play_mode() != before) {
    log()->info("{} at {:.2f} s, score {}:{}", server_bridge::play_mode_name(referee_.play_mode()), referee_.game_time_s(),
                referee_.score_left(), referee_.score_right());
  }
  for (auto& c : clients_) {
    if (c) c->pass_requested = false;
  }
}

void Simulation::record_fouls(const std::vector<CommittedFoul>& fouls) {
  for (const CommittedFoul& f : fouls) {
    fouls_.push_back({++fouls_recorded_, f.type, f.side, f.unum});
    ++fouls_unreported_;
    log()->debug("foul {}: {} by {} {}", fouls_recorded_, server_bridge::foul_type_name(f.type),
                 f.side == Side::kLeft ? "left" : "right", f.unum);
  }
  while (fouls_.size() > kKeptFouls && fouls_.size() > fouls_unreported_) fouls_.pop_front();
}

// (pass_mode_score_wait_left s) and _right while a team may not score after its pass mode; the
// server prints the float with a stream's default six significant digits.
void Simulation::append_pass_mode_score_wait(std::string& items) const {
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const auto wait = referee_.pass_mode_score_wait_s(side);
    if (!wait) continue;
    std::array<char, 32> text{};
    const auto r = std::to_chars(text.data(), text.data() + text.size(), static_cast<double>(static_cast<float>(*wait)),
                                 std::chars_format::general, 6);
    items += side == Side::kLeft ? "(pass_mode_score_wait_left " : "(pass_mode_score_wait_right ";
    items.append(text.data(), r.ptr);
    items += ')';
  }
}

// (foul index type team unum) for each foul no monitor message has carried yet.
void Simulation::append_new_fouls(std::string& items) {
  for (auto f = fouls_.end() - static_cast<std::ptrdiff_t>(fouls_unreported_); f != fouls_.end(); ++f) {
    items += "(foul " + std::to_string(f->index) + ' ' + std::to_string(static_cast<int>(f->type)) + ' ' +
             std::to_string(server_bridge::team_index(f->side)) + ' ' + std::to_string(f->unum) + ')';
  }
  fouls_unreported_ = 0;
}

// The rule aspect's self-collision pass runs after the play-mode update of the same cycle, so
// it sees this cycle's pause flag and game time; freezes act on the commands of the next cycle.
// A hit that froze anything is a foul of the robot's (left team's first).
std::vector<CommittedFoul> Simulation::check_self_collisions() {
  std::vector<SelfCollisionRobot> robots;
  for (const auto& c : clients_) {
    // Only agents with a team are checked (GetAgentStates by team).
    if (!c || c->robot < 0 || c->side == Side::kUnknown) continue;
    const auto& model = world_.model(c->robot);
    SelfCollisionRobot r{c->robot, &model, {}, {}};
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      const BodyPose p = world_.body_pose(c->robot, static_cast<int>(b));
      r.body_centres_m.push_back(p.position_m);
      r.body_rotations.push_back(p.rotation);
    }
    robots.push_back(std::move(r));
  }
  // Without the referee the pause flag is never updated; the modes that pause the real game
  // stand for it, so that skills trained in a held PlayOn still meet the freeze.
  const bool paused = options_.referee ? referee_.paused() : beam_allowed(referee_.play_mode());
  const SelfCollisionEvents events = self_collision_.step(robots, referee_.game_time_s(), paused);
  for (const auto& hit : events.hits) {
    const auto& bodies = world_.model(hit.robot).bodies;
    log()->debug("self-collision of robot {} at {:.2f} s: {} with {}, {} effectors frozen", hit.robot,
                 referee_.game_time_s(), bodies[static_cast<std::size_t>(hit.body_a)].name,
                 bodies[static_cast<std::size_t>(hit.body_b)].name, hit.frozen.size());
  }
  for (const auto& change : events.changes) {
    if (!change.frozen) {
      log()->debug("robot {}: {} released at {:.2f} s", change.robot, server_bridge::effector_name(change.joint),
                   referee_.game_time_s());
    }
    world_.set_frozen(change.robot, change.joint, change.frozen);
  }
  std::vector<CommittedFoul> fouls;
  for (const Side side : {Side::kLeft, Side::kRight}) {
    for (const auto& hit : events.hits) {
      if (hit.frozen.empty()) continue;
      for (const auto& c : clients_) {
        if (c && c->robot == hit.robot && c->side == side) fouls.push_back({FoulType::kSelfCollision, side, c->unum});
      }
    }
  }
  return fouls;
}

// What was said in the last act phase reaches the listeners (protocol.md 7).
void Simulation::route_says(std::vector<std::vector<server_bridge::HeardMessage>>& heard) {
  heard.assign(clients_.size(), {});
  std::vector<HearingAgent> listeners;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < clients_.size(); ++i) {
    const auto& c = clients_[i];
    if (!c || c->robot < 0 || c->side == Side::kUnknown) continue;
    listeners.push_back({c->side, c->unum, roster_.team_name(c->side), world_.torso_pose(c->robot).position_m});
    index.push_back(i);
  }
  const auto routed = hearing_.step(listeners, says_, referee_.game_time_s());
  for (std::size_t k = 0; k < index.size(); ++k) heard[index[k]] = routed.heard[k];
  for (std::size_t k = 0; k < says_.size(); ++k) {
    if (routed.verdicts[k] != SayVerdict::kAccepted) log()->info("say '{}' dropped", says_[k].text);
  }
  says_.clear();
}

VisionWorld Simulation::vision_world() const {
  VisionWorld w;
  w.ball_m = world_.ball_position();
  for (const auto& c : clients_) {
    if (!c || c->robot < 0) continue;
    VisibleRobot r;
    if (c->side != Side::kUnknown) {
      r.team = roster_.team_name(c->side);
      r.unum = c->unum;
    }
    const auto& model = world_.model(c->robot);
    for (std::size_t p = 0; p < server_bridge::kSeenPartCount; ++p) {
      const int body = model.body_index(kSeenBodies[p]);
      if (body >= 0) r.parts_m[p] = world_.body_pose(c->robot, body).position_m;
    }
    w.robots.push_back(std::move(r));
  }
  return w;
}

RefereeView Simulation::referee_view() const {
  RefereeView v;
  v.ball_m = world_.ball_position();
  v.ball_velocity_m_s = world_.ball_velocity();
  // The left GoalBox's recorder is asked first (BallStateAspect::UpdateGoalState).
  v.ball_in_goal_box = world_.ball_in_goal_box(0) ? Side::kLeft : world_.ball_in_goal_box(1) ? Side::kRight : Side::kUnknown;
  std::vector<const Client*> by_robot;
  for (const auto& c : clients_) {
    if (!c || c->robot < 0) continue;
    if (by_robot.size() <= static_cast<std::size_t>(c->robot)) by_robot.resize(static_cast<std::size_t>(c->robot) + 1, nullptr);
    by_robot[static_cast<std::size_t>(c->robot)] = c.get();
  }
  for (const RobotContactPoint& k : world_.robot_contacts()) {
    const auto owner = [&](int robot) -> const Client* {
      return robot >= 0 && static_cast<std::size_t>(robot) < by_robot.size() ? by_robot[static_cast<std::size_t>(robot)] : nullptr;
    };
    const Client* a = owner(k.robot_a);
    const Client* b = owner(k.robot_b);
    if (!a || !b || a->side == Side::kUnknown || b->side == Side::kUnknown) continue;
    v.robot_contacts.push_back({a->side, a->unum, b->side, b->unum, k.point_m, k.handlers});
  }
  for (const auto& c : clients_) {
    if (!c || c->robot < 0) continue;
    ++v.agent_count;
    if (c->side == Side::kUnknown) continue;
    RobotView r;
    r.side = c->side;
    r.unum = c->unum;
    r.torso_m = world_.torso_pose(c->robot).position_m;
    // The colliders' bounding box (GetAgentBoundingBox) and its footprint (GetAgentBoundingRect).
    r.box_m = world_.collider_bounds(c->robot);
    r.bounds_m = Eigen::AlignedBox2d(r.box_m.min().head<2>(), r.box_m.max().head<2>());
    r.velocity_m_s = world_.torso_velocity_m_s(c->robot);
    r.touches_ball = world_.touched_ball(c->robot);
    v.robots.push_back(r);
    if (c->pass_requested) v.pass_requests.push_back({c->side, c->unum});
  }
  return v;
}

void Simulation::apply(const RefereeActions& actions) {
  if (actions.move_ball_m) world_.place_ball(*actions.move_ball_m);
  for (const auto& m : actions.move_robots) {
    if (Client* c = find_robot(m.side, m.unum)) world_.translate_robot(c->robot, m.torso_m);
  }
}

void Simulation::sense(Client& c, const VisionWorld& seen, std::vector<server_bridge::HeardMessage> heard) {
  SenseFrame f;
  f.time_s = time_s_;
  if (c.announce) {
    f.game_state.unum = c.unum;
    f.game_state.side = c.side;
    c.announce = false;
  }
  f.game_state.score_left = referee_.score_left();
  f.game_state.score_right = referee_.score_right();
  f.game_state.game_time_s = referee_.game_time_s();
  f.game_state.play_mode = referee_.play_mode();
  f.heard = std::move(heard);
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
  // The vision perceptor's interval is 3; its counter starts at 1 on the first query.
  if (++c.queries % 3 == 0) {
    const BodyPose head = world_.body_pose(c.robot, model.camera_body);
    Camera camera;
    camera.pose.linear() = head.rotation;
    camera.pose.translation() = head.position_m;
    camera.side = c.side == Side::kRight ? Side::kRight : Side::kLeft;
    camera.calibration_offset_m = c.calibration_m;
    VisionOptions o;
    o.noise.enabled = options_.noise;
    o.sense_my_position = o.sense_my_orientation = o.sense_ball_position = options_.ground_truth;
    f.vision = sense_vision(camera, seen, o, rng_);
  }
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

std::string Simulation::monitor_header() {
  std::string out =
      "((FieldLength 30)(FieldWidth 20)(FieldHeight 40)(GoalWidth 2.1)(GoalDepth 0.6)(GoalHeight 0.8)(BorderSize 0)"
      "(FreeKickDistance 2)(WaitBeforeKickOff 30)(AgentRadius 0.4)(BallRadius 0.042)(BallMass 0.026)"
      "(RuleGoalPauseTime 3)(RuleKickInPauseTime 1)(RuleHalfTime 300)(PassModeMinOppBallDist 1)(PassModeDuration 4)"
      "(play_modes";
  for (std::size_t i = 0; i < server_bridge::kPlayModeCount; ++i) {
    out += ' ';
    out += server_bridge::kPlayModeNames[i];
  }
  // The game time, not the simulation's: the real server's header and updates carry the clock
  // of the agents' GS, which stands still in BeforeKickOff (docs/standin_monitor.md).
  out += ")(time ";
  server_bridge::append_general(out, referee_.game_time_s());
  out += ')';
  const std::string& left = roster_.team_name(Side::kLeft);
  const std::string& right = roster_.team_name(Side::kRight);
  if (!left.empty()) out += "(team_left " + left + ")";
  if (!right.empty()) out += "(team_right " + right + ")";
  out += "(half " + std::to_string(referee_.half()) + ")(score_left " + std::to_string(referee_.score_left()) +
         ")(score_right " + std::to_string(referee_.score_right()) + ")(play_mode " +
         std::to_string(static_cast<int>(referee_.play_mode())) + ")";
  append_pass_mode_score_wait(out);
  append_new_fouls(out);
  out += ')';
  const SceneSnapshot scene = snapshot();
  SceneGraphWriter fresh;  // a header always carries the whole graph
  fresh.write(scene, true, out);
  return out;
}

std::string Simulation::monitor_update(bool full) {
  std::string out = "((time ";
  server_bridge::append_general(out, referee_.game_time_s());  // "0", "0.16": the real server's %g
  out += ')';
  const PlayMode mode = referee_.play_mode();
  const std::string& left = roster_.team_name(Side::kLeft);
  const std::string& right = roster_.team_name(Side::kRight);
  // GameStateItem's order: team names once known, then half, scores and play mode when changed.
  if (reported_.team_left != left && !left.empty()) out += "(team_left " + left + ")";
  if (reported_.team_right != right && !right.empty()) out += "(team_right " + right + ")";
  if (reported_.half != referee_.half()) out += "(half " + std::to_string(referee_.half()) + ")";
  if (reported_.score_left != referee_.score_left()) out += "(score_left " + std::to_string(referee_.score_left()) + ")";
  if (reported_.score_right != referee_.score_right()) out += "(score_right " + std::to_string(referee_.score_right()) + ")";
  if (reported_.play_mode != mode) out += "(play_mode " + std::to_string(static_cast<int>(mode)) + ")";
  append_pass_mode_score_wait(out);
  append_new_fouls(out);
  out += ')';
  reported_ = {mode, referee_.score_left(), referee_.score_right(), referee_.half(), left, right};
  scene_cache_->writer.write(snapshot(), full || scene_changed_, out);
  scene_changed_ = false;
  return out;
}

}  // namespace ssl::standin
