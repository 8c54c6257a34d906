// The skills on the in-process stand-in, whose physics reproduces the real server's: measured
// against ground truth from the trainer port.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fall_helpers.hpp"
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

// Get-up from the front and from the back: lying (by the agent's own fall state), then upright
// again within 10 s, and still upright a second later.
void get_up_from(int type, bool front) {
  SoloRobot robot(type, constant(Decision::stand()));
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot.place(-2, 0, 0);
  robot.run(25);
  ASSERT_TRUE(testing::tip_over(robot, front)) << "could not lie the robot down";
  robot.run(10);  // let it come to rest
  int cycles = 0;
  int upright_for = 0;
  while (cycles < 500 && upright_for < 50) {
    robot.cycle();
    ++cycles;
    const bool up = robot.player().world().self.fall == agent::FallState::kUpright &&
                    robot.player().registry().current() != BehaviourId::kGetUp;
    upright_for = up ? upright_for + 1 : 0;
    if (std::getenv("SSL_DEBUG_FALL") && cycles % 10 == 0) {
      const auto t = robot.truth();
      std::printf("  %.2f s: upright %.2f z %.2f fall %d\n", 0.02 * cycles, t.uprightness, t.torso_m.z(),
                  static_cast<int>(robot.player().world().self.fall));
    }
  }
  const auto t = robot.truth();
  std::printf("get-up type %d from %s: %.2f s, uprightness %.3f, torso z %.3f m\n", type, front ? "front" : "back",
              0.02 * (cycles - upright_for), t.uprightness, t.torso_m.z());
  EXPECT_EQ(upright_for, 50) << "not upright within 10 s";
  EXPECT_GT(t.uprightness, 0.9);
}

TEST_P(SkillsOnStandin, GetUpFromFront) { get_up_from(GetParam(), true); }
TEST_P(SkillsOnStandin, GetUpFromBack) { get_up_from(GetParam(), false); }

INSTANTIATE_TEST_SUITE_P(AllTypes, SkillsOnStandin, ::testing::Values(0, 1, 2, 3, 4));

}  // namespace
}  // namespace ssl::behaviors
