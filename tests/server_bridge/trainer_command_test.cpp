#include "server_bridge/net/trainer_command.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssl::server_bridge {
namespace {

TEST(TrainerCommand, TextAsTheSheetGivesIt) {
  EXPECT_EQ(trainer::play_mode(PlayMode::kPlayOn), "(playMode PlayOn)");
  EXPECT_EQ(trainer::play_mode(PlayMode::kCornerKickLeft), "(playMode corner_kick_left)");
  EXPECT_EQ(trainer::kick_off(Side::kLeft), "(kickOff Left)");
  EXPECT_EQ(trainer::kick_off(Side::kUnknown), "(kickOff None)");
  EXPECT_EQ(trainer::ball_position({14, 0, 0.042}), "(ball (pos 14.0 0.0 0.042))");
  EXPECT_EQ(trainer::ball_state({0, 0, 0.1}, {1, 0, 0}), "(ball (pos 0.0 0.0 0.1)(vel 1.0 0.0 0.0))");
  EXPECT_EQ(trainer::ball_velocity({3, 0, 0}), "(ball (vel 3.0 0.0 0.0))");
  EXPECT_EQ(trainer::agent_position(1, Side::kLeft, {-2, 0, 0.4}), "(agent (unum 1)(team Left)(pos -2.0 0.0 0.4))");
  // Facing +x is heading 0, which the server spells as -90 (the NAO's forward is +y).
  EXPECT_EQ(trainer::agent_move(1, Side::kLeft, {-2, 0, 0.4}, 0.0), "(agent (unum 1)(team Left)(move -2.0 0.0 0.4 -90.0))");
  EXPECT_EQ(trainer::agent_move(2, Side::kRight, {2, 0, 0.4}, std::numbers::pi),
            "(agent (unum 2)(team Right)(move 2.0 0.0 0.4 90.0))");
  EXPECT_EQ(trainer::select(3, Side::kRight), "(select (unum 3)(team Right))");
  EXPECT_EQ(trainer::select_none(), "(select (unum -1))");
  EXPECT_EQ(trainer::kill(4, Side::kLeft), "(kill (unum 4)(team Left))");
  EXPECT_EQ(trainer::repos(5, Side::kLeft), "(repos (unum 5)(team Left))");
  EXPECT_EQ(trainer::drop_ball(), "(dropBall)");
  EXPECT_EQ(trainer::game_time(42), "(time 42.0)");
  EXPECT_EQ(trainer::game_time(-1), "(time 0.0)");
  EXPECT_EQ(trainer::score(2, 1), "(score (left 2)(right 1))");
  EXPECT_EQ(trainer::request_full_state(), "(reqfullstate)");
  EXPECT_EQ(trainer::kill_sim(), "(killsim)");
}

}  // namespace
}  // namespace ssl::server_bridge
