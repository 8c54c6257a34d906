#include "behaviors/player/player.hpp"

#include <utility>

#include "agent/world/say_message.hpp"

namespace ssl::behaviors {

namespace {

agent::WorldModelParams world_params(const agent::CommLayout& comm) {
  agent::WorldModelParams p;
  p.comm = comm;
  return p;
}

}  // namespace

Player::Player(int type, std::string team, const SkillParams& params, Decider decide, agent::CommLayout comm)
    : model_(&server_bridge::nao_model(type)),
      params_(&params),
      world_(*model_, std::move(team), world_params(comm)),
      registry_(world_.kinematics(), params),
      decide_(std::move(decide)),
      comm_(comm) {}

server_bridge::Action Player::think(const server_bridge::Percept& percept) {
  // Empty until this cycle's commands are made: a cycle that throws sends safe_action() (all
  // zero), and the next cycle's lead must start from what was really sent (and its feedforward
  // from no target).
  ControlHistory control = std::exchange(control_, ControlHistory{});
  const agent::WorldState& w = world_.update(percept);
  if (registry_.decision_point() && decide_) decision_ = decide_(w);
  const SkillContext ctx{w, *params_, 0.02};
  SkillOutput out = registry_.step(decision_, ctx);
  server_bridge::Action action;
  const ControlGains& gains = out.control   ? *out.control
                              : out.walking ? params_->walk_control
                                            : params_->control;
  write_commands(track(out.targets, w.self.joints, *model_, gains, control), *model_, action);
  control_ = control;
  if (out.beam) {
    action.beam = out.beam;
    world_.notify_beam({{out.beam->x_m, out.beam->y_m}, out.beam->rotation_rad});
  }
  if (agent::is_my_turn_to_say(w)) {
    // The message of the last decision: a policy's communicator output (a3c3.md §1.2).
    if (auto text = agent::say_text(w, comm_, decision_.message)) action.say = *text;
  }
  return action;
}

server_bridge::Action Player::safe_action() const {
  server_bridge::Action action;
  write_commands(JointCommands{}, *model_, action);
  return action;
}

}  // namespace ssl::behaviors
