// The skills on the in-process stand-in, whose physics reproduces the real server's: measured
// against ground truth from the trainer port.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solo_robot.hpp"

namespace ssl::behaviors {
namespace {

using agent::BehaviourId;
using agent::Decision;
using testing::SoloRobot;

Decider constant(Decision d) {
  return [d](const agent::WorldState&) { return d; };
}

class SkillsOnStandin : public ::testing::TestWithParam<int> {};

TEST_P(SkillsOnStandin, StandStaysUprightTenSeconds) {
  SoloRobot robot(GetParam(), constant(Decision::stand()));
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot.place(-2, 0, 0);
  double lowest = 1;
  for (int i = 0; i < 500; ++i) {
    robot.cycle();
    if (i % 25 == 0) lowest = std::min(lowest, robot.truth().uprightness);
  }
  const auto t = robot.truth();
  std::printf("stand type %d: uprightness min %.3f, torso z %.3f m, drift %.3f m\n", GetParam(), lowest,
              t.torso_m.z(), std::hypot(t.torso_m.x() + 2, t.torso_m.y()));
  EXPECT_GT(lowest, 0.9);
  EXPECT_LT(std::hypot(t.torso_m.x() + 2, t.torso_m.y()), 0.1);
}

TEST_P(SkillsOnStandin, WalkForwardFiveSecondsWithoutFalling) {
  Decision walk = Decision::walk_to({{10, 0}, 0});
  SoloRobot robot(GetParam(), constant(Decision::stand()));
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot.place(-8, 0, 0);
  robot.run(25);
  const auto start = robot.truth();
  robot.player().set_decider(constant(walk));
  double lowest = 1;
  for (int i = 0; i < 250; ++i) {
    robot.cycle();
    if (i % 10 == 0) lowest = std::min(lowest, robot.truth().uprightness);
  }
  const auto end = robot.truth();
  const double dx = end.torso_m.x() - start.torso_m.x();
  std::printf("walk type %d: %.3f m forward in 5 s (%.3f m/s), lateral %.3f m, uprightness min %.3f\n", GetParam(),
              dx, dx / 5, end.torso_m.y() - start.torso_m.y(), lowest);
  EXPECT_GT(lowest, 0.8) << "fell while walking";
  EXPECT_GT(dx, 0.3);
}

INSTANTIATE_TEST_SUITE_P(AllTypes, SkillsOnStandin, ::testing::Values(0, 1, 2, 3, 4));

}  // namespace
}  // namespace ssl::behaviors
