#include "agent/world/game_state_tracker.hpp"

#include <gtest/gtest.h>

#include "golden.hpp"

namespace ssl::agent {
namespace {

using server_bridge::PlayMode;
using server_bridge::Side;

TEST(TeamPlayMode, MirroredForTheRightTeam) {
  EXPECT_EQ(team_play_mode(PlayMode::kKickOffLeft, Side::kLeft), TeamPlayMode::kOurKickOff);
  EXPECT_EQ(team_play_mode(PlayMode::kKickOffLeft, Side::kRight), TeamPlayMode::kTheirKickOff);
  EXPECT_EQ(team_play_mode(PlayMode::kGoalRight, Side::kRight), TeamPlayMode::kOurGoal);
  EXPECT_EQ(team_play_mode(PlayMode::kCornerKickRight, Side::kLeft), TeamPlayMode::kTheirCornerKick);
  EXPECT_EQ(team_play_mode(PlayMode::kPassLeft, Side::kUnknown), TeamPlayMode::kOurPass);
  EXPECT_EQ(team_play_mode(PlayMode::kPlayOn, Side::kRight), TeamPlayMode::kPlayOn);
  EXPECT_EQ(team_play_mode_name(TeamPlayMode::kTheirDirectFreeKick), "TheirDirectFreeKick");
  EXPECT_TRUE(beam_allowed(PlayMode::kGoalLeft));
  EXPECT_FALSE(beam_allowed(PlayMode::kPlayOn));
}

TEST(GameStateTracker, RemembersUnumAndSideFromTheOneGsThatCarriesThem) {
  GameStateTracker g;
  g.update(testing::golden_percept("agent_after_init_cycle1"));
  EXPECT_EQ(g.info().side, Side::kUnknown);
  EXPECT_EQ(g.info().unum, 0);
  g.update(testing::golden_percept("agent_gs_unum_team_right"));
  EXPECT_EQ(g.info().side, Side::kRight);
  EXPECT_EQ(g.info().unum, 1);
  EXPECT_EQ(g.info().play_mode, PlayMode::kBeforeKickOff);
  // Later messages carry no unum/team; the tracker keeps them.
  g.update(testing::golden_percept("see_right_R1_flags_not_mirrored"));
  EXPECT_EQ(g.info().side, Side::kRight);
  EXPECT_EQ(g.info().unum, 1);
  EXPECT_GT(g.info().server_time_s, 0);
}

TEST(GameStateTracker, ScoresAreOursAndTheirs) {
  server_bridge::Percept p;
  server_bridge::GameStatePercept gs;
  gs.unum = 4;
  gs.side = Side::kRight;
  gs.score_left = 2;
  gs.score_right = 1;
  gs.play_mode = PlayMode::kGoalRight;
  gs.game_time_s = 77;
  p.game_state = gs;
  GameStateTracker g;
  g.update(p);
  EXPECT_EQ(g.info().our_score, 1);
  EXPECT_EQ(g.info().their_score, 2);
  EXPECT_EQ(g.info().team_play_mode, TeamPlayMode::kOurGoal);
  EXPECT_TRUE(g.play_mode_changed());
  EXPECT_EQ(g.info().play_mode_since_s, 77);
  g.update(p);
  EXPECT_FALSE(g.play_mode_changed());
}

}  // namespace
}  // namespace ssl::agent
