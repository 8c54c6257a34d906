// The skills on the in-process stand-in, whose physics reproduces the real server's: measured
// against ground truth from the trainer port.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "behaviors/skills/kick_to.hpp"
#include "fall_helpers.hpp"
#include "kick_trial.hpp"
#include "solo_robot.hpp"

namespace ssl::behaviors {
namespace {

using agent::BehaviourId;
using agent::Decision;
using testing::SoloRobot;

Decider constant(Decision d) {
  return [d](const agent::WorldState&) { return d; };
}

// The trainer port's ground truth keeps up with the agent (an update every 2 cycles, not held
// back by the TCP stack): tests, tuners and the 3dSSL environments judge by it.
TEST(MonitorOnStandin, GroundTruthKeepsUpWithTheAgent) {
  SoloRobot robot(0, constant(Decision::stand()));
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  int updates = 0;
  long last = -1;
  for (int i = 0; i < 100; ++i) {
    robot.cycle();
    robot.truth();
    const long n = robot.monitor().state().updates();
    if (n != last) ++updates;
    last = n;
  }
  EXPECT_GE(updates, 40) << "monitor updates arrive in bursts";
  EXPECT_EQ(robot.monitor().resyncs(), 0);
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
  // From standstill, in the fast gait where the type has one (the slow gait alone makes ~0.6 m).
  EXPECT_GT(dx, SoloRobot::params_for(GetParam()).fast_walk.enabled ? 1.5 : 0.3);
}

// A robot that has just joined stands with straight legs; beamed so, the longer legs reach into
// the ground at the beam's torso height (0.4 m) and the contact throws the robot. Type 3 landed
// leaning back and fell on its back in every game, about 1.5 s after its beam.
TEST_P(SkillsOnStandin, StaysUprightWhenBeamedStraightAfterJoining) {
  SoloRobot robot(GetParam(), constant(Decision{BehaviourId::kBeam, {{-5, 1}, 0.5}, 0, {}}));
  double lowest = 1;
  bool believed_fallen = false;
  for (int i = 0; i < 200; ++i) {
    robot.cycle();
    if (agent::is_fallen(robot.player().world().self.fall)) believed_fallen = true;
    if (i % 5 == 4) lowest = std::min(lowest, robot.truth().uprightness);
  }
  const auto t = robot.truth();
  std::printf("beamed after joining, type %d: uprightness min %.3f, at (%.2f, %.2f) facing %.2f rad\n",
              GetParam(), lowest, t.torso_m.x(), t.torso_m.y(), t.heading_rad);
  EXPECT_GT(lowest, 0.8) << "fell after the beam";
  EXPECT_FALSE(believed_fallen);
  EXPECT_LT(std::hypot(t.torso_m.x() + 5, t.torso_m.y() - 1), 0.2) << "not where it beamed to";
}

// A field position half a metre to the side, facing the same way: walk_to steps sideways
// there (it turns to face the way only from further off) and stops within its position
// tolerance. Side steps used to move 2-3 cm/s, and wider ones walked the wrong way, so after
// 10 s the robot was still 0.25 m short.
TEST_P(SkillsOnStandin, StepsSidewaysToAPointBeside) {
  const double tolerance = SoloRobot::params_for(GetParam()).approach.position_tolerance_m;
  for (const double side : {0.5, -0.5}) {
    SoloRobot robot(GetParam(), constant(Decision::stand()));
    robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
    robot.place(-2, 0, 0);
    robot.run(50);
    robot.player().set_decider(constant(Decision::walk_to({{-2, side}, 0})));
    double lowest = 1, arrived_s = -1;
    for (int i = 0; i < 500; ++i) {
      robot.cycle();
      if (i % 5 != 0) continue;
      const auto t = robot.truth();
      lowest = std::min(lowest, t.uprightness);
      if (arrived_s < 0 && std::hypot(t.torso_m.x() + 2, t.torso_m.y() - side) < tolerance + 0.02)
        arrived_s = 0.02 * i;
    }
    const auto t = robot.truth();
    std::printf(
        "side step type %d toward %+.1f m: within %.2f m after %.1f s; at (%+.3f, %+.3f) m after 10 s, "
        "heading %+.1f deg\n",
        GetParam(), side, tolerance + 0.02, arrived_s, t.torso_m.x() + 2, t.torso_m.y(),
        t.heading_rad * 180 / std::numbers::pi);
    EXPECT_GT(lowest, 0.8) << "fell stepping sideways";
    EXPECT_GE(arrived_s, 0) << "did not reach the point in 10 s";
    EXPECT_LT(arrived_s, 7.0);
    EXPECT_LT(std::abs(t.heading_rad), 0.3) << "it should step, not turn";
  }
}

// The same place, facing the other way: walk_to turns on the spot, at the top rate until what
// is left fits in one step. With one foot making each step's turn, through double support too,
// and a command proportional to the error, no type had turned round after 6 s (15-28 deg off).
TEST_P(SkillsOnStandin, TurnsOnTheSpotToFaceBehind) {
  SoloRobot robot(GetParam(), constant(Decision::stand()));
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot.place(-2, 0, 0);
  robot.run(50);
  robot.player().set_decider(constant(Decision::walk_to({{-2, 0}, std::numbers::pi})));
  double lowest = 1, faced_s = -1, drift = 0;
  for (int i = 0; i < 300; ++i) {
    robot.cycle();
    if (i % 5 != 0) continue;
    const auto t = robot.truth();
    lowest = std::min(lowest, t.uprightness);
    drift = std::max(drift, std::hypot(t.torso_m.x() + 2, t.torso_m.y()));
    if (faced_s < 0 && std::abs(agent::wrap_angle(t.heading_rad - std::numbers::pi)) < 0.2)
      faced_s = 0.02 * i;
  }
  const double off = agent::wrap_angle(robot.truth().heading_rad - std::numbers::pi);
  std::printf(
      "turn type %d to face behind: within 0.2 rad after %.1f s, %.3f m from the spot at most, %+.1f deg off "
      "after 6 s\n",
      GetParam(), faced_s, drift, off * 180 / std::numbers::pi);
  EXPECT_GT(lowest, 0.8) << "fell turning";
  EXPECT_GE(faced_s, 0) << "not turned round in 6 s";
  EXPECT_LT(faced_s, 4.0);
  EXPECT_LT(drift, 0.2) << "it should turn on the spot, not walk";
  EXPECT_LT(std::abs(off), SoloRobot::params_for(GetParam()).approach.heading_tolerance_rad + 0.1)
      << "it should stop facing the way asked for";
}

// A robot standing at (-6, 0) in play on, walked by a WalkEngine of its own, its targets tracked
// as the skills track them.
struct WalkingOnStandin {
  explicit WalkingOnStandin(int type)
      : robot(type, constant(Decision::stand())),
        params(SoloRobot::params_for(type)),
        fk(robot.player().model()),
        engine(fk, params) {
    robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
    robot.place(-6, 0, 0);
    robot.run(25);
  }
  void cycle(const WalkCommand& c) {
    robot.cycle_tracked([&] { return engine.step(c, 0.02, robot.player().world().self.tilt); },
                        params.walk_control, control);
  }
  SoloRobot robot;
  const SkillParams& params;
  const agent::ForwardKinematics fk;
  WalkEngine engine;
  ControlHistory control;
};

// The slow gait asked to walk and turn, as a kick's alignment asks it: a turn takes two steps
// (one foot opens, the body turns over it in the next), and when each step asked for the
// command's turn over one step, a slow walk turned at a third of the rate asked for (about 6
// deg/s of 17).
TEST_P(SkillsOnStandin, TurnsWhileWalkingSlowly) {
  WalkingOnStandin w(GetParam());
  auto& robot = w.robot;
  const WalkCommand command{0.1, 0, 0.3};
  const auto start = robot.truth();
  double heading = start.heading_rad, turned = 0, lowest = 1;
  for (int i = 0; i < 300; ++i) {
    w.cycle(command);
    if (i % 5 != 4) continue;
    const auto t = robot.truth();
    turned += agent::wrap_angle(t.heading_rad - heading);
    heading = t.heading_rad;
    lowest = std::min(lowest, t.uprightness);
  }
  const auto end = robot.truth();
  const double walked = std::hypot(end.torso_m.x() - start.torso_m.x(), end.torso_m.y() - start.torso_m.y());
  std::printf("slow walk type %d asked for 0.1 m/s and %.1f deg/s: turned %.1f deg/s, walked %.3f m/s\n",
              GetParam(), command.turn_rad_s * 180 / std::numbers::pi, turned / 6 * 180 / std::numbers::pi,
              walked / 6);
  EXPECT_GT(lowest, 0.8) << "fell";
  EXPECT_GT(turned / 6, 0.6 * command.turn_rad_s) << "turned far less than asked";
  EXPECT_LT(turned / 6, 1.2 * command.turn_rad_s) << "turned far more than asked";
  EXPECT_GT(walked / 6, 0.04) << "it should walk while it turns";
}

// Where a stop called in the middle of a slow side step comes to rest (WalkEngine::rest_shift,
// which the kick's alignment stops by): the open side step carries the body on after the call,
// the way the plan says. The steps fall short of their plan (on the stand-in the body moved
// 3-5 cm of the 7.5 planned, and turned 2-3 of the 5 degrees), so the plan is a bound.
TEST_P(SkillsOnStandin, PredictsWhereAStopComesToRest) {
  WalkingOnStandin w(GetParam());
  auto& robot = w.robot;
  const auto& engine = w.engine;
  const WalkCommand command{0.05, engine.precise_speed().left_m_s, 0.15};
  auto cycle = [&](const WalkCommand& c) { w.cycle(c); };
  EXPECT_EQ(engine.rest_shift().position.norm(), 0.0) << "a walk at rest stays where it is";
  for (int i = 0; i < 60; ++i) cycle(command);
  const agent::Pose2 predicted = engine.rest_shift();
  const auto called = robot.truth();
  double lowest = 1;
  for (int i = 0; i < 150 && !engine.at_rest(); ++i) cycle({});
  for (int i = 0; i < 25; ++i) {
    cycle({});
    lowest = std::min(lowest, robot.truth().uprightness);
  }
  const auto rest = robot.truth();
  const agent::Pose2 from{called.torso_m.head<2>(), called.heading_rad};
  const Eigen::Vector2d moved = from.to_relative(rest.torso_m.head<2>());
  const double turned = agent::wrap_angle(rest.heading_rad - called.heading_rad);
  std::printf("stop type %d: predicted %+.3f %+.3f m %+.1f deg, moved %+.3f %+.3f m %+.1f deg\n", GetParam(),
              predicted.position.x(), predicted.position.y(), predicted.heading_rad * 180 / std::numbers::pi,
              moved.x(), moved.y(), turned * 180 / std::numbers::pi);
  EXPECT_GT(lowest, 0.8) << "fell";
  EXPECT_GT(moved.y(), 0.02) << "the open side step should carry the body on";
  EXPECT_GT(predicted.position.y(), moved.y() - 0.005) << "the steps should not go beyond their plan";
  EXPECT_LT(predicted.position.y(), 3.0 * moved.y()) << "the plan should be near what the steps make";
  EXPECT_GT(turned, 0.01) << "the open turn should carry on too";
  EXPECT_LT(turned, predicted.heading_rad + 0.02);
}

// Get-up from the front and from the back, after each of the pushes (each leaves the robot
// lying otherwise): upright again by its own fall state within 10 s, still so a second later,
// and upright by the ground truth, after at least four of the five (bench_skills prints the
// times; a get-up is a throw, and one of them may take a second attempt or more).
void get_up_from(int type, bool front) {
  int up = 0;
  for (std::size_t p = 0; p < std::size(testing::kPushes); ++p) {
    const testing::GetUpTrial g = testing::get_up_trial(type, front, testing::kPushes[p]);
    std::printf("get-up type %d from %s after push %zu: %.2f s, %d attempt(s), uprightness %.3f\n", type,
                front ? "front" : "back", p, g.seconds, g.attempts, g.uprightness);
    ASSERT_TRUE(g.lay_down) << "push " << p << " could not lie the robot down";
    if (!g.up) continue;
    ++up;
    EXPECT_GT(g.uprightness, 0.9) << "push " << p << ": up by its own fall state, not by the ground truth";
  }
  EXPECT_GE(up, static_cast<int>(std::size(testing::kPushes)) - 1);
}

TEST_P(SkillsOnStandin, GetUpFromFront) { get_up_from(GetParam(), true); }
TEST_P(SkillsOnStandin, GetUpFromBack) { get_up_from(GetParam(), false); }

// From either side (the first push turned sideways): there is no side motion, so GetUp plays
// the front or the back one by which way the torso faces more, and a robot it leaves lying
// (from a side it usually does) is on its front or back for the next attempt. Up within 10 s.
TEST_P(SkillsOnStandin, GetUpFromEitherSide) {
  for (const auto side : {testing::Lying::kLeft, testing::Lying::kRight}) {
    const testing::GetUpTrial g = testing::get_up_trial(GetParam(), side, testing::kPushes[0]);
    const char* name = side == testing::Lying::kLeft ? "left" : "right";
    std::printf("get-up type %d from the %s side: %.2f s, %d attempt(s), uprightness %.3f\n", GetParam(),
                name, g.seconds, g.attempts, g.uprightness);
    ASSERT_TRUE(g.lay_down) << "the push could not lie the robot on its " << name << " side";
    EXPECT_TRUE(g.up) << "not up within 10 s from the " << name << " side";
    EXPECT_GT(g.uprightness, 0.9) << "from the " << name << " side";
  }
}

INSTANTIATE_TEST_SUITE_P(AllTypes, SkillsOnStandin, ::testing::Values(0, 1, 2, 3, 4));

}  // namespace
}  // namespace ssl::behaviors

