#pragma once
// The game as our team sees it, from GS (protocol.md 5 and 9): side and unum arrive in one GS
// only (the first after init) and are remembered; play modes and scores are turned into "ours"
// and "theirs" so that behaviours never test for left or right.
#include <cstdint>
#include <string_view>

#include "server_bridge/percept/percept.hpp"
#include "server_bridge/percept/play_mode.hpp"

namespace ssl::agent {

// Play modes relative to our team. kOurGoal: we just scored (Goal_Left for the left team).
enum class TeamPlayMode : std::uint8_t {
  kBeforeKickOff, kOurKickOff, kTheirKickOff, kPlayOn, kOurKickIn, kTheirKickIn, kOurCornerKick,
  kTheirCornerKick, kOurGoalKick, kTheirGoalKick, kOurOffside, kTheirOffside, kGameOver, kOurGoal,
  kTheirGoal, kOurFreeKick, kTheirFreeKick, kOurDirectFreeKick, kTheirDirectFreeKick, kOurPass,
  kTheirPass, kUnknown,
};

// Left/right play modes come in pairs (play_mode.hpp): the left member is "ours" for the left
// team. An unknown side counts as left.
TeamPlayMode team_play_mode(server_bridge::PlayMode mode, server_bridge::Side side);
std::string_view team_play_mode_name(TeamPlayMode m);
// Beam works in these modes only (protocol.md 6.3).
bool beam_allowed(server_bridge::PlayMode mode);

struct GameInfo {
  server_bridge::Side side = server_bridge::Side::kUnknown;
  int unum = 0;  // 0 until the GS that carries it
  server_bridge::PlayMode play_mode = server_bridge::PlayMode::kUnknown;
  TeamPlayMode team_play_mode = TeamPlayMode::kUnknown;
  int our_score = 0;
  int their_score = 0;
  double game_time_s = 0;
  double server_time_s = 0;
  double play_mode_since_s = 0;  // game time of the last play mode change
};

class GameStateTracker {
 public:
  void update(const server_bridge::Percept& p);
  const GameInfo& info() const { return info_; }
  bool play_mode_changed() const { return changed_; }

 private:
  GameInfo info_;
  int score_left_ = 0;
  int score_right_ = 0;
  bool changed_ = false;
};

}  // namespace ssl::agent
