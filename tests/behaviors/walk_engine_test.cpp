// The walk engine's blend between the slow and the fast gait: bounded per step, following the
// forward speed asked for, and back to the slow gait (and its stand) when stopping; the turn
// per step; the swing's profile; the arms' swing; the support foot's roll off its heel; the
// quicker limits of a start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "behaviors/motion/walk_engine.hpp"
#include "server_bridge/robot/robot_model.hpp"
#include "skills_xml.hpp"

namespace ssl::behaviors {
namespace {

TEST(WalkEngine, BlendsIntoTheFastGaitABoundedAmountPerStep) {
  const SkillParams& params = default_skill_params(0);
  ASSERT_TRUE(params.fast_walk.enabled) << "type 0 ships a fast gait";
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine engine(fk, params);
  const agent::TorsoTilt level{};
  const WalkCommand full{engine.max_speed().forward_m_s, 0, 0};
  EXPECT_GT(engine.max_speed().forward_m_s, engine.precise_speed().forward_m_s);

  double last = 0;
  int steps = 0;
  for (int i = 0; i < 200; ++i) {
    engine.step(full, 0.02, level);
    if (engine.blend() != last) {
      EXPECT_LE(engine.blend() - last, params.fast_walk.speed_up_blend_per_step + 1e-9);
      last = engine.blend();
      ++steps;
    }
  }
  EXPECT_DOUBLE_EQ(engine.blend(), 1.0) << "full speed walks in the fast gait";
  EXPECT_GE(steps, static_cast<int>(1.0 / params.fast_walk.speed_up_blend_per_step)) << "reached over steps";

  // Within the slow gait's own speed range the slow gait walks.
  WalkEngine slow(fk, params);
  for (int i = 0; i < 200; ++i) slow.step({0.5 * slow.precise_speed().forward_m_s, 0, 0}, 0.02, level);
  EXPECT_DOUBLE_EQ(slow.blend(), 0.0);

  // A stop from full speed walks out the steps and ends in the slow gait's stand.
  for (int i = 0; i < 300 && !engine.at_rest(); ++i) {
    engine.step({}, 0.02, level);
    EXPECT_LE(last - engine.blend(), params.fast_walk.blend_per_step + 1e-9);
    last = engine.blend();
  }
  EXPECT_TRUE(engine.at_rest());
  EXPECT_DOUBLE_EQ(engine.blend(), 0.0);
}

// Every step of a start from rest to full speed and of the stop after it: (blend, forward step).
struct StepMade {
  double blend, forward_m;
};
std::vector<StepMade> start_and_stop(const SkillParams& params, bool stopping) {
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine engine(fk, params);
  const WalkCommand full{engine.max_speed().forward_m_s, 0, 0};
  std::vector<StepMade> steps;
  auto record = [&] {
    if (steps.empty() || steps.back().blend != engine.blend() ||
        steps.back().forward_m != engine.step_forward_m())
      steps.push_back({engine.blend(), engine.step_forward_m()});
  };
  for (int i = 0; i < 150; ++i) {
    engine.step(full, 0.02, agent::TorsoTilt{});
    record();
  }
  if (stopping) {
    steps.clear();
    for (int i = 0; i < 300 && !engine.at_rest(); ++i) {
      engine.step({}, 0.02, agent::TorsoTilt{});
      record();
    }
  }
  return steps;
}

TEST(WalkEngine, SpeedsUpByItsOwnLimitsAndSlowsDownByTheOthers) {
  SkillParams params = default_skill_params(0);
  params.fast_walk.blend_per_step = params.fast_walk.speed_up_blend_per_step = 0.25;
  params.fast_walk.step_change_m = params.fast_walk.speed_up_step_change_m = 0.03;
  const auto tuned_start = start_and_stop(params, false), tuned_stop = start_and_stop(params, true);
  params.fast_walk.speed_up_blend_per_step = 1.0;
  params.fast_walk.speed_up_step_change_m = 0.1;
  const auto quick_start = start_and_stop(params, false), quick_stop = start_and_stop(params, true);

  ASSERT_FALSE(tuned_start.empty());
  ASSERT_FALSE(quick_start.empty());
  // The first step from rest: a quarter of the way into the fast gait and 2-3 cm long, or
  // straight into it and 10 cm long.
  EXPECT_NEAR(tuned_start.front().blend, 0.25, 1e-9);
  EXPECT_LT(tuned_start.front().forward_m, 0.031);
  EXPECT_DOUBLE_EQ(quick_start.front().blend, 1.0);
  EXPECT_NEAR(quick_start.front().forward_m, 0.1, 1e-9);
  const double longest = params.fast_walk.max_forward_m;
  auto steps_to_longest = [&](const std::vector<StepMade>& s) {
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i].forward_m >= longest - 1e-9) return static_cast<int>(i) + 1;
    return -1;
  };
  std::printf(
      "figure: steps from rest to the longest step: %d with the tuned limits, %d speeding up quicker\n",
      steps_to_longest(tuned_start), steps_to_longest(quick_start));
  EXPECT_EQ(steps_to_longest(quick_start), static_cast<int>(std::ceil(longest / 0.1)));
  EXPECT_GT(steps_to_longest(tuned_start), steps_to_longest(quick_start) + 2);
  // The stop is the same either way: the speed-up limits leave it alone.
  ASSERT_EQ(tuned_stop.size(), quick_stop.size());
  for (std::size_t i = 0; i < tuned_stop.size(); ++i) {
    EXPECT_DOUBLE_EQ(tuned_stop[i].blend, quick_stop[i].blend) << "step " << i;
    EXPECT_DOUBLE_EQ(tuned_stop[i].forward_m, quick_stop[i].forward_m) << "step " << i;
  }
  // So is a walk that speeds up from steps it is already making: turning on the spot, then
  // asked for full speed, it blends in by the tuned limit.
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine turning(fk, params);
  for (int i = 0; i < 50; ++i) turning.step({0, 0, 0.5}, 0.02, agent::TorsoTilt{});
  ASSERT_FALSE(turning.at_rest());
  double blend = turning.blend(), rise = 0;
  for (int i = 0; i < 150; ++i) {
    turning.step({turning.max_speed().forward_m_s, 0, 0}, 0.02, agent::TorsoTilt{});
    rise = std::max(rise, turning.blend() - blend);
    blend = turning.blend();
  }
  EXPECT_DOUBLE_EQ(blend, 1.0);
  EXPECT_LE(rise, params.fast_walk.blend_per_step + 1e-9);
}