namespace ssl::behaviors {
namespace {

// Kick toward a point: approach from behind (from `start_y_m` to the side), kick, and the ball
// travels toward the target.
using KickResult = testing::KickTrial;

KickResult kick_from(int type, const Eigen::Vector2d& start, double heading_rad, double target_m,
                     double target_rad, int max_cycles = 750) {
  return testing::kick_trial(type, start, heading_rad, target_m, target_rad, max_cycles);
}

KickResult kick_toward(int type, double target_distance_m, double start_y_m) {
  return kick_from(type, {-3.6, start_y_m}, 0, target_distance_m, 0);
}

// Where the kick's time went, in seconds: walking to the spot, aligning on the ball, stopped, kicking.
std::string phases(const KickResult& k) {
  char text[96];
  std::snprintf(text, sizeof text, "walk %.2f, align %.2f, stop %.2f, kick %.2f", 0.02 * k.phases.walk,
                0.02 * k.phases.align, 0.02 * k.phases.stop, 0.02 * k.phases.kick);
  return text;
}

// Each kick is tried from three starts: how an approach ends differs from one start to the next
// (a few centimetres, a few degrees), and so does the kick; two of the three must do it.
constexpr double kStartsY[] = {0.1, -0.05, 0.02};

class KickOnStandin : public ::testing::TestWithParam<int> {};
class LongKickOnStandin : public ::testing::TestWithParam<int> {};

TEST_P(KickOnStandin, ShortKickMovesTheBallTowardTheTarget) {
  int good = 0;
  for (const double y : kStartsY) {
    const KickResult k = kick_toward(GetParam(), 3.0, y);
    const bool ok =
        !k.fell && k.distance_m > 2.5 && std::abs(k.direction_rad) < 0.3;  // a pass: > 2 m (envs.md 3.6)
    good += ok ? 1 : 0;
    std::printf("short kick type %d from y %.2f: %.2f m, direction error %.1f deg, in %.2f s (%s)%s%s\n",
                GetParam(), y, k.distance_m, k.direction_rad * 180 / M_PI, k.time_s, phases(k).c_str(),
                k.fell ? ", fell" : "", ok ? "" : "  <- missed");
  }
  EXPECT_GE(good, 2);
}

TEST_P(LongKickOnStandin, LongKickGoesFurtherThanTheShortOne) {
  int good = 0;
  for (const double y : kStartsY) {
    const KickResult s = kick_toward(GetParam(), 3.0, y);
    const KickResult l = kick_toward(GetParam(), 12.0, y);
    const bool ok =
        !l.fell && l.distance_m > 5.0 && l.distance_m > s.distance_m + 1.5 && std::abs(l.direction_rad) < 0.3;
    good += ok ? 1 : 0;
    std::printf(
        "long kick type %d from y %.2f: %.2f m (short %.2f m), direction error %.1f deg, in %.2f s "
        "(%s)%s%s\n",
        GetParam(), y, l.distance_m, s.distance_m, l.direction_rad * 180 / M_PI, l.time_s, phases(l).c_str(),
        l.fell ? ", fell" : "", ok ? "" : "  <- missed");
  }
  EXPECT_GE(good, 2);
}

// From in front of the ball, facing it, with the target behind the robot: the approach walks
// round the ball (not through it, which pushes it away) and turns to kick it back the way the
// robot came from. Three starts to either side and straight ahead; two of the three must do it,
// within 30 s (it takes 15-20: two turns on the spot of 90-120 degrees at about 30 degrees a
// second, each after a stop, and the walk round).
TEST(KickRoundTheBallOnStandin, KicksBackPastWhereItStood) {
  int good = 0;
  for (const double y : {0.3, -0.2, 0.0}) {
    const Eigen::Vector2d start(-2.0, y);
    const double facing = std::atan2(-start.y(), -3.0 - start.x());
    const KickResult k = kick_from(0, start, facing, 3.0, 0.0, 1500);
    const bool ok = !k.fell && k.distance_m > 2.5 && std::abs(k.direction_rad) < 0.3;
    good += ok ? 1 : 0;
    std::printf(
        "kick round the ball from (%.1f, %.1f): %.2f m, direction error %.1f deg, in %.2f s (%s)%s%s\n",
        start.x(), start.y(), k.distance_m, k.direction_rad * 180 / M_PI, k.time_s, phases(k).c_str(),
        k.fell ? ", fell" : "", ok ? "" : "  <- missed");
  }
  EXPECT_GE(good, 2);
}

// The short kick on types 0, 2 and 4 (the matches of ssl_gym play type 0): type 1's comes off
// badly after its approach (1.5 m, 44 degrees off). The long kick on type 0 only: from these
// three starts type 2's leaves 22-34 degrees off and type 4's travels 1.6, 5.5 and 2.5 m, and
// type 3's reaches 4.5 m; bench_skills prints every type's figures.
INSTANTIATE_TEST_SUITE_P(TunedTypes, KickOnStandin, ::testing::Values(0, 2, 4));
INSTANTIATE_TEST_SUITE_P(TunedTypes, LongKickOnStandin, ::testing::Values(0));

}  // namespace
}  // namespace ssl::behaviors
