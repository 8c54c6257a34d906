<?xml version="1.0" encoding="UTF-8"?>
<!-- Skill parameters of NAO hetero type 0, tuned on the stand-in's physics (bench/behaviors). -->
<skills type="0">
  <control gain_per_s="20" max_speed_rad_s="6.0"/>
  <walk_control gain_per_s="28.16" max_speed_rad_s="6.0" lead_s="0.013"/>
  <posture foot_height_m="0.35" foot_forward_m="0.0" foot_spread_m="0.01" torso_lean_deg="0" arm_pitch_deg="-90" arm_roll_deg="-10" elbow_deg="30"/>
  <walk step_period_s="0.28" double_support="0.3" lift_m="0.02" sway_m="0.025" max_forward_m="0.05" max_backward_m="0.02" max_side_m="0.08" max_turn_deg="8" turn_in_place_deg="50" step_change_m="0.015" balance_gain="0.0"/>
  <fast_walk speed_up_blend_per_step="1" speed_up_step_change_m="0.08" step_period_s="0.1632" double_support="0.03398" lift_m="0.05484" sway_m="0.009026" max_forward_m="0.1622" step_change_m="0.03868" balance_gain="0.04467" foot_height_m="0.3162" foot_forward_m="-0.01806" foot_spread_m="0.005131" torso_lean_deg="7.761" blend_per_step="0.4281"/>
  <head scan_amplitude_deg="100" scan_period_s="4" pitch_deg="-20"/>
  <approach position_tolerance_m="0.15" heading_tolerance_deg="12" slow_down_m="0.4" slow_down_speed_m_s="0.4" turn_gain="1.2" kick_tolerance_m="0.03"/>
  <kick name="short" min_distance_m="0" max_distance_m="5" ball_forward_m="0.1602" ball_side_m="0.04604" angle_deg="0">
    <foot duration_s="0.414" sway_m="0.0496" forward_m="0.0318" side_m="0.0147" lift_m="0.0095" pitch_deg="-17.3" lean_deg="-12.6"/>
    <foot duration_s="0.260" sway_m="0.0625" forward_m="-0.0194" side_m="0.0013" lift_m="0.0137" pitch_deg="-2.8" lean_deg="7.9"/>
    <foot duration_s="0.140" sway_m="0.0619" forward_m="0.1967" side_m="-0.0371" lift_m="0.0349" pitch_deg="-17.3" lean_deg="-6.3"/>
    <foot duration_s="0.470" sway_m="0.0443" forward_m="0.0197" side_m="0.0262" lift_m="0.0161" pitch_deg="-7.0" lean_deg="-19.1"/>
    <foot duration_s="0.379" sway_m="0.0447" forward_m="0.0490" side_m="-0.0252" lift_m="0.0147" pitch_deg="18.6" lean_deg="-11.9"/>
    <foot duration_s="0.216" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <kick name="long" min_distance_m="5" max_distance_m="40" ball_forward_m="0.1749" ball_side_m="0.06064" angle_deg="5.5" max_speed_rad_s="6.139">
    <foot duration_s="0.562" sway_m="0.0449" forward_m="0.0279" side_m="0.0001" lift_m="0.0082" pitch_deg="-11.0" lean_deg="-3.0"/>
    <foot duration_s="0.354" sway_m="0.0870" forward_m="-0.0508" side_m="0.0080" lift_m="0.0148" pitch_deg="2.9" lean_deg="14.7"/>
    <foot duration_s="0.118" sway_m="0.0454" forward_m="0.2336" side_m="0.0070" lift_m="0.0238" pitch_deg="-21.4" lean_deg="-2.0"/>
    <foot duration_s="0.396" sway_m="0.0556" forward_m="-0.0438" side_m="0.0029" lift_m="0.0149" pitch_deg="-7.8" lean_deg="3.1"/>
    <foot duration_s="0.297" sway_m="0.0697" forward_m="0.0750" side_m="-0.0016" lift_m="0.0186" pitch_deg="-0.2" lean_deg="2.4"/>
    <foot duration_s="0.409" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <motion name="get_up_front" lie_first="true" still_rad_s="0.6" still_cycles="3">
    <frame duration_s="0.060">
      <joint name="raj1" deg="11.1"/>
      <joint name="raj2" deg="-49.1"/>
      <joint name="raj3" deg="62.9"/>
      <joint name="raj4" deg="30.3"/>
      <joint name="laj1" deg="11.1"/>
      <joint name="laj2" deg="49.1"/>
      <joint name="laj3" deg="-62.9"/>
      <joint name="laj4" deg="-30.3"/>
      <joint name="rlj1" deg="-28.7"/>
      <joint name="rlj2" deg="5.5"/>
      <joint name="rlj3" deg="-8.1"/>
      <joint name="rlj4" deg="-1.0"/>
      <joint name="rlj5" deg="52.3"/>
      <joint name="rlj6" deg="10.6"/>
      <joint name="llj1" deg="-28.7"/>
      <joint name="llj2" deg="-5.5"/>
      <joint name="llj3" deg="-8.1"/>
      <joint name="llj4" deg="-1.0"/>
      <joint name="llj5" deg="52.3"/>
      <joint name="llj6" deg="-10.6"/>
    </frame>
    <frame duration_s="0.169">
      <joint name="raj1" deg="75.3"/>
      <joint name="raj2" deg="-20.7"/>
      <joint name="raj3" deg="91.2"/>
      <joint name="raj4" deg="1.0"/>
      <joint name="laj1" deg="75.3"/>
      <joint name="laj2" deg="20.7"/>
      <joint name="laj3" deg="-91.2"/>
      <joint name="laj4" deg="-1.0"/>
      <joint name="rlj1" deg="-37.7"/>
      <joint name="rlj2" deg="8.0"/>
      <joint name="rlj3" deg="74.0"/>
      <joint name="rlj4" deg="-71.5"/>
      <joint name="rlj5" deg="0.3"/>
      <joint name="rlj6" deg="6.1"/>
      <joint name="llj1" deg="-37.7"/>
      <joint name="llj2" deg="-8.0"/>
      <joint name="llj3" deg="74.0"/>
      <joint name="llj4" deg="-71.5"/>
      <joint name="llj5" deg="0.3"/>
      <joint name="llj6" deg="-6.1"/>
    </frame>
    <frame duration_s="0.066">
      <joint name="raj1" deg="95.8"/>
      <joint name="raj2" deg="-13.5"/>
      <joint name="raj3" deg="33.1"/>
      <joint name="raj4" deg="62.1"/>
      <joint name="laj1" deg="95.8"/>
      <joint name="laj2" deg="13.5"/>
      <joint name="laj3" deg="-33.1"/>
      <joint name="laj4" deg="-62.1"/>
      <joint name="rlj1" deg="-69.9"/>
      <joint name="rlj2" deg="-0.6"/>
      <joint name="rlj3" deg="66.8"/>
      <joint name="rlj4" deg="-124.5"/>
      <joint name="rlj5" deg="13.4"/>
      <joint name="rlj6" deg="-14.5"/>
      <joint name="llj1" deg="-69.9"/>
      <joint name="llj2" deg="0.6"/>
      <joint name="llj3" deg="66.8"/>
      <joint name="llj4" deg="-124.5"/>
      <joint name="llj5" deg="13.4"/>
      <joint name="llj6" deg="14.5"/>
    </frame>
    <frame duration_s="0.255">
      <joint name="raj1" deg="-26.4"/>
      <joint name="raj2" deg="-51.5"/>
      <joint name="raj3" deg="17.6"/>
      <joint name="raj4" deg="67.2"/>
      <joint name="laj1" deg="-26.4"/>
      <joint name="laj2" deg="51.5"/>
      <joint name="laj3" deg="-17.6"/>
      <joint name="laj4" deg="-67.2"/>
      <joint name="rlj1" deg="-65.1"/>
      <joint name="rlj2" deg="-20.5"/>
      <joint name="rlj3" deg="89.2"/>
      <joint name="rlj4" deg="-84.9"/>
      <joint name="rlj5" deg="48.1"/>
      <joint name="rlj6" deg="35.2"/>
      <joint name="llj1" deg="-65.1"/>
      <joint name="llj2" deg="20.5"/>
      <joint name="llj3" deg="89.2"/>
      <joint name="llj4" deg="-84.9"/>
      <joint name="llj5" deg="48.1"/>
      <joint name="llj6" deg="-35.2"/>
    </frame>
    <frame duration_s="0.204">
      <joint name="raj1" deg="-45.0"/>
      <joint name="raj2" deg="-16.8"/>
      <joint name="raj3" deg="77.7"/>
      <joint name="raj4" deg="79.8"/>
      <joint name="laj1" deg="-45.0"/>
      <joint name="laj2" deg="16.8"/>
      <joint name="laj3" deg="-77.7"/>
      <joint name="laj4" deg="-79.8"/>
      <joint name="rlj1" deg="-59.2"/>
      <joint name="rlj2" deg="-21.7"/>
      <joint name="rlj3" deg="98.0"/>
      <joint name="rlj4" deg="-81.7"/>
      <joint name="rlj5" deg="0.6"/>
      <joint name="rlj6" deg="35.8"/>
      <joint name="llj1" deg="-59.2"/>
      <joint name="llj2" deg="21.7"/>
      <joint name="llj3" deg="98.0"/>
      <joint name="llj4" deg="-81.7"/>
      <joint name="llj5" deg="0.6"/>
      <joint name="llj6" deg="-35.8"/>
    </frame>
    <frame duration_s="0.382">
      <joint name="raj1" deg="-109.4"/>
      <joint name="raj2" deg="-31.2"/>
      <joint name="raj3" deg="-9.6"/>
      <joint name="raj4" deg="61.2"/>
      <joint name="laj1" deg="-109.4"/>
      <joint name="laj2" deg="31.2"/>
      <joint name="laj3" deg="9.6"/>
      <joint name="laj4" deg="-61.2"/>
      <joint name="rlj1" deg="-27.2"/>
      <joint name="rlj2" deg="-17.9"/>
      <joint name="rlj3" deg="3.6"/>
      <joint name="rlj4" deg="-10.0"/>
      <joint name="rlj5" deg="-4.2"/>
      <joint name="rlj6" deg="8.0"/>
      <joint name="llj1" deg="-27.2"/>
      <joint name="llj2" deg="17.9"/>
      <joint name="llj3" deg="3.6"/>
      <joint name="llj4" deg="-10.0"/>
      <joint name="llj5" deg="-4.2"/>
      <joint name="llj6" deg="-8.0"/>
    </frame>
    <frame duration_s="0.497">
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
  <motion name="get_up_back" lie_first="true" still_rad_s="0.5" still_cycles="5">
    <frame duration_s="0.502">
      <joint name="raj1" deg="-86.5"/>
      <joint name="raj2" deg="-42.3"/>
      <joint name="raj3" deg="-82.3"/>
      <joint name="raj4" deg="68.8"/>
      <joint name="laj1" deg="-86.5"/>
      <joint name="laj2" deg="42.3"/>
      <joint name="laj3" deg="82.3"/>
      <joint name="laj4" deg="-68.8"/>
      <joint name="rlj1" deg="-2.0"/>
      <joint name="rlj2" deg="8.5"/>
      <joint name="rlj3" deg="35.0"/>
      <joint name="rlj4" deg="-1.0"/>
      <joint name="rlj5" deg="-25.1"/>
      <joint name="rlj6" deg="33.7"/>
      <joint name="llj1" deg="-2.0"/>
      <joint name="llj2" deg="-8.5"/>
      <joint name="llj3" deg="35.0"/>
      <joint name="llj4" deg="-1.0"/>
      <joint name="llj5" deg="-25.1"/>
      <joint name="llj6" deg="-33.7"/>
    </frame>
    <frame duration_s="0.139">
      <joint name="raj1" deg="28.6"/>
      <joint name="raj2" deg="-39.3"/>
      <joint name="raj3" deg="37.5"/>
      <joint name="raj4" deg="6.0"/>
      <joint name="laj1" deg="28.6"/>
      <joint name="laj2" deg="39.3"/>
      <joint name="laj3" deg="-37.5"/>
      <joint name="laj4" deg="-6.0"/>
      <joint name="rlj1" deg="-53.5"/>
      <joint name="rlj2" deg="0.9"/>
      <joint name="rlj3" deg="80.8"/>
      <joint name="rlj4" deg="-73.2"/>
      <joint name="rlj5" deg="-8.1"/>
      <joint name="rlj6" deg="-20.9"/>
      <joint name="llj1" deg="-53.5"/>
      <joint name="llj2" deg="-0.9"/>
      <joint name="llj3" deg="80.8"/>
      <joint name="llj4" deg="-73.2"/>
      <joint name="llj5" deg="-8.1"/>
      <joint name="llj6" deg="20.9"/>
    </frame>
    <frame duration_s="0.132">
      <joint name="raj1" deg="114.4"/>
      <joint name="raj2" deg="-15.2"/>
      <joint name="raj3" deg="33.4"/>
      <joint name="raj4" deg="37.6"/>
      <joint name="laj1" deg="114.4"/>
      <joint name="laj2" deg="15.2"/>
      <joint name="laj3" deg="-33.4"/>
      <joint name="laj4" deg="-37.6"/>
      <joint name="rlj1" deg="-70.2"/>
      <joint name="rlj2" deg="-43.0"/>
      <joint name="rlj3" deg="89.6"/>
      <joint name="rlj4" deg="-97.2"/>
      <joint name="rlj5" deg="40.0"/>
      <joint name="rlj6" deg="-13.4"/>
      <joint name="llj1" deg="-70.2"/>
      <joint name="llj2" deg="43.0"/>
      <joint name="llj3" deg="89.6"/>
      <joint name="llj4" deg="-97.2"/>
      <joint name="llj5" deg="40.0"/>
      <joint name="llj6" deg="13.4"/>
    </frame>
    <frame duration_s="0.063">
      <joint name="raj1" deg="47.3"/>
      <joint name="raj2" deg="-68.6"/>
      <joint name="raj3" deg="65.2"/>
      <joint name="raj4" deg="10.0"/>
      <joint name="laj1" deg="47.3"/>
      <joint name="laj2" deg="68.6"/>
      <joint name="laj3" deg="-65.2"/>
      <joint name="laj4" deg="-10.0"/>
      <joint name="rlj1" deg="-84.9"/>
      <joint name="rlj2" deg="-38.2"/>
      <joint name="rlj3" deg="54.9"/>
      <joint name="rlj4" deg="-88.0"/>
      <joint name="rlj5" deg="32.9"/>
      <joint name="rlj6" deg="35.4"/>
      <joint name="llj1" deg="-84.9"/>
      <joint name="llj2" deg="38.2"/>
      <joint name="llj3" deg="54.9"/>
      <joint name="llj4" deg="-88.0"/>
      <joint name="llj5" deg="32.9"/>
      <joint name="llj6" deg="-35.4"/>
    </frame>
    <frame duration_s="0.060">
      <joint name="raj1" deg="-42.5"/>
      <joint name="raj2" deg="-40.2"/>
      <joint name="raj3" deg="88.7"/>
      <joint name="raj4" deg="37.0"/>
      <joint name="laj1" deg="-42.5"/>
      <joint name="laj2" deg="40.2"/>
      <joint name="laj3" deg="-88.7"/>
      <joint name="laj4" deg="-37.0"/>
      <joint name="rlj1" deg="-62.9"/>
      <joint name="rlj2" deg="-25.8"/>
      <joint name="rlj3" deg="-2.7"/>
      <joint name="rlj4" deg="-39.3"/>
      <joint name="rlj5" deg="45.8"/>
      <joint name="rlj6" deg="35.2"/>
      <joint name="llj1" deg="-62.9"/>
      <joint name="llj2" deg="25.8"/>
      <joint name="llj3" deg="-2.7"/>
      <joint name="llj4" deg="-39.3"/>
      <joint name="llj5" deg="45.8"/>
      <joint name="llj6" deg="-35.2"/>
    </frame>
    <frame duration_s="0.600">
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
