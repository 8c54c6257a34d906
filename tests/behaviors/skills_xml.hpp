#pragma once
// The smallest valid skills file for parser tests, with the test's own kick (line 6) and
// anything it puts after <control> (an optional element such as <walk_control>).
#include <string>
#include <string_view>

namespace ssl::behaviors::testing {

inline std::string skills_xml(std::string_view kick, std::string_view after_control = "") {
  return std::string(R"(<skills type="0"><control gain_per_s="20" max_speed_rad_s="6"/>)") +
         std::string(after_control) +
         R"(
<posture foot_height_m="0.35" foot_forward_m="0" foot_spread_m="0" torso_lean_deg="0" arm_pitch_deg="-90" arm_roll_deg="0" elbow_deg="0"/>
<walk step_period_s="0.3" double_support="0.2" lift_m="0.02" sway_m="0.02" max_forward_m="0.04" max_backward_m="0.02" max_side_m="0.02" max_turn_deg="10" step_change_m="0.01" balance_gain="0"/>
<head scan_amplitude_deg="90" scan_period_s="4" pitch_deg="-20"/>
<approach position_tolerance_m="0.1" heading_tolerance_deg="10" slow_down_m="0.4" turn_gain="1" kick_tolerance_m="0.05"/>
)" + std::string(kick) +
         R"(
<motion name="get_up_front"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></motion>
<motion name="get_up_back"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></motion>
</skills>)";
}

}  // namespace ssl::behaviors::testing
