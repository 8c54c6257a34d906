#include "server_bridge/percept/play_mode.hpp"

namespace ssl::server_bridge {

PlayMode play_mode_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kPlayModeCount; ++i) {
    if (kPlayModeNames[i] == name) return static_cast<PlayMode>(i);
  }
  return PlayMode::kUnknown;
}

PlayMode play_mode_from_index(int index) {
  if (index < 0 || index >= static_cast<int>(kPlayModeCount)) return PlayMode::kUnknown;
  return static_cast<PlayMode>(index);
}

}  // namespace ssl::server_bridge
