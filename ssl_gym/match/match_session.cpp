#include "ssl_gym/match/match_session.hpp"

#include <cmath>
#include <numbers>

#include "behaviors/motion/skill_params.hpp"
#include "server_bridge/effector/action.hpp"

namespace ssl::gym {

namespace {

std::string robot_name(const RobotSpec& s) { return s.team + " " + std::to_string(s.unum); }

}  // namespace

agent::Pose2 to_team_frame(const agent::Pose2& global, server_bridge::Side side) {
  if (side != server_bridge::Side::kRight) return global;
  return {-global.position, std::remainder(global.heading_rad + std::numbers::pi, 2 * std::numbers::pi)};
}

core::Expected<std::unique_ptr<MatchSession>, std::string> MatchSession::open(PortPair ports,
                                                                             std::vector<RobotSpec> robots,
                                                                             SessionOptions options) {
  std::unique_ptr<MatchSession> s(new MatchSession());
  server_bridge::MonitorOptions mo;
  mo.connect.port = ports.monitor;
  mo.receive_timeout = options.receive_timeout;
  auto monitor = server_bridge::MonitorClient::open(mo);
  if (!monitor) return core::Unexpected{"monitor: " + monitor.error().message};
  s->monitor_.emplace(std::move(*monitor));

  s->robots_.resize(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    Robot& r = s->robots_[i];
    r.spec = std::move(robots[i]);
    r.player = std::make_unique<behaviors::Player>(r.spec.type, r.spec.team, behaviors::default_skill_params(r.spec.type),
                                                   r.spec.decide);
    server_bridge::AgentOptions ao;
    ao.connect.port = ports.agent;
    ao.sync_mode = true;
    ao.receive_timeout = options.receive_timeout;
    auto c = server_bridge::AgentConnection::open(ao);
    if (!c) return core::Unexpected{robot_name(r.spec) + ": connect: " + c.error().message};
    r.connection.emplace(std::move(*c));
    server_bridge::Action scene;
    scene.scene_type = r.spec.type;
    if (auto e = server_bridge::encode_action(scene, r.player->model(), true, r.message); !e) {
      return core::Unexpected{robot_name(r.spec) + ": " + e.error()};
    }
    if (auto sent = r.connection->send(r.message); !sent) {
      return core::Unexpected{robot_name(r.spec) + ": send scene: " + sent.error().message};
    }
  }
  // protocol.md 3: scene, a percept, init, then the GS that carries unum and side a few cycles
  // later; every robot answers every percept meanwhile, or the server waits for it.
  const auto deadline = std::chrono::steady_clock::now() + options.join_timeout;
  auto all_playing = [&] {
    for (const auto& r : s->robots_)
      if (r.phase != Phase::kPlaying) return false;
    return true;
  };
  while (!all_playing()) {
    if (std::chrono::steady_clock::now() > deadline) {
      for (const auto& r : s->robots_) {
        if (r.phase != Phase::kPlaying) {
          return core::Unexpected{robot_name(r.spec) + ": not given a uniform number within " +
                                  std::to_string(options.join_timeout.count()) + " ms"};
        }
      }
    }
    if (auto c = s->cycle(); !c) return core::Unexpected{"joining: " + c.error()};
  }
  return s;
}

core::Expected<core::Ok, std::string> MatchSession::receive(Robot& r) {
  auto c = r.connection->receive_cycle();
  if (!c) return core::Unexpected{robot_name(r.spec) + ": receive: " + c.error().message};
  // An undecodable percept is a server fault for a training match: nothing would be learned
  // from a cycle the player cannot see.
  if (auto err = server_bridge::decode_cycle(*c, r.decoder, r.percept, r.skipped_percept)) {
    return core::Unexpected{robot_name(r.spec) + ": undecodable percept: " + err->message};
  }
  if (r.phase == Phase::kInit) {
    const auto& gs = r.percept.game_state;
    if (gs && gs->unum && gs->side != server_bridge::Side::kUnknown) {
      r.unum = *gs->unum;
      r.side = gs->side;
      r.phase = Phase::kPlaying;
    }
  }
  return core::Ok{};
}

core::Expected<core::Ok, std::string> MatchSession::answer(Robot& r) {
  server_bridge::Action action;
  if (r.phase == Phase::kScene) {
    action.init = server_bridge::InitRequest{r.spec.unum, r.spec.team};
    r.phase = Phase::kInit;
  } else {
    // The world model sees every percept from the first one (the GS with the unum included);
    // the player acts only once it is in the game.
    const server_bridge::Action thought = r.player->think(r.percept);
    if (r.phase == Phase::kPlaying) action = thought;
  }
  if (auto e = server_bridge::encode_action(action, r.player->model(), true, r.message); !e) {
    // A cycle the encoder refuses (a say it would drop) still owes the server its (syn).
    if (auto safe = server_bridge::encode_action(r.player->safe_action(), r.player->model(), true, r.message); !safe) {
      r.message = "(syn)";
    }
  }
  if (auto sent = r.connection->send(r.message); !sent) {
    return core::Unexpected{robot_name(r.spec) + ": send: " + sent.error().message};
  }
  return core::Ok{};
}

core::Expected<core::Ok, std::string> MatchSession::cycle(const std::string& trainer) {
  // Each robot answers as soon as it has its percept: the server sent every percept of this
  // step before waiting, so none is missed, and a robot whose scene the server took a step
  // later than the others' is not waited for while they still owe their (syn).
  bool trainer_sent = trainer.empty();
  for (auto& r : robots_) {
    if (auto got = receive(r); !got) return got;
    if (!trainer_sent) {
      if (auto sent = monitor_->send(trainer); !sent) return core::Unexpected{"trainer: " + sent.error().message};
      trainer_sent = true;
    }
    if (auto sent = answer(r); !sent) return sent;
  }
  // The monitor hears every second step; whatever has come is applied, without waiting.
  for (int k = 0; k < 8; ++k) {
    auto polled = monitor_->poll();
    if (!polled) return core::Unexpected{"monitor: " + polled.error().message};
    if (!*polled) break;
  }
  ++cycles_;
  return core::Ok{};
}

void MatchSession::drop_connection(int i) { robots_[static_cast<std::size_t>(i)].connection->close(); }

}  // namespace ssl::gym
