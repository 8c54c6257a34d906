#include "agent/decision/decision.hpp"

#include <array>

namespace ssl::agent {

std::string_view behaviour_name(BehaviourId b) {
  static constexpr std::array<std::string_view, kBehaviourCount> kNames{"stand",      "get_up",  "walk_to", "turn_to",
                                                                        "dribble_to", "kick_to", "beam"};
  return kNames[static_cast<std::size_t>(b)];
}

}  // namespace ssl::agent