// The hip yaw-pitch joints a gait asks for over two seconds of a command: how far it opens a
// foot to turn.
double widest_hip_yaw(const WalkCommand& c) {
  const SkillParams& params = default_skill_params(0);
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine engine(fk, params);
  double widest = 0;
  for (int i = 0; i < 100; ++i) {
    const JointTargets t = engine.step(c, 0.02, agent::TorsoTilt{});
    for (auto j : {server_bridge::JointId::kLHipYawPitch, server_bridge::JointId::kRHipYawPitch})
      widest = std::max(widest, std::abs(t[j].value_or(0.0)));
  }
  return widest;
}

TEST(WalkEngine, TurnsFurtherPerStepOnTheSpotThanWalking) {
  const SkillParams& params = default_skill_params(0);
  ASSERT_GT(params.walk.turn_in_place_rad, params.walk.max_turn_rad)
      << "type 0 ships a wider turn on the spot";
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  const WalkEngine engine(fk, params);
  EXPECT_GT(engine.max_speed().turn_rad_s, engine.walking_turn_rad_s());
  const double on_the_spot = widest_hip_yaw({0, 0, engine.max_speed().turn_rad_s});
  const double walking =
      widest_hip_yaw({engine.precise_speed().forward_m_s, 0, engine.max_speed().turn_rad_s});
  EXPECT_GT(on_the_spot, 1.5 * walking);
}

