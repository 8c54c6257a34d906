#include "ssl_gym/match/task_judge.hpp"

#include <gtest/gtest.h>

#include "ssl_gym/scenarios/soccer_scenarios.hpp"

namespace ssl::gym {
namespace {

FieldTruth truth(const Eigen::Vector2d& ball, std::vector<Eigen::Vector2d> robots) {
  FieldTruth t;
  t.ball = ball;
  for (const auto& r : robots) {
    t.robots.emplace_back(r);
    t.uprightness.push_back(1.0);
  }
  return t;
}

TEST(TaskJudge, KeepAwayEndsWithMinusTenWhenTheTakerIsWithinHalfAMetre) {
  const SoccerTask task = keepaway_task({3, 0});
  TaskJudge judge(task);
  const std::vector<Eigen::Vector2d> keepers{{0, -9}, {-9, 9}, {9, 9}};
  auto with_taker = [&](const Eigen::Vector2d& taker) {
    auto r = keepers;
    r.push_back(taker);
    return truth({0, -8.7}, r);
  };
  CycleOutcome o = judge.judge(0.0, with_taker({0.6, -8.7}));
  EXPECT_EQ(o.end, TaskEnd::kNone);
  EXPECT_EQ(o.reward, 0.0F);
  o = judge.judge(0.04, with_taker({0.45, -8.7}));
  EXPECT_EQ(o.end, TaskEnd::kOpponentAtBall);
  EXPECT_EQ(o.reward, -10.0F);
}

TEST(TaskJudge, ABallOutOfTheFieldEndsTheEpisodeWithoutReward) {
  const SoccerTask task = passing_task();
  TaskJudge judge(task);
  const std::vector<Eigen::Vector2d> players{{0, -9}, {-9, 9}, {9, 9}};
  EXPECT_EQ(judge.judge(0.0, truth({0, -9.9}, players)).end, TaskEnd::kNone);
  const CycleOutcome o = judge.judge(0.04, truth({0, -10.1}, players));
  EXPECT_EQ(o.end, TaskEnd::kBallOut);
  EXPECT_EQ(o.reward, 0.0F);
}

TEST(TaskJudge, NothingIsJudgedWithoutCompleteGroundTruth) {
  const SoccerTask task = keepaway_task();
  TaskJudge judge(task);
  FieldTruth t = truth({0, -8.7}, {{0, -9}, {-9, 9}, {9, 9}});
  t.robots.emplace_back(std::nullopt);  // the taker not in the scene (yet)
  EXPECT_EQ(judge.judge(0.0, t).end, TaskEnd::kNone);
}

}  // namespace
}  // namespace ssl::gym
