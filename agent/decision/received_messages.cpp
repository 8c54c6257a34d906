#include "agent/decision/received_messages.hpp"

#include <algorithm>

#include "agent/decision/soccer_actions.hpp"

namespace ssl::agent {

std::vector<float> received_messages(const WorldState& w, int team_size, int message_size, double max_age_s) {
  const int slots = std::max(team_size - 1, 0);
  std::vector<float> out(static_cast<std::size_t>(slots * std::max(message_size, 0)), 0.0f);
  for (int k = 0; k < slots && message_size > 0; ++k) {
    const int unum = teammate_unum(k, w.game.unum);
    if (unum < 1 || unum > kTeamSize) continue;
    const HeardComm& h = w.teammate_comm[static_cast<std::size_t>(unum - 1)];
    if (h.time_s < 0 || w.game.game_time_s - h.time_s > max_age_s) continue;
    if (h.values.size() != static_cast<std::size_t>(message_size)) continue;
    std::copy(h.values.begin(), h.values.end(), out.begin() + static_cast<std::ptrdiff_t>(k * message_size));
  }
  return out;
}

}  // namespace ssl::agent