// The fastest a full-speed walk asks a hip pitch to turn between two cycles, with the swing
// profile `flat` (and every other number as type 0 ships them).
double fastest_hip_pitch_rate(double flat) {
  SkillParams params = default_skill_params(0);
  params.fast_walk.swing_flat = flat;
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine engine(fk, params);
  const WalkCommand full{engine.max_speed().forward_m_s, 0, 0};
  double fastest = 0, last = 0;
  for (int i = 0; i < 250; ++i) {
    const double now =
        engine.step(full, 0.02, agent::TorsoTilt{})[server_bridge::JointId::kLHipPitch].value_or(0.0);
    if (i > 100) fastest = std::max(fastest, std::abs(now - last) / 0.02);  // in the fast gait
    last = now;
  }
  for (int i = 0; i < 300 && !engine.at_rest(); ++i) engine.step({}, 0.02, agent::TorsoTilt{});
  EXPECT_TRUE(engine.at_rest()) << "flat " << flat;
  return fastest;
}

TEST(WalkEngine, AFlatterSwingAsksLessTopJointSpeedForTheSameStep) {
  const double eased = fastest_hip_pitch_rate(0), flat = fastest_hip_pitch_rate(0.6);
  std::printf("figure: type 0 hip pitch target at most %.2f rad/s eased, %.2f with swing_flat 0.6\n", eased,
              flat);
  EXPECT_LT(flat, 0.9 * eased) << "eased " << eased << " rad/s, flat " << flat << " rad/s";
  EXPECT_GT(flat, 0.5 * eased) << "the same step still has to be swung";
}

// The smallest skills file with a fast gait whose <fast_walk> ends in `extra`.
std::string with_fast_walk(std::string_view extra) {
  std::string xml = testing::skills_xml(
      R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07">)"
      R"(<frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></kick>)");
  const auto walk_end = xml.find("/>", xml.find("<walk ")) + 2;
  xml.insert(walk_end, R"(
<fast_walk step_period_s="0.16" double_support="0.03" lift_m="0.05" sway_m="0.01" max_forward_m="0.16" )"
                       R"(step_change_m="0.04" balance_gain="0" foot_height_m="0.32" foot_forward_m="-0.02" )"
                       R"(foot_spread_m="0" torso_lean_deg="5" blend_per_step="0.4")" +
                           std::string(extra) + "/>");
  return xml;
}

TEST(WalkEngine, TheSwingProfileIsReadAndCheckedAndEasedByDefault) {
  EXPECT_EQ(parse_skill_params(with_fast_walk(""), "eased.xml").fast_walk.swing_flat, 0);
  EXPECT_EQ(parse_skill_params(with_fast_walk(R"( swing_flat="0.4")"), "flat.xml").fast_walk.swing_flat, 0.4);
  EXPECT_THROW(parse_skill_params(with_fast_walk(R"( swing_flat="1.2")"), "bad.xml"), std::exception);
}

TEST(WalkEngine, TheArmsSwingAgainstTheLegsInTheFastGaitOnly) {
  SkillParams params = default_skill_params(0);
  params.fast_walk.arm_swing_rad_per_m = 4;
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine engine(fk, params);
  const WalkCommand full{engine.max_speed().forward_m_s, 0, 0};
  const double rest = params.posture.arm_pitch_rad;
  double widest = 0, product = 0, left_sq = 0, right_sq = 0;
  for (int i = 0; i < 250; ++i) {
    const JointTargets t = engine.step(full, 0.02, agent::TorsoTilt{});
    if (i <= 100) continue;  // in the fast gait from here
    const double l = *t[server_bridge::JointId::kLShoulderPitch] - rest;
    const double r = *t[server_bridge::JointId::kRShoulderPitch] - rest;
    widest = std::max({widest, std::abs(l), std::abs(r)});
    product += l * r;
    left_sq += l * l;
    right_sq += r * r;
  }
  // Half a step ahead of its place and half behind: 4 rad/m of half the longest step each way.
  const double half_step_rad = 4 * params.fast_walk.max_forward_m / 2;
  EXPECT_NEAR(widest, half_step_rad, 0.25 * half_step_rad);
  EXPECT_LT(product / std::sqrt(left_sq * right_sq), -0.8) << "one arm forward while the other is back";

  WalkEngine slow(fk, params);
  for (int i = 0; i < 100; ++i) {
    const JointTargets t =
        slow.step({0.5 * slow.precise_speed().forward_m_s, 0, 0}, 0.02, agent::TorsoTilt{});
    EXPECT_DOUBLE_EQ(*t[server_bridge::JointId::kLShoulderPitch], rest) << "the slow gait holds its arms";
  }
  EXPECT_EQ(parse_skill_params(with_fast_walk(""), "still.xml").fast_walk.arm_swing_rad_per_m, 0);
  EXPECT_EQ(parse_skill_params(with_fast_walk(R"( arm_swing_rad_per_m="-3")"), "arms.xml")
                .fast_walk.arm_swing_rad_per_m,
            -3);
}

