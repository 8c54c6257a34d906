// The joint controller: P control toward the targets, clamped to the motor limit, and the
// lead that accounts for the command the server has still to apply.
#include <gtest/gtest.h>

#include <optional>

#include "behaviors/motion/joint_targets.hpp"
#include "behaviors/motion/skill_params.hpp"
#include "server_bridge/robot/robot_model.hpp"
#include "skills_xml.hpp"

namespace ssl::behaviors {
namespace {

using server_bridge::index_of;
using server_bridge::JointId;

// The right knee at -0.4 rad with a target of -0.5 rad, and the last command sent to it.
struct KneeCase {
  JointTargets targets;
  agent::JointAngles now{};
  JointCommands previous;
  explicit KneeCase(double previous_rad_s) {
    targets[JointId::kRKnee] = -0.5;
    now[index_of(JointId::kRKnee)] = -0.4;
    previous.velocity_rad_s[index_of(JointId::kRKnee)] = previous_rad_s;
  }
  double knee(const ControlGains& gains, bool with_previous = true) const {
    return *p_control(targets, now, server_bridge::nao_model(0), gains, with_previous ? &previous : nullptr)
                .velocity_rad_s[index_of(JointId::kRKnee)];
  }
};

TEST(JointControl, PlainPControlIgnoresThePreviousCommand) {
  const KneeCase k(-3.0);
  EXPECT_NEAR(k.knee({20, 6, 0}), 20 * -0.1, 1e-12);
  // Untargeted joints are held (velocity 0), not left moving.
  const auto c = p_control(k.targets, k.now, server_bridge::nao_model(0), {20, 6, 0}, &k.previous);
  EXPECT_EQ(*c.velocity_rad_s[index_of(JointId::kLKnee)], 0.0);
}

TEST(JointControl, LeadTakesTheErrorFromWhereTheLastCommandWillLeaveTheJoint) {
  // The last command moves the knee a further -0.05 rad before this one acts: half the error
  // is already on its way.
  const KneeCase k(-2.5);
  EXPECT_NEAR(k.knee({30, 6, 0.02}), 30 * -0.05, 1e-12);
  // Without a previous command there is nothing to predict from.
  EXPECT_NEAR(k.knee({30, 6, 0.02}, false), 30 * -0.1, 1e-12);
  // Still clamped to the controller's speed limit.
  EXPECT_NEAR(k.knee({500, 6, 0.02}), -6.0, 1e-12);
}

TEST(JointControl, WalkControlDefaultsToTheSharedControl) {
  const std::string kick =
      R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></kick>)";
  const auto shared = parse_skill_params(testing::skills_xml(kick), "shared.xml");
  EXPECT_EQ(shared.walk_control.gain_per_s, 20);
  EXPECT_EQ(shared.walk_control.lead_s, 0);
  const auto own = parse_skill_params(
      testing::skills_xml(kick, R"(<walk_control gain_per_s="31" max_speed_rad_s="5.5" lead_s="0.015"/>)"),
      "own.xml");
  EXPECT_EQ(own.control.gain_per_s, 20);
  EXPECT_EQ(own.walk_control.gain_per_s, 31);
  EXPECT_EQ(own.walk_control.max_speed_rad_s, 5.5);
  EXPECT_EQ(own.walk_control.lead_s, 0.015);
  EXPECT_THROW(
      parse_skill_params(
          testing::skills_xml(kick, R"(<walk_control gain_per_s="31" max_speed_rad_s="5.5" lead_s="0.5"/>)"),
          "far.xml"),
      std::exception);
}

TEST(JointControl, AKickTracksWithItsOwnGainsOrTheSharedOnes) {
  const std::string frame = R"(<frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame>)";
  const std::string kicks =
      R"(<kick name="near" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07">)" +
      frame +
      R"(</kick><kick name="far" min_distance_m="5" max_distance_m="40" ball_forward_m="0.2" ball_side_m="0.07" )"
      R"(gain_per_s="45" lead_s="0.012" feedforward="0.8" max_speed_rad_s="6.1">)" +
      frame + "</kick>";
  const auto p = parse_skill_params(testing::skills_xml(kicks), "kicks.xml");
  ASSERT_EQ(p.kicks.size(), 2u);
  EXPECT_EQ(p.kicks[0].control.gain_per_s, p.control.gain_per_s);
  EXPECT_EQ(p.kicks[0].control.lead_s, 0);
  EXPECT_EQ(p.kicks[1].control.gain_per_s, 45);
  EXPECT_EQ(p.kicks[1].control.lead_s, 0.012);
  EXPECT_EQ(p.kicks[1].control.feedforward, 0.8);
  EXPECT_EQ(p.kicks[0].control.feedforward, 0);
  EXPECT_EQ(p.kicks[0].control.max_speed_rad_s, p.control.max_speed_rad_s);
  EXPECT_EQ(p.kicks[1].control.max_speed_rad_s, 6.1);
  const std::string bad = R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" )"
                          R"(ball_side_m="0.07" lead_s="0.5">)" +
                          frame + "</kick>";
  EXPECT_THROW(parse_skill_params(testing::skills_xml(bad), "bad.xml"), std::exception);
}

