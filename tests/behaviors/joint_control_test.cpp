// The joint controller: P control toward the targets, clamped to the motor limit, and the
// lead that accounts for the command the server has still to apply.
#include <gtest/gtest.h>

#include "behaviors/motion/joint_targets.hpp"
#include "behaviors/motion/skill_params.hpp"
#include "server_bridge/robot/robot_model.hpp"

namespace ssl::behaviors {
namespace {

using server_bridge::JointId;
using server_bridge::index_of;

TEST(JointControl, PlainPControlIgnoresThePreviousCommand) {
  const auto& model = server_bridge::nao_model(0);
  JointTargets t;
  t[JointId::kRKnee] = -0.5;
  agent::JointAngles now{};
  now[index_of(JointId::kRKnee)] = -0.4;
  JointCommands previous;
  previous.velocity_rad_s[index_of(JointId::kRKnee)] = -3.0;
  const ControlGains plain{20, 6, 0};
  const auto c = p_control(t, now, model, plain, &previous);
  EXPECT_NEAR(*c.velocity_rad_s[index_of(JointId::kRKnee)], 20 * -0.1, 1e-12);
  // Untargeted joints are held (velocity 0), not left moving.
  EXPECT_EQ(*c.velocity_rad_s[index_of(JointId::kLKnee)], 0.0);
}

TEST(JointControl, LeadTakesTheErrorFromWhereTheLastCommandWillLeaveTheJoint) {
  const auto& model = server_bridge::nao_model(0);
  JointTargets t;
  t[JointId::kRKnee] = -0.5;
  agent::JointAngles now{};
  now[index_of(JointId::kRKnee)] = -0.4;
  JointCommands previous;
  previous.velocity_rad_s[index_of(JointId::kRKnee)] = -2.5;
  // The last command moves the knee a further -0.05 rad before this one acts: half the error
  // is already on its way.
  const ControlGains lead{30, 6, 0.02};
  const auto c = p_control(t, now, model, lead, &previous);
  EXPECT_NEAR(*c.velocity_rad_s[index_of(JointId::kRKnee)], 30 * -0.05, 1e-12);
  // Without a previous command there is nothing to predict from.
  const auto first = p_control(t, now, model, lead, nullptr);
  EXPECT_NEAR(*first.velocity_rad_s[index_of(JointId::kRKnee)], 30 * -0.1, 1e-12);
  // Still clamped to the controller's speed limit.
  const ControlGains fast{500, 6, 0.02};
  EXPECT_NEAR(*p_control(t, now, model, fast, &previous).velocity_rad_s[index_of(JointId::kRKnee)], -6.0, 1e-12);
}

TEST(JointControl, WalkControlDefaultsToTheSharedControl) {
  const std::string head = R"(<skills type="0"><control gain_per_s="25" max_speed_rad_s="6"/>)";
  const std::string rest = R"(
<posture foot_height_m="0.35" foot_forward_m="0" foot_spread_m="0" torso_lean_deg="0" arm_pitch_deg="-90" arm_roll_deg="0" elbow_deg="0"/>
<walk step_period_s="0.3" double_support="0.2" lift_m="0.02" sway_m="0.02" max_forward_m="0.04" max_backward_m="0.02" max_side_m="0.02" max_turn_deg="10" step_change_m="0.01" balance_gain="0"/>
<head scan_amplitude_deg="90" scan_period_s="4" pitch_deg="-20"/>
<approach position_tolerance_m="0.1" heading_tolerance_deg="10" slow_down_m="0.4" turn_gain="1" kick_tolerance_m="0.05"/>
<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></kick>
<motion name="get_up_front"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></motion>
<motion name="get_up_back"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></motion>
</skills>)";
  const auto shared = parse_skill_params(head + rest, "shared.xml");
  EXPECT_EQ(shared.walk_control.gain_per_s, 25);
  EXPECT_EQ(shared.walk_control.lead_s, 0);
  const auto own =
      parse_skill_params(head + R"(<walk_control gain_per_s="31" max_speed_rad_s="5.5" lead_s="0.015"/>)" + rest, "own.xml");
  EXPECT_EQ(own.control.gain_per_s, 25);
  EXPECT_EQ(own.walk_control.gain_per_s, 31);
  EXPECT_EQ(own.walk_control.max_speed_rad_s, 5.5);
  EXPECT_EQ(own.walk_control.lead_s, 0.015);
  EXPECT_THROW(parse_skill_params(head + R"(<walk_control gain_per_s="31" max_speed_rad_s="5.5" lead_s="0.5"/>)" + rest,
                                  "far.xml"),
               std::exception);
}

}  // namespace
}  // namespace ssl::behaviors
