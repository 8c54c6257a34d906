#pragma once
// The server's play modes (protocol.md section 9). The enum order is the monitor's play_mode
// index; the names are exactly the GS `pm` strings.
#include <array>
#include <cstdint>
#include <string_view>

namespace ssl::server_bridge {

enum class PlayMode : std::uint8_t {
  kBeforeKickOff, kKickOffLeft, kKickOffRight, kPlayOn, kKickInLeft, kKickInRight,
  kCornerKickLeft, kCornerKickRight, kGoalKickLeft, kGoalKickRight, kOffsideLeft, kOffsideRight,
  kGameOver, kGoalLeft, kGoalRight, kFreeKickLeft, kFreeKickRight, kDirectFreeKickLeft,
  kDirectFreeKickRight, kPassLeft, kPassRight,
  kUnknown,
};
inline constexpr std::size_t kPlayModeCount = 21;  // without kUnknown

inline constexpr std::array<std::string_view, kPlayModeCount + 1> kPlayModeNames{
    "BeforeKickOff",    "KickOff_Left",    "KickOff_Right",   "PlayOn",          "KickIn_Left",
    "KickIn_Right",     "corner_kick_left", "corner_kick_right", "goal_kick_left", "goal_kick_right",
    "offside_left",     "offside_right",   "GameOver",        "Goal_Left",       "Goal_Right",
    "free_kick_left",   "free_kick_right", "direct_free_kick_left", "direct_free_kick_right",
    "pass_left",        "pass_right",      "unknown"};

PlayMode play_mode_from_name(std::string_view name);  // kUnknown for anything else
inline std::string_view play_mode_name(PlayMode m) { return kPlayModeNames[static_cast<std::size_t>(m)]; }
PlayMode play_mode_from_index(int index);  // the monitor's numbering; kUnknown when out of range

enum class Side : std::uint8_t { kUnknown, kLeft, kRight };

}  // namespace ssl::server_bridge
