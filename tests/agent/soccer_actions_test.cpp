#include "agent/decision/soccer_actions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ssl::agent {
namespace {

WorldState world_with_unum(int unum) {
  WorldState w;
  w.game.unum = unum;
  w.ball.known = true;
  w.ball.position = {1.0, 2.0};
  return w;
}

void know_teammate(WorldState& w, int unum, Eigen::Vector2d at) {
  auto& t = w.teammates[static_cast<std::size_t>(unum - 1)];
  t.position = at;
  t.last_update_s = 0.5;
}

TEST(SoccerActions, LayoutForATeamOfThreeHasFiveActions) {
  const auto set = actions_for(3);
  ASSERT_EQ(set.size(), 5);
  EXPECT_EQ(set.actions[0], (SoccerAction{SoccerActionKind::kStand, -1}));
  EXPECT_EQ(set.actions[1], (SoccerAction{SoccerActionKind::kGetUp, -1}));
  EXPECT_EQ(set.actions[2], (SoccerAction{SoccerActionKind::kKickToTeammate, 0}));
  EXPECT_EQ(set.actions[3], (SoccerAction{SoccerActionKind::kKickToTeammate, 1}));
  EXPECT_EQ(set.actions[4], (SoccerAction{SoccerActionKind::kMoveToFormation, -1}));
  EXPECT_EQ(actions_for(11).size(), 13);
  EXPECT_EQ(actions_for(1).size(), 3);
  EXPECT_THROW(actions_for(0), std::invalid_argument);
  EXPECT_THROW(actions_for(12), std::invalid_argument);
}

TEST(SoccerActions, TeammatesAreInUnumOrderWithSelfSkipped) {
  EXPECT_EQ(teammate_unum(0, 1), 2);
  EXPECT_EQ(teammate_unum(1, 1), 3);
  EXPECT_EQ(teammate_unum(0, 2), 1);
  EXPECT_EQ(teammate_unum(1, 2), 3);
  EXPECT_EQ(teammate_unum(0, 3), 1);
  EXPECT_EQ(teammate_unum(1, 3), 2);
  EXPECT_EQ(teammate_unum(0, 0), 2);  // unum not known yet: slot 1 is self, as in the observation
}

TEST(SoccerActions, KickGoesToTheChosenTeammateWithTheStrengthForTheDistance) {
  const auto set = actions_for(3);
  WorldState w = world_with_unum(2);
  know_teammate(w, 1, {-5.0, 2.0});
  know_teammate(w, 3, {1.0, -4.0});
  const Decision to_one = decision_for(set, 2, w, {0, 0});
  EXPECT_EQ(to_one.behaviour, BehaviourId::kKickTo);
  EXPECT_EQ(to_one.target.position, Eigen::Vector2d(-5.0, 2.0));
  EXPECT_DOUBLE_EQ(to_one.strength, 6.0 / 15.0);
  const Decision to_three = decision_for(set, 3, w, {0, 0});
  EXPECT_EQ(to_three.behaviour, BehaviourId::kKickTo);
  EXPECT_EQ(to_three.target.position, Eigen::Vector2d(1.0, -4.0));
  EXPECT_DOUBLE_EQ(to_three.strength, 6.0 / 15.0);
  know_teammate(w, 3, {1.0, 40.0});
  EXPECT_DOUBLE_EQ(decision_for(set, 3, w, {0, 0}).strength, 1.0);
}

TEST(SoccerActions, KickToAnUnknownTeammateStands) {
  const auto set = actions_for(3);
  const WorldState w = world_with_unum(1);
  EXPECT_EQ(decision_for(set, 2, w, {0, 0}).behaviour, BehaviourId::kStand);
}

TEST(SoccerActions, StandGetUpAndFormation) {
  const auto set = actions_for(3);
  const WorldState w = world_with_unum(1);
  EXPECT_EQ(decision_for(set, 0, w, {0, 0}).behaviour, BehaviourId::kStand);
  EXPECT_EQ(decision_for(set, 1, w, {0, 0}).behaviour, BehaviourId::kGetUp);
  const Decision move = decision_for(set, 4, w, {-3.0, 2.0});
  EXPECT_EQ(move.behaviour, BehaviourId::kWalkTo);
  EXPECT_EQ(move.target.position, Eigen::Vector2d(-3.0, 2.0));
  EXPECT_DOUBLE_EQ(move.target.heading_rad, 0.0);  // the ball is straight ahead along +x
  const Decision facing = decision_for(set, 4, w, {1.0, 0.0});
  EXPECT_NEAR(facing.target.heading_rad, M_PI / 2, 1e-12);
}

TEST(SoccerActions, IndexOutsideTheSetIsRefused) {
  const auto set = actions_for(3);
  const WorldState w = world_with_unum(1);
  EXPECT_THROW(decision_for(set, 5, w, {0, 0}), std::out_of_range);
  EXPECT_THROW(decision_for(set, -1, w, {0, 0}), std::out_of_range);
}

}  // namespace
}  // namespace ssl::agent