// Over a full-speed walk of `type` with the support foot rolling `toe_off_deg` off its heel, in
// the level frame (the lean taken out): the most the heel edge of a sole on the ground rises
// above the sole's front edge (on type 4, the toe's), with the sole's length from the heel to
// the edge it turns about (on type 4, the toe joint); the most the toe's own two edges then
// differ; and the lowest any front edge goes under a flat sole's height.
struct Roll {
  double heel_over_front_m = 0;
  double lever_m = 0;
  double toe_tilt_m = 0;
  double deepest_m = 0;
};
Roll widest_roll(int type, double toe_off_deg) {
  SkillParams params = default_skill_params(type);
  params.fast_walk.toe_off_rad = toe_off_deg * std::numbers::pi / 180;
  params.fast_walk.toe_off_share = 1;  // rising over the whole step: see the bounds below
  // The balance term pitches both ankles against a torso off its lean; this torso is level.
  params.walk.balance_gain = params.fast_walk.balance_gain = 0;
  const auto& model = server_bridge::nao_model(type);
  const agent::ForwardKinematics fk(model);
  WalkEngine engine(fk, params);
  const WalkCommand full{engine.max_speed().forward_m_s, 0, 0};
  const Eigen::Matrix3d unlean(
      Eigen::AngleAxisd(-params.fast_walk.torso_lean_rad, Eigen::Vector3d::UnitX()).toRotationMatrix());
  agent::JointAngles angles{};
  Roll widest;
  for (int i = 0; i < 250; ++i) {
    const JointTargets t = engine.step(full, 0.02, agent::TorsoTilt{});
    for (std::size_t j = 0; j < angles.size(); ++j) angles[j] = t.angle_rad[j].value_or(0.0);
    if (i <= 100) continue;  // in the fast gait from here
    const auto poses = fk.compute(angles);
    for (bool left : {true, false}) {
      const int foot = left ? fk.left_foot_body() : fk.right_foot_body();
      const int toe = left ? fk.left_toe_body() : fk.right_toe_body();
      const auto& fb = model.bodies[static_cast<std::size_t>(foot)];
      const Eigen::Vector3d half = fb.box_size_m / 2;
      const Eigen::Vector3d heel = unlean * (poses[foot] * Eigen::Vector3d(0, -half.y(), -half.z()));
      Eigen::Vector3d front = unlean * (poses[foot] * Eigen::Vector3d(0, half.y(), -half.z()));
      double lever = fb.box_size_m.y(), toe_tilt = 0;
      if (toe >= 0) {
        const Eigen::Vector3d th = model.bodies[static_cast<std::size_t>(toe)].box_size_m / 2;
        front = unlean * (poses[toe] * Eigen::Vector3d(0, th.y(), -th.z()));
        toe_tilt = std::abs(front.z() - (unlean * (poses[toe] * Eigen::Vector3d(0, -th.y(), -th.z()))).z());
        const auto& joint = *model.joint(left ? JointId::kLToe : JointId::kRToe);
        lever = joint.anchor_m.y() - (fb.centre_m.y() - half.y());
      }
      // The gait puts a support foot's centre foot_height_m below the torso, so a flat sole
      // lies half the foot's thickness lower.
      const double above_flat = front.z() - (-params.fast_walk.foot_height_m - half.z());
      widest.deepest_m = std::min(widest.deepest_m, above_flat);
      if (above_flat > 2e-3) continue;  // a swinging foot
      if (heel.z() - front.z() > widest.heel_over_front_m) {
        widest.heel_over_front_m = heel.z() - front.z();
        widest.lever_m = lever;
        widest.toe_tilt_m = toe_tilt;
      }
    }
  }
  return widest;
}

