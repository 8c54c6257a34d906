<?xml version="1.0" encoding="UTF-8"?>
<!-- Skill parameters of NAO hetero type 1, tuned on the stand-in's physics (bench/behaviors). -->
<skills type="1">
  <control gain_per_s="20" max_speed_rad_s="6.0"/>
  <walk_control gain_per_s="23.86" max_speed_rad_s="6.0" lead_s="0.001506"/>
  <posture foot_height_m="0.385" foot_forward_m="-0.01" foot_spread_m="0.01" torso_lean_deg="0" arm_pitch_deg="-90" arm_roll_deg="-10" elbow_deg="30"/>
  <walk step_period_s="0.28" double_support="0.3" lift_m="0.02" sway_m="0.025" max_forward_m="0.05" max_backward_m="0.02" max_side_m="0.08" max_turn_deg="8" turn_in_place_deg="50" step_change_m="0.015" balance_gain="0.0"/>
  <fast_walk step_period_s="0.1675" double_support="0.02808" lift_m="0.03793" sway_m="0.0068" max_forward_m="0.1719" step_change_m="0.05365" balance_gain="0.1142" foot_height_m="0.3415" foot_forward_m="-0.01496" foot_spread_m="-0.008281" torso_lean_deg="1.428" blend_per_step="0.4672"/>
  <head scan_amplitude_deg="100" scan_period_s="4" pitch_deg="-20"/>
  <approach position_tolerance_m="0.15" heading_tolerance_deg="12" slow_down_m="0.4" slow_down_speed_m_s="0.4" turn_gain="1.2" kick_tolerance_m="0.03"/>
  <kick name="short" min_distance_m="0" max_distance_m="5" ball_forward_m="0.1602" ball_side_m="0.04604" angle_deg="-0.9">
    <foot duration_s="0.414" sway_m="0.0496" forward_m="0.0318" side_m="0.0147" lift_m="0.0095" pitch_deg="-17.3" lean_deg="-12.6"/>
    <foot duration_s="0.260" sway_m="0.0625" forward_m="-0.0194" side_m="0.0013" lift_m="0.0137" pitch_deg="-2.8" lean_deg="7.9"/>
    <foot duration_s="0.140" sway_m="0.0619" forward_m="0.1967" side_m="-0.0371" lift_m="0.0349" pitch_deg="-17.3" lean_deg="-6.3"/>
    <foot duration_s="0.470" sway_m="0.0443" forward_m="0.0197" side_m="0.0262" lift_m="0.0161" pitch_deg="-7.0" lean_deg="-19.1"/>
    <foot duration_s="0.379" sway_m="0.0447" forward_m="0.0490" side_m="-0.0252" lift_m="0.0147" pitch_deg="18.6" lean_deg="-11.9"/>
    <foot duration_s="0.216" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <kick name="long" min_distance_m="5" max_distance_m="40" ball_forward_m="0.1749" ball_side_m="0.06064" angle_deg="5.3" max_speed_rad_s="6.139">
    <foot duration_s="0.562" sway_m="0.0449" forward_m="0.0279" side_m="0.0001" lift_m="0.0082" pitch_deg="-11.0" lean_deg="-3.0"/>
    <foot duration_s="0.354" sway_m="0.0870" forward_m="-0.0508" side_m="0.0080" lift_m="0.0148" pitch_deg="2.9" lean_deg="14.7"/>
    <foot duration_s="0.118" sway_m="0.0454" forward_m="0.2336" side_m="0.0070" lift_m="0.0238" pitch_deg="-21.4" lean_deg="-2.0"/>
    <foot duration_s="0.396" sway_m="0.0556" forward_m="-0.0438" side_m="0.0029" lift_m="0.0149" pitch_deg="-7.8" lean_deg="3.1"/>
    <foot duration_s="0.297" sway_m="0.0697" forward_m="0.0750" side_m="-0.0016" lift_m="0.0186" pitch_deg="-0.2" lean_deg="2.4"/>
    <foot duration_s="0.409" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <motion name="get_up_front" lie_first="true" still_rad_s="0.6" still_cycles="3">
    <frame duration_s="0.136">
      <joint name="raj1" deg="33.5"/>
      <joint name="raj2" deg="-12.6"/>
      <joint name="raj3" deg="-65.4"/>
      <joint name="raj4" deg="70.5"/>
      <joint name="laj1" deg="33.5"/>
      <joint name="laj2" deg="12.6"/>
      <joint name="laj3" deg="65.4"/>
      <joint name="laj4" deg="-70.5"/>
      <joint name="rlj1" deg="-37.6"/>
      <joint name="rlj2" deg="-4.3"/>
      <joint name="rlj3" deg="4.7"/>
      <joint name="rlj4" deg="-29.0"/>
      <joint name="rlj5" deg="30.2"/>
      <joint name="rlj6" deg="33.1"/>
      <joint name="llj1" deg="-37.6"/>
      <joint name="llj2" deg="4.3"/>
      <joint name="llj3" deg="4.7"/>
      <joint name="llj4" deg="-29.0"/>
      <joint name="llj5" deg="30.2"/>
      <joint name="llj6" deg="-33.1"/>
    </frame>
    <frame duration_s="0.214">
      <joint name="raj1" deg="87.4"/>
      <joint name="raj2" deg="-35.5"/>
      <joint name="raj3" deg="8.8"/>
      <joint name="raj4" deg="17.2"/>
      <joint name="laj1" deg="87.4"/>
      <joint name="laj2" deg="35.5"/>
      <joint name="laj3" deg="-8.8"/>
      <joint name="laj4" deg="-17.2"/>
      <joint name="rlj1" deg="-50.3"/>
      <joint name="rlj2" deg="-34.5"/>
      <joint name="rlj3" deg="36.8"/>
      <joint name="rlj4" deg="-106.5"/>
      <joint name="rlj5" deg="-18.2"/>
      <joint name="rlj6" deg="14.8"/>
      <joint name="llj1" deg="-50.3"/>
      <joint name="llj2" deg="34.5"/>
      <joint name="llj3" deg="36.8"/>
      <joint name="llj4" deg="-106.5"/>
      <joint name="llj5" deg="-18.2"/>
      <joint name="llj6" deg="-14.8"/>
    </frame>
    <frame duration_s="0.114">
      <joint name="raj1" deg="74.3"/>
      <joint name="raj2" deg="-31.4"/>
      <joint name="raj3" deg="-91.4"/>
      <joint name="raj4" deg="20.7"/>
      <joint name="laj1" deg="74.3"/>
      <joint name="laj2" deg="31.4"/>
      <joint name="laj3" deg="91.4"/>
      <joint name="laj4" deg="-20.7"/>
      <joint name="rlj1" deg="-85.1"/>
      <joint name="rlj2" deg="-38.2"/>
      <joint name="rlj3" deg="65.7"/>
      <joint name="rlj4" deg="-59.3"/>
      <joint name="rlj5" deg="3.2"/>
      <joint name="rlj6" deg="-11.8"/>
      <joint name="llj1" deg="-85.1"/>
      <joint name="llj2" deg="38.2"/>
      <joint name="llj3" deg="65.7"/>
      <joint name="llj4" deg="-59.3"/>
      <joint name="llj5" deg="3.2"/>
      <joint name="llj6" deg="11.8"/>
    </frame>
    <frame duration_s="0.493">
      <joint name="raj1" deg="-1.7"/>
      <joint name="raj2" deg="-6.1"/>
      <joint name="raj3" deg="-20.8"/>
      <joint name="raj4" deg="54.5"/>
      <joint name="laj1" deg="-1.7"/>
      <joint name="laj2" deg="6.1"/>
      <joint name="laj3" deg="20.8"/>
      <joint name="laj4" deg="-54.5"/>
      <joint name="rlj1" deg="-86.1"/>
      <joint name="rlj2" deg="-34.9"/>
      <joint name="rlj3" deg="87.2"/>
      <joint name="rlj4" deg="-113.8"/>
      <joint name="rlj5" deg="44.9"/>
      <joint name="rlj6" deg="10.1"/>
      <joint name="llj1" deg="-86.1"/>
      <joint name="llj2" deg="34.9"/>
      <joint name="llj3" deg="87.2"/>
      <joint name="llj4" deg="-113.8"/>
      <joint name="llj5" deg="44.9"/>
      <joint name="llj6" deg="-10.1"/>
    </frame>
    <frame duration_s="0.128">
      <joint name="raj1" deg="-44.5"/>
      <joint name="raj2" deg="-50.7"/>
      <joint name="raj3" deg="46.9"/>
      <joint name="raj4" deg="12.1"/>
      <joint name="laj1" deg="-44.5"/>
      <joint name="laj2" deg="50.7"/>
      <joint name="laj3" deg="-46.9"/>
      <joint name="laj4" deg="-12.1"/>
      <joint name="rlj1" deg="-17.3"/>
      <joint name="rlj2" deg="-31.7"/>
      <joint name="rlj3" deg="96.5"/>
      <joint name="rlj4" deg="-75.7"/>
      <joint name="rlj5" deg="0.8"/>
      <joint name="rlj6" deg="29.7"/>
      <joint name="llj1" deg="-17.3"/>
      <joint name="llj2" deg="31.7"/>
      <joint name="llj3" deg="96.5"/>
      <joint name="llj4" deg="-75.7"/>
      <joint name="llj5" deg="0.8"/>
      <joint name="llj6" deg="-29.7"/>
    </frame>
    <frame duration_s="0.474">
      <joint name="raj1" deg="-95.1"/>
      <joint name="raj2" deg="-6.1"/>
      <joint name="raj3" deg="-20.8"/>
      <joint name="raj4" deg="83.7"/>
      <joint name="laj1" deg="-95.1"/>
      <joint name="laj2" deg="6.1"/>
      <joint name="laj3" deg="20.8"/>
      <joint name="laj4" deg="-83.7"/>
      <joint name="rlj1" deg="-19.6"/>
      <joint name="rlj2" deg="-9.3"/>
      <joint name="rlj3" deg="32.9"/>
      <joint name="rlj4" deg="-89.6"/>
      <joint name="rlj5" deg="47.8"/>
      <joint name="rlj6" deg="-3.9"/>
      <joint name="llj1" deg="-19.6"/>
      <joint name="llj2" deg="9.3"/>
      <joint name="llj3" deg="32.9"/>
      <joint name="llj4" deg="-89.6"/>
      <joint name="llj5" deg="47.8"/>
      <joint name="llj6" deg="3.9"/>
    </frame>
    <frame duration_s="0.263">
      <joint name="raj1" deg="-90.0"/>
      <joint name="raj2" deg="-10.0"/>
      <joint name="raj4" deg="30.0"/>
      <joint name="laj1" deg="-90.0"/>
      <joint name="laj2" deg="10.0"/>
      <joint name="laj4" deg="-30.0"/>
      <joint name="rlj1" deg="0.0"/>
      <joint name="rlj2" deg="0.0"/>
      <joint name="rlj3" deg="23.0"/>
      <joint name="rlj4" deg="-46.0"/>
      <joint name="rlj5" deg="23.0"/>
      <joint name="rlj6" deg="0.0"/>
      <joint name="llj1" deg="0.0"/>
      <joint name="llj2" deg="-0.0"/>
      <joint name="llj3" deg="23.0"/>
      <joint name="llj4" deg="-46.0"/>
      <joint name="llj5" deg="23.0"/>
      <joint name="llj6" deg="-0.0"/>
    </frame>
  </motion>
  <motion name="get_up_back" lie_first="true">
    <frame duration_s="0.522">
      <joint name="raj1" deg="-38.7"/>
      <joint name="raj2" deg="-29.9"/>
      <joint name="raj3" deg="-85.4"/>
      <joint name="raj4" deg="86.7"/>
      <joint name="laj1" deg="-38.7"/>
      <joint name="laj2" deg="29.9"/>
      <joint name="laj3" deg="85.4"/>
      <joint name="laj4" deg="-86.7"/>
      <joint name="rlj1" deg="-33.6"/>
      <joint name="rlj2" deg="-1.5"/>
      <joint name="rlj3" deg="40.7"/>
      <joint name="rlj4" deg="-23.7"/>
      <joint name="rlj5" deg="8.7"/>
      <joint name="rlj6" deg="40.8"/>
      <joint name="llj1" deg="-33.6"/>
      <joint name="llj2" deg="1.5"/>
      <joint name="llj3" deg="40.7"/>
      <joint name="llj4" deg="-23.7"/>
      <joint name="llj5" deg="8.7"/>
      <joint name="llj6" deg="-40.8"/>
    </frame>
    <frame duration_s="0.075">
      <joint name="raj1" deg="37.2"/>
      <joint name="raj2" deg="-8.9"/>
      <joint name="raj3" deg="21.8"/>
      <joint name="raj4" deg="17.8"/>
      <joint name="laj1" deg="37.2"/>
      <joint name="laj2" deg="8.9"/>
      <joint name="laj3" deg="-21.8"/>
      <joint name="laj4" deg="-17.8"/>
      <joint name="rlj1" deg="-58.5"/>
      <joint name="rlj2" deg="5.5"/>
      <joint name="rlj3" deg="84.2"/>
      <joint name="rlj4" deg="-61.8"/>
      <joint name="rlj5" deg="28.9"/>
      <joint name="rlj6" deg="-0.0"/>
      <joint name="llj1" deg="-58.5"/>
      <joint name="llj2" deg="-5.5"/>
      <joint name="llj3" deg="84.2"/>
      <joint name="llj4" deg="-61.8"/>
      <joint name="llj5" deg="28.9"/>
      <joint name="llj6" deg="0.0"/>
    </frame>
    <frame duration_s="0.060">
      <joint name="raj1" deg="106.3"/>
      <joint name="raj2" deg="-7.0"/>
      <joint name="raj3" deg="7.3"/>
      <joint name="raj4" deg="40.2"/>
      <joint name="laj1" deg="106.3"/>
      <joint name="laj2" deg="7.0"/>
      <joint name="laj3" deg="-7.3"/>
      <joint name="laj4" deg="-40.2"/>
      <joint name="rlj1" deg="-86.8"/>
      <joint name="rlj2" deg="-41.5"/>
      <joint name="rlj3" deg="85.5"/>
      <joint name="rlj4" deg="-103.2"/>
      <joint name="rlj5" deg="32.7"/>
      <joint name="rlj6" deg="-9.4"/>
      <joint name="llj1" deg="-86.8"/>
      <joint name="llj2" deg="41.5"/>
      <joint name="llj3" deg="85.5"/>
      <joint name="llj4" deg="-103.2"/>
      <joint name="llj5" deg="32.7"/>
      <joint name="llj6" deg="9.4"/>
    </frame>
    <frame duration_s="0.099">
      <joint name="raj1" deg="86.6"/>
      <joint name="raj2" deg="-28.1"/>
      <joint name="raj3" deg="70.3"/>
      <joint name="raj4" deg="10.2"/>
      <joint name="laj1" deg="86.6"/>
      <joint name="laj2" deg="28.1"/>
      <joint name="laj3" deg="-70.3"/>
      <joint name="laj4" deg="-10.2"/>
      <joint name="rlj1" deg="-84.8"/>
      <joint name="rlj2" deg="-37.4"/>
      <joint name="rlj3" deg="71.8"/>
      <joint name="rlj4" deg="-115.3"/>
      <joint name="rlj5" deg="26.4"/>
      <joint name="rlj6" deg="28.4"/>
      <joint name="llj1" deg="-84.8"/>
      <joint name="llj2" deg="37.4"/>
      <joint name="llj3" deg="71.8"/>
      <joint name="llj4" deg="-115.3"/>
      <joint name="llj5" deg="26.4"/>
      <joint name="llj6" deg="-28.4"/>
    </frame>
    <frame duration_s="0.148">
      <joint name="raj1" deg="-23.1"/>
      <joint name="raj2" deg="-87.6"/>
      <joint name="raj3" deg="101.8"/>
      <joint name="raj4" deg="38.2"/>
      <joint name="laj1" deg="-23.1"/>
      <joint name="laj2" deg="87.6"/>
      <joint name="laj3" deg="-101.8"/>
      <joint name="laj4" deg="-38.2"/>
      <joint name="rlj1" deg="-65.1"/>
      <joint name="rlj2" deg="-34.7"/>
      <joint name="rlj3" deg="34.0"/>
      <joint name="rlj4" deg="-87.7"/>
      <joint name="rlj5" deg="26.6"/>
      <joint name="rlj6" deg="27.8"/>
      <joint name="llj1" deg="-65.1"/>
      <joint name="llj2" deg="34.7"/>
      <joint name="llj3" deg="34.0"/>
      <joint name="llj4" deg="-87.7"/>
      <joint name="llj5" deg="26.6"/>
      <joint name="llj6" deg="-27.8"/>
    </frame>
    <frame duration_s="0.461">
      <joint name="raj1" deg="-90.0"/>
      <joint name="raj2" deg="-10.0"/>
      <joint name="raj3" deg="0.0"/>
      <joint name="raj4" deg="30.0"/>
      <joint name="laj1" deg="-90.0"/>
      <joint name="laj2" deg="10.0"/>
      <joint name="laj3" deg="0.0"/>
      <joint name="laj4" deg="-30.0"/>
      <joint name="rlj1" deg="0.0"/>
      <joint name="rlj2" deg="0.0"/>
      <joint name="rlj3" deg="23.0"/>
      <joint name="rlj4" deg="-46.0"/>
      <joint name="rlj5" deg="23.0"/>
      <joint name="rlj6" deg="0.0"/>
      <joint name="llj1" deg="0.0"/>
      <joint name="llj2" deg="0.0"/>
      <joint name="llj3" deg="23.0"/>
      <joint name="llj4" deg="-46.0"/>
      <joint name="llj5" deg="23.0"/>
      <joint name="llj6" deg="0.0"/>
    </frame>
  </motion>
</skills>
