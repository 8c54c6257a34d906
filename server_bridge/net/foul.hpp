#pragma once
// The referee's fouls as the monitor reports them (protocol.md 10): SoccerRuleItem sends one
// `(foul <index> <type> <team> <unum>)` item per foul recorded since its last message, with
// the index counting from 1 over the whole run, the type SoccerRuleAspect::EFoulType's number
// and the team 1 for left, 2 for right.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "server_bridge/percept/play_mode.hpp"

namespace ssl::server_bridge {

enum class FoulType : std::uint8_t {
  kCrowding = 0,
  kTouching = 1,
  kIllegalDefence = 2,
  kIllegalAttack = 3,
  kIncapable = 4,
  kKickOff = 5,
  kCharging = 6,
  kSelfCollision = 7,
  kNone = 8,
};
inline constexpr std::size_t kFoulTypeCount = 9;

inline constexpr std::array<std::string_view, kFoulTypeCount> kFoulTypeNames{
    "crowding", "touching", "illegal_defence", "illegal_attack", "incapable", "kick_off", "charging", "self_collision",
    "none"};
inline std::string_view foul_type_name(FoulType t) { return kFoulTypeNames[static_cast<std::size_t>(t)]; }
inline std::optional<FoulType> foul_type_from_index(long index) {
  if (index < 0 || index >= static_cast<long>(kFoulTypeCount)) return std::nullopt;
  return static_cast<FoulType>(index);
}

// The monitor's team numbering (TTeamIndex): 0 none, 1 left, 2 right.
inline constexpr int team_index(Side s) { return s == Side::kLeft ? 1 : s == Side::kRight ? 2 : 0; }
inline constexpr Side side_from_team_index(long i) { return i == 1 ? Side::kLeft : i == 2 ? Side::kRight : Side::kUnknown; }

struct Foul {
  int index = 0;
  FoulType type = FoulType::kNone;
  Side side = Side::kUnknown;
  int unum = 0;
  bool operator==(const Foul&) const = default;
};

}  // namespace ssl::server_bridge
