#include "server_bridge/standin/sense/hearing_router.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ssl::standin {
namespace {

using server_bridge::Side;

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<HearingAgent> three_agents() {
  // The capture of hear_*.sexp: TeamA 1 at (-2, 0), TeamA 2 at (-4, 1.5), TeamB 1 at (2, 0).
  return {{Side::kLeft, 1, "TeamA", {-2, 0, 0.4}}, {Side::kLeft, 2, "TeamA", {-4, 1.5, 0.4}},
          {Side::kRight, 1, "TeamB", {2, 0, 0.4}}};
}

TEST(HearingRouter, SpeakerHearsItselfOthersGetTheDirectionInTheirOwnFrame) {
  HearingRouter router;
  const auto agents = three_agents();
  const std::vector<SayCommand> says{{Side::kLeft, 1, "hello_from_A1"}};
  const auto step = router.step(agents, says, 0.0);
  ASSERT_EQ(step.verdicts.front(), SayVerdict::kAccepted);

  ASSERT_EQ(step.heard[0].size(), 1u);
  EXPECT_TRUE(step.heard[0][0].self);
  EXPECT_EQ(step.heard[0][0].team, "TeamA");
  EXPECT_EQ(step.heard[0][0].text, "hello_from_A1");

  ASSERT_EQ(step.heard[1].size(), 1u);
  EXPECT_FALSE(step.heard[1][0].self);
  EXPECT_NEAR(step.heard[1][0].direction_rad, std::atan2(-1.5, 2.0), 1e-12);  // about -37 deg, golden -38.02

  // The right team's frame is turned by 180 degrees: the speaker at -x is straight "ahead".
  ASSERT_EQ(step.heard[2].size(), 1u);
  EXPECT_EQ(step.heard[2][0].team, "TeamA") << "labelled with the speaker's team";
  EXPECT_NEAR(step.heard[2][0].direction_rad, 0.0, 1e-12);
}

TEST(HearingRouter, DirectionDoesNotDependOnTheListenersBody) {
  HearingRouter router;
  std::vector<HearingAgent> agents{{Side::kLeft, 1, "A", {0, 0, 0.4}}, {Side::kLeft, 2, "A", {0, -3, 0.4}}};
  const std::vector<SayCommand> says{{Side::kLeft, 1, "x"}};
  const auto step = router.step(agents, says, 1.5);
  ASSERT_EQ(step.heard[1].size(), 1u);
  EXPECT_NEAR(step.heard[1][0].direction_rad, 90 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(step.heard[1][0].game_time_s, 1.5);
}

TEST(HearingRouter, RejectsLongAndIllegalMessages) {
  EXPECT_EQ(check_say_text("12345678901234567890"), SayVerdict::kAccepted);
  EXPECT_EQ(check_say_text("123456789012345678901"), SayVerdict::kTooLong);
  EXPECT_EQ(check_say_text("a b"), SayVerdict::kIllegalCharacter);
  EXPECT_EQ(check_say_text("a(b"), SayVerdict::kIllegalCharacter);
  EXPECT_EQ(check_say_text("a)b"), SayVerdict::kIllegalCharacter);
  EXPECT_EQ(check_say_text("tab\there"), SayVerdict::kIllegalCharacter);
  EXPECT_EQ(check_say_text("~!@#$%^&*_+-=[]{};:'"), SayVerdict::kAccepted);

  HearingRouter router;
  const auto agents = three_agents();
  const std::vector<SayCommand> says{{Side::kLeft, 1, "has space"}, {Side::kLeft, 2, "123456789012345678901"},
                                     {Side::kRight, 9, "nobody"}};
  const auto step = router.step(agents, says, 0.0);
  EXPECT_EQ(step.verdicts[0], SayVerdict::kIllegalCharacter);
  EXPECT_EQ(step.verdicts[1], SayVerdict::kTooLong);
  EXPECT_EQ(step.verdicts[2], SayVerdict::kUnknownSpeaker);
  for (const auto& h : step.heard) EXPECT_TRUE(h.empty());
}

TEST(HearingRouter, RangeIsFiftyMetres) {
  HearingRouter router;
  std::vector<HearingAgent> agents{{Side::kLeft, 1, "A", {0, 0, 0}}, {Side::kLeft, 2, "A", {49.9, 0, 0}},
                                   {Side::kLeft, 3, "A", {-50.1, 0, 0}}};
  const std::vector<SayCommand> says{{Side::kLeft, 1, "far"}};
  const auto step = router.step(agents, says, 0.0);
  EXPECT_EQ(step.heard[1].size(), 1u);
  EXPECT_TRUE(step.heard[2].empty());
}

TEST(HearingRouter, OneMessagePerTeamAboutEveryTwoCycles) {
  HearingRouter router;
  const auto agents = three_agents();
  // Both TeamA players and the TeamB player talk every cycle; TeamA 2 hears one teammate and
  // one opponent message in cycle 0, then nothing in cycle 1, then again in cycle 2.
  const std::vector<SayCommand> says{{Side::kLeft, 1, "a1"}, {Side::kRight, 1, "b1"}, {Side::kLeft, 2, "a2"}};
  std::vector<std::size_t> heard_by_a2;
  for (int cycle = 0; cycle < 6; ++cycle) {
    const auto step = router.step(agents, says, 0.0);
    std::size_t others = 0;
    for (const auto& m : step.heard[1]) others += !m.self;
    heard_by_a2.push_back(others);
    EXPECT_EQ(step.heard[1].front().text, "a2") << "its own message comes first, every cycle";
  }
  EXPECT_EQ(heard_by_a2, (std::vector<std::size_t>{2, 0, 2, 0, 2, 0}));

  // The first teammate realised in a cycle wins the slot.
  HearingRouter fresh;
  const auto step = fresh.step(agents, says, 0.0);
  ASSERT_EQ(step.heard[1].size(), 3u);
  EXPECT_EQ(step.heard[1][1].text, "a1");
  EXPECT_EQ(step.heard[1][2].text, "b1");
}

TEST(HearingRouter, CapacityRegainsWhileSilent) {
  HearingRouter router;
  const auto agents = three_agents();
  const std::vector<SayCommand> say{{Side::kLeft, 1, "m"}};
  EXPECT_EQ(router.step(agents, say, 0).heard[1].size(), 1u);
  EXPECT_TRUE(router.step(agents, {}, 0).heard[1].empty());
  EXPECT_EQ(router.step(agents, say, 0).heard[1].size(), 1u) << "two cycles restore a full budget";
}

}  // namespace
}  // namespace ssl::standin
