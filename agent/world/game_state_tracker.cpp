#include "agent/world/game_state_tracker.hpp"

#include <array>

namespace ssl::agent {

using server_bridge::PlayMode;
using server_bridge::Side;

TeamPlayMode team_play_mode(PlayMode mode, Side side) {
  const bool right = side == Side::kRight;
  // Paired modes: the server's left member, and our/their for the left team.
  auto pick = [right](TeamPlayMode ours_if_left, TeamPlayMode theirs_if_left, bool is_left_member) {
    return is_left_member != right ? ours_if_left : theirs_if_left;
  };
  switch (mode) {
    case PlayMode::kBeforeKickOff: return TeamPlayMode::kBeforeKickOff;
    case PlayMode::kPlayOn: return TeamPlayMode::kPlayOn;
    case PlayMode::kGameOver: return TeamPlayMode::kGameOver;
    case PlayMode::kKickOffLeft: return pick(TeamPlayMode::kOurKickOff, TeamPlayMode::kTheirKickOff, true);
    case PlayMode::kKickOffRight: return pick(TeamPlayMode::kOurKickOff, TeamPlayMode::kTheirKickOff, false);
    case PlayMode::kKickInLeft: return pick(TeamPlayMode::kOurKickIn, TeamPlayMode::kTheirKickIn, true);
    case PlayMode::kKickInRight: return pick(TeamPlayMode::kOurKickIn, TeamPlayMode::kTheirKickIn, false);
    case PlayMode::kCornerKickLeft: return pick(TeamPlayMode::kOurCornerKick, TeamPlayMode::kTheirCornerKick, true);
    case PlayMode::kCornerKickRight: return pick(TeamPlayMode::kOurCornerKick, TeamPlayMode::kTheirCornerKick, false);
    case PlayMode::kGoalKickLeft: return pick(TeamPlayMode::kOurGoalKick, TeamPlayMode::kTheirGoalKick, true);
    case PlayMode::kGoalKickRight: return pick(TeamPlayMode::kOurGoalKick, TeamPlayMode::kTheirGoalKick, false);
    case PlayMode::kOffsideLeft: return pick(TeamPlayMode::kOurOffside, TeamPlayMode::kTheirOffside, true);
    case PlayMode::kOffsideRight: return pick(TeamPlayMode::kOurOffside, TeamPlayMode::kTheirOffside, false);
    case PlayMode::kGoalLeft: return pick(TeamPlayMode::kOurGoal, TeamPlayMode::kTheirGoal, true);
    case PlayMode::kGoalRight: return pick(TeamPlayMode::kOurGoal, TeamPlayMode::kTheirGoal, false);
    case PlayMode::kFreeKickLeft: return pick(TeamPlayMode::kOurFreeKick, TeamPlayMode::kTheirFreeKick, true);
    case PlayMode::kFreeKickRight: return pick(TeamPlayMode::kOurFreeKick, TeamPlayMode::kTheirFreeKick, false);
    case PlayMode::kDirectFreeKickLeft:
      return pick(TeamPlayMode::kOurDirectFreeKick, TeamPlayMode::kTheirDirectFreeKick, true);
    case PlayMode::kDirectFreeKickRight:
      return pick(TeamPlayMode::kOurDirectFreeKick, TeamPlayMode::kTheirDirectFreeKick, false);
    case PlayMode::kPassLeft: return pick(TeamPlayMode::kOurPass, TeamPlayMode::kTheirPass, true);
    case PlayMode::kPassRight: return pick(TeamPlayMode::kOurPass, TeamPlayMode::kTheirPass, false);
    case PlayMode::kUnknown: return TeamPlayMode::kUnknown;
  }
  return TeamPlayMode::kUnknown;
}

std::string_view team_play_mode_name(TeamPlayMode m) {
  static constexpr std::array<std::string_view, 22> kNames{
      "BeforeKickOff", "OurKickOff",       "TheirKickOff",     "PlayOn",       "OurKickIn",
      "TheirKickIn",   "OurCornerKick",    "TheirCornerKick",  "OurGoalKick",  "TheirGoalKick",
      "OurOffside",    "TheirOffside",     "GameOver",         "OurGoal",      "TheirGoal",
      "OurFreeKick",   "TheirFreeKick",    "OurDirectFreeKick", "TheirDirectFreeKick", "OurPass",
      "TheirPass",     "Unknown"};
  return kNames[static_cast<std::size_t>(m)];
}

bool beam_allowed(PlayMode mode) {
  return mode == PlayMode::kBeforeKickOff || mode == PlayMode::kGoalLeft || mode == PlayMode::kGoalRight;
}

void GameStateTracker::update(const server_bridge::Percept& p) {
  changed_ = false;
  if (p.time_s) info_.server_time_s = *p.time_s;
  if (!p.game_state) return;
  const auto& gs = *p.game_state;
  if (gs.unum) info_.unum = *gs.unum;
  if (gs.side != Side::kUnknown) info_.side = gs.side;
  if (gs.score_left) score_left_ = *gs.score_left;
  if (gs.score_right) score_right_ = *gs.score_right;
  info_.game_time_s = gs.game_time_s;
  if (gs.play_mode != info_.play_mode) {
    changed_ = true;
    info_.play_mode_since_s = gs.game_time_s;
  }
  info_.play_mode = gs.play_mode;
  info_.team_play_mode = team_play_mode(gs.play_mode, info_.side);
  const bool right = info_.side == Side::kRight;
  info_.our_score = right ? score_right_ : score_left_;
  info_.their_score = right ? score_left_ : score_right_;
}

}  // namespace ssl::agent