double knee_with_targets(const ControlGains& gains, std::optional<double> previous_target) {
  const KneeCase k(0.0);
  JointTargets previous;
  previous[JointId::kRKnee] = previous_target;
  return *p_control(k.targets, k.now, server_bridge::nao_model(0), gains, &k.previous, &previous)
              .velocity_rad_s[index_of(JointId::kRKnee)];
}

TEST(JointControl, FeedforwardAddsTheTargetsOwnRate) {
  // The target moved from -0.45 to -0.5 rad in one cycle: -2.5 rad/s of its own.
  EXPECT_NEAR(knee_with_targets({20, 6, 0, 1.0}, -0.45), -2.5 + 20 * -0.1, 1e-12);
  EXPECT_NEAR(knee_with_targets({20, 6, 0, 0.5}, -0.45), -1.25 + 20 * -0.1, 1e-12);
  // Off by default; and nothing to take a rate from without a last target.
  EXPECT_NEAR(knee_with_targets({20, 6, 0}, -0.45), 20 * -0.1, 1e-12);
  EXPECT_NEAR(knee_with_targets({20, 6, 0, 1.0}, std::nullopt), 20 * -0.1, 1e-12);
  // A jump the joint cannot follow (1 rad in a cycle: a new behaviour's first pose) adds nothing.
  EXPECT_NEAR(knee_with_targets({20, 6, 0, 1.0}, 0.5), 20 * -0.1, 1e-12);
  // The sum is still clamped to the speed limit.
  EXPECT_NEAR(knee_with_targets({50, 6, 0, 1.0}, -0.45), -6.0, 1e-12);
}

TEST(JointControl, TrackCarriesTheCommandsAndTargetsToTheNextCycle) {
  const ControlGains gains{20, 6, 0.02, 1.0};
  ControlHistory history;
  JointTargets targets;
  agent::JointAngles now{};
  const std::size_t knee = index_of(JointId::kRKnee);
  targets[JointId::kRKnee] = -0.5;
  now[knee] = -0.4;
  // Nothing sent and nothing aimed at yet: the plain controller.
  EXPECT_NEAR(*track(targets, now, server_bridge::nao_model(0), gains, history).velocity_rad_s[knee], -2.0,
              1e-12);
  EXPECT_NEAR(*history.sent.velocity_rad_s[knee], -2.0, 1e-12);
  EXPECT_NEAR(*history.targets[JointId::kRKnee], -0.5, 1e-12);
  // The next cycle leads by the -2 rad/s sent (to -0.46) and adds the target's -2.5 rad/s.
  targets[JointId::kRKnee] = -0.55;
  now[knee] = -0.42;
  EXPECT_NEAR(*track(targets, now, server_bridge::nao_model(0), gains, history).velocity_rad_s[knee],
              -2.5 + 20 * (-0.55 + 0.46), 1e-12);
}

TEST(JointControl, FeedforwardIsReadFromEveryController) {
  const std::string kick =
      R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></kick>)";
  const auto p = parse_skill_params(
      testing::skills_xml(
          kick, R"(<walk_control gain_per_s="31" max_speed_rad_s="5.5" lead_s="0.015" feedforward="0.6"/>)"),
      "ff.xml");
  EXPECT_EQ(p.walk_control.feedforward, 0.6);
  EXPECT_EQ(p.control.feedforward, 0);
  EXPECT_THROW(
      parse_skill_params(testing::skills_xml(kick, R"(<walk_control gain_per_s="31" max_speed_rad_s="5.5" )"
                                                   R"(lead_s="0.015" feedforward="3"/>)"),
                         "ff_far.xml"),
      std::exception);
}

}  // namespace
}  // namespace ssl::behaviors
