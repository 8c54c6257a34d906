#include "server_bridge/standin/rules/team_roster.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssl::standin {
namespace {

using server_bridge::Side;

TEST(TeamRoster, FirstNameLeftSecondRightThirdRefused) {
  TeamRoster r;
  EXPECT_EQ(r.init("A", 1, 0).side, Side::kLeft);
  EXPECT_EQ(r.init("B", 1, 0).side, Side::kRight);
  EXPECT_EQ(r.init("A", 2, 1).side, Side::kLeft);
  EXPECT_EQ(r.init("C", 1, 0).rejection, InitRejection::kThirdTeam);
  r.leave(Side::kLeft, 1, 0);
  r.leave(Side::kLeft, 2, 1);
  EXPECT_EQ(r.init("C", 1, 0).rejection, InitRejection::kThirdTeam) << "names stick for the process";
}

TEST(TeamRoster, UnumZeroTakesTheLowestFreeNumberAndDuplicatesAreRefused) {
  TeamRoster r;
  EXPECT_EQ(r.init("A", 2, 0).unum, 2);
  EXPECT_EQ(r.init("A", 0, 0).unum, 1);
  EXPECT_EQ(r.init("A", 0, 1).unum, 3);
  EXPECT_EQ(r.init("A", 2, 1).rejection, InitRejection::kDuplicateUnum);
  EXPECT_EQ(r.init("A", 12, 1).rejection, InitRejection::kBadUnum);
  EXPECT_EQ(r.init("A", 5, 7).rejection, InitRejection::kBadRobotType);
  r.leave(Side::kLeft, 1, 0);
  EXPECT_EQ(r.init("A", 0, 2).unum, 1) << "a returned number is free again";
}

TEST(TeamRoster, TeamOfElevenAndTheHeteroQuotas) {
  TeamRoster r;
  // Seven of type 0 is the most of one type.
  for (int i = 1; i <= 7; ++i) ASSERT_TRUE(r.init("A", i, 0).ok()) << i;
  EXPECT_EQ(r.init("A", 8, 0).rejection, InitRejection::kTypeQuota);
  // Two types together at most 9: 7 + 2 of type 1.
  ASSERT_TRUE(r.init("A", 8, 1).ok());
  ASSERT_TRUE(r.init("A", 9, 1).ok());
  EXPECT_EQ(r.init("A", 10, 1).rejection, InitRejection::kTwoTypesQuota);
  EXPECT_EQ(r.init("A", 10, 0).rejection, InitRejection::kTypeQuota);
  ASSERT_TRUE(r.init("A", 10, 2).ok());
  ASSERT_TRUE(r.init("A", 11, 3).ok());
  EXPECT_EQ(r.init("A", 0, 4).rejection, InitRejection::kTeamFull);
}

TEST(TeamRoster, MinimumTypesRuleAtTheLastPlace) {
  RosterQuotas q;
  q.max_sum_two_robot_types = 11;  // isolate the minimum-types rule
  TeamRoster s(q);
  for (int i = 1; i <= 5; ++i) ASSERT_TRUE(s.init("A", i, 0).ok());
  for (int i = 6; i <= 10; ++i) ASSERT_TRUE(s.init("A", i, 1).ok()) << i;
  // 10 robots of 2 types, 1 place: 11 - 10 <= 3 - 2, so only an unused type may join.
  EXPECT_EQ(s.init("A", 11, 0).rejection, InitRejection::kMinimumTypes);
  EXPECT_TRUE(s.init("A", 11, 2).ok());
}

TEST(TeamRoster, InitSlotsGoDownTheColumnFacingTheOpponents) {
  TeamRoster r;
  const auto a1 = r.init("A", 0, 0);
  const auto a2 = r.init("A", 0, 1);
  const auto b1 = r.init("B", 0, 0);
  EXPECT_TRUE(a1.torso_m.isApprox(Eigen::Vector3d(-14.2, 9.2, 0.4)));
  EXPECT_TRUE(a2.torso_m.isApprox(Eigen::Vector3d(-14.2, 8.0, 0.4)));
  EXPECT_TRUE(b1.torso_m.isApprox(Eigen::Vector3d(14.2, 9.2, 0.4)));
  EXPECT_NEAR(a1.yaw_rad, -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(b1.yaw_rad, std::numbers::pi / 2, 1e-12);
}

TEST(TeamRoster, InitSlotColumnWraps) {
  RosterQuotas q;
  q.team_size = 11;
  q.max_robot_type_count = 11;
  q.max_sum_two_robot_types = 11;
  q.min_robot_types_count = 0;
  TeamRoster r(q, 30, 6, 0.4);  // a 6 m wide field: the column starts at y 2.2 and wraps below -3
  const auto a = r.init("A", 0, 0);
  const auto b = r.init("A", 0, 0);
  const auto c = r.init("A", 0, 0);
  const auto d = r.init("A", 0, 0);
  EXPECT_NEAR(a.torso_m.y(), 2.2, 1e-9);
  EXPECT_NEAR(b.torso_m.y(), 1.0, 1e-9);
  EXPECT_NEAR(c.torso_m.y(), -0.2, 1e-9);
  EXPECT_NEAR(d.torso_m.y(), -1.4, 1e-9);
  const auto e = r.init("A", 0, 0);
  EXPECT_NEAR(e.torso_m.y(), -2.6, 1e-9);
  const auto f = r.init("A", 0, 0);
  EXPECT_NEAR(f.torso_m.y(), 2.2, 1e-9) << "wrapped to the top";
  EXPECT_NEAR(f.torso_m.x(), -14.2 + 0.8, 1e-9);
}

}  // namespace
}  // namespace ssl::standin
