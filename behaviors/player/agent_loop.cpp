#include "behaviors/player/agent_loop.hpp"

#include <chrono>
#include <optional>

#include "behaviors/skills/kick_to.hpp"
#include "behaviors/team/heuristic_strategy.hpp"
#include "core/logging/logging.hpp"
#include "server_bridge/net/agent_connection.hpp"

namespace ssl::behaviors {

AgentLoopResult run_agent(const AgentLoopOptions& options, const std::atomic<bool>& stop) {
  auto log = core::logger("behaviors");
  AgentLoopResult result;
  server_bridge::AgentOptions ao;
  ao.connect.host = options.host;
  ao.connect.port = options.port;
  ao.sync_mode = options.sync;
  auto connection = server_bridge::AgentConnection::open(ao);
  if (!connection) {
    result.end_reason = "connect: " + connection.error().message;
    return result;
  }
  server_bridge::PerceptDecoder decoder;
  auto hs = server_bridge::handshake(*connection, {options.type, options.unum, options.team}, decoder);
  if (!hs) {
    result.end_reason = "handshake: " + hs.error().message;
    return result;
  }
  result.joined = true;
  result.unum = hs->unum;
  const HeuristicStrategy strategy(options.formation ? *options.formation : default_formation());
  Decider decide = [&strategy](const agent::WorldState& w) { return strategy.decide(w); };
  agent::CommLayout comm;
  if (options.policy) comm = options.policy->comm_layout();
  Player player(options.type, options.team, default_skill_params(options.type), std::move(decide), comm);
  if (options.policy) {
    // The policy's clock reads what the player's behaviour reported, so it is wired to the player.
    player.set_decider([policy = options.policy, &player](const agent::WorldState& w) {
      return policy->decide(w, player.registry().status());
    });
  }
  server_bridge::Percept percept = hs->percept;
  server_bridge::Percept skipped_percept;  // what the messages skipped behind the newest said
  std::string message;
  int last_get_up = 0;
  bool was_down = false;
  FallEvent before;  // this cycle's state, kept for the next one's fall
  while (!stop && (options.max_cycles == 0 || result.cycles < options.max_cycles)) {
    const auto t0 = std::chrono::steady_clock::now();
    message.clear();
    try {
      const server_bridge::Action action = player.think(percept);
      auto enc = server_bridge::encode_action(action, player.model(), options.sync, message);
      if (!enc) throw std::runtime_error("encode: " + enc.error());
    } catch (const std::exception& e) {
      ++result.failed_cycles;
      log->error("unum {} cycle {}: {}; sending a safe action", result.unum, result.cycles, e.what());
      auto enc = server_bridge::encode_action(player.safe_action(), player.model(), options.sync, message);
      if (!enc) message = options.sync ? "(syn)" : "";
    }
    if (auto sent = connection->send(message); !sent) {
      result.end_reason = "send: " + sent.error().message;
      break;
    }
    result.think.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    ++result.cycles;
    const auto& reg = player.registry();
    ++result.cycles_in[static_cast<std::size_t>(reg.current())];
    const auto& self = player.world().self;
    const bool down = agent::is_fallen(self.fall);
    if (down && !was_down) {
      FallEvent e = before;
      e.game_time_s = player.world().game.game_time_s;
      e.fall = self.fall;
      result.falls.push_back(e);
    }
    was_down = down;
    before.doing = reg.current();
    if (const WalkEngine* engine = reg.engine()) {
      before.command = engine->last_command();
      before.fast_blend = engine->blend();
    }
    if (reg.current() == agent::BehaviourId::kGetUp && last_get_up == 0) ++result.get_ups;
    last_get_up = reg.current() == agent::BehaviourId::kGetUp ? 1 : 0;
    auto cycle = connection->receive_cycle();
    if (!cycle) {
      result.end_reason = "receive: " + cycle.error().message;
      break;
    }
    result.skipped_messages += cycle->skipped;
    if (auto err = server_bridge::decode_cycle(*cycle, decoder, percept, skipped_percept)) {
      ++result.failed_cycles;
      log->warn("unum {}: undecodable percept: {}", result.unum, err->message);
    }
  }
  if (result.end_reason.empty()) result.end_reason = stop ? "stopped" : "cycle limit";
  if (const auto* kick = dynamic_cast<const KickTo*>(player.registry().find(agent::BehaviourId::kKickTo))) {
    result.kicks = kick->kicks_started();
    result.kick_placements_refused = kick->placements_refused();
    result.kick_phases = kick->phase_cycles();
  }
  return result;
}

}  // namespace ssl::behaviors
