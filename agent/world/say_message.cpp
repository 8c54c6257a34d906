#include "agent/world/say_message.hpp"

#include <cmath>

namespace ssl::agent {

TeamMessage team_message_from(const WorldState& w, std::span<const float> comm) {
  TeamMessage m;
  m.unum = w.game.unum;
  m.time_s = w.game.game_time_s;
  m.pose = w.self.pose;
  m.fallen = is_fallen(w.self.fall);
  if (w.ball.known && w.ball.last_seen_s >= 0 && w.game.game_time_s - w.ball.last_seen_s <= kSayBallMaxAge_s) {
    m.ball = w.ball.position;
  }
  m.comm.assign(comm.begin(), comm.end());
  return m;
}

std::optional<std::string> say_text(const WorldState& w, const CommLayout& layout, std::span<const float> comm) {
  if (w.game.unum < 1) return std::nullopt;
  return encode_team_message(team_message_from(w, comm), layout);
}

bool is_my_turn_to_say(const WorldState& w) {
  if (w.game.unum < 1) return false;
  // Server time runs in every play mode (game time stops in BeforeKickOff, protocol.md 4).
  const auto cycle = static_cast<long long>(std::llround(w.game.server_time_s / 0.02));
  return cycle % (2 * kTeamSize) == 2 * (w.game.unum - 1);
}

}  // namespace ssl::agent
