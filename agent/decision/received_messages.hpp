#pragma once
// A learned policy's received-message input (a3c3.md §1.2): one slot of C values per teammate,
// in the teammate order of the observation and of the action layout (unum order, self skipped,
// soccer_actions.hpp), holding the latest message heard from that teammate. A slot is zeros
// when nothing was heard, when the message is older than `max_age_s` (the teammate may have
// left the field or lost its voice) or when it does not have C values.
#include <vector>

#include "agent/world/world_state.hpp"

namespace ssl::agent {

inline constexpr double kReceivedMessageMaxAge_s = 2.0;

std::vector<float> received_messages(const WorldState& w, int team_size, int message_size,
                                     double max_age_s = kReceivedMessageMaxAge_s);

}  // namespace ssl::agent