TEST(WalkEngine, TheSupportFootRollsOffItsHeelOverTheFrontOfItsSole) {
  for (int type : {0, 4}) {
    SCOPED_TRACE(type);
    const Roll flat = widest_roll(type, 0);
    EXPECT_LT(flat.heel_over_front_m, 2e-3) << "without a roll the soles stay flat";
    const Roll rolled = widest_roll(type, 20);
    // 20 degrees at the longest step's end (type 0's sole is 0.16 m long: 5.5 cm). A step
    // lasts whole cycles, and its last one comes up to a cycle short of its end (0.02 s of the
    // 0.16 s steps), where the roll, eased over the whole step, has 96 % of its way behind it.
    const double full = rolled.lever_m * std::sin(20 * std::numbers::pi / 180);
    EXPECT_GT(rolled.heel_over_front_m, 0.8 * full);
    EXPECT_LT(rolled.heel_over_front_m, full + 2e-3);
    EXPECT_GT(rolled.deepest_m, -2e-3) << "the foot turns about its front, not into the ground";
    EXPECT_LT(rolled.toe_tilt_m, 2e-3) << "type 4's toe stays flat while the foot turns about it";
    std::printf(
        "figure: type %d heel %.4f m over the front, turning about a point %.3f m ahead of it; "
        "toe edges %.4f m apart in height; a front edge at most %.4f m under a flat sole\n",
        type, rolled.heel_over_front_m, rolled.lever_m, rolled.toe_tilt_m, -rolled.deepest_m);
  }
  EXPECT_NEAR(parse_skill_params(with_fast_walk(R"( toe_off_deg="15")"), "toe.xml").fast_walk.toe_off_rad,
              15 * std::numbers::pi / 180, 1e-12);
  EXPECT_EQ(parse_skill_params(with_fast_walk(""), "flat.xml").fast_walk.toe_off_rad, 0);
  EXPECT_THROW(parse_skill_params(with_fast_walk(R"( toe_off_deg="60")"), "bad.xml"), std::exception);
  EXPECT_THROW(parse_skill_params(with_fast_walk(R"( toe_off_share="0")"), "bad.xml"), std::exception);
}

TEST(WalkEngine, TheSpeedUpLimitsAreReadAndCheckedAndTheOthersByDefault) {
  const auto plain = parse_skill_params(with_fast_walk(""), "plain.xml").fast_walk;
  EXPECT_EQ(plain.speed_up_blend_per_step, plain.blend_per_step);
  EXPECT_EQ(plain.speed_up_step_change_m, plain.step_change_m);
  const auto quick =
      parse_skill_params(with_fast_walk(R"( speed_up_blend_per_step="1" speed_up_step_change_m="0.08")"),
                         "q.xml")
          .fast_walk;
  EXPECT_EQ(quick.speed_up_blend_per_step, 1.0);
  EXPECT_EQ(quick.speed_up_step_change_m, 0.08);
  EXPECT_EQ(quick.blend_per_step, 0.4);
  EXPECT_THROW(parse_skill_params(with_fast_walk(R"( speed_up_blend_per_step="0")"), "bad.xml"),
               std::exception);
  EXPECT_THROW(parse_skill_params(with_fast_walk(R"( speed_up_step_change_m="0.5")"), "bad.xml"),
               std::exception);
}

}  // namespace
}  // namespace ssl::behaviors
