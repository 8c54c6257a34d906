#pragma once
// What this player says this cycle, built from its WorldState (a pure function, so behaviours
// and the agent binary decide only when to say it; protocol.md 7: a team hears about one message
// every two cycles, so the players take turns).
#include <optional>
#include <span>
#include <string>

#include "agent/comm/team_message.hpp"
#include "agent/world/world_state.hpp"

namespace ssl::agent {

// The ball goes in only if our own sighting is at most this old.
inline constexpr double kSayBallMaxAge_s = 1.0;

TeamMessage team_message_from(const WorldState& w, std::span<const float> comm = {});
// The say text, or nullopt before the unum is known (or if the layout does not fit).
std::optional<std::string> say_text(const WorldState& w, const CommLayout& layout, std::span<const float> comm = {});

// Whose turn it is to speak: one player per two cycles, in unum order (11 players, 22 cycles).
bool is_my_turn_to_say(const WorldState& w);

}  // namespace ssl::agent
