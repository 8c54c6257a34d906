<?xml version="1.0" encoding="UTF-8"?>
<!-- Skill parameters of NAO hetero type 4, tuned on the stand-in's physics (bench/behaviors). -->
<skills type="4">
  <control gain_per_s="20" max_speed_rad_s="6.0"/>
  <walk_control gain_per_s="28.93" max_speed_rad_s="6.0" lead_s="0.009526"/>
  <posture foot_height_m="0.35" foot_forward_m="0.0" foot_spread_m="0.01" torso_lean_deg="0" arm_pitch_deg="-90" arm_roll_deg="-10" elbow_deg="30"/>
  <walk step_period_s="0.28" double_support="0.3" lift_m="0.02" sway_m="0.02" max_forward_m="0.05" max_backward_m="0.02" max_side_m="0.08" max_turn_deg="8" turn_in_place_deg="50" step_change_m="0.015" balance_gain="0.0"/>
  <fast_walk speed_up_blend_per_step="1" speed_up_step_change_m="0.08" toe_off_deg="10" toe_off_share="0.6573" step_period_s="0.1551" double_support="0.024" lift_m="0.04754" sway_m="0.007237" max_forward_m="0.1696" step_change_m="0.05707" balance_gain="0.05656" foot_height_m="0.3377" foot_forward_m="-0.05196" foot_spread_m="-0.008078" torso_lean_deg="-1.327" blend_per_step="0.3537" swing_flat="0.5311" arm_swing_rad_per_m="8"/>
  <head scan_amplitude_deg="100" scan_period_s="4" pitch_deg="-20"/>
  <approach position_tolerance_m="0.15" heading_tolerance_deg="12" slow_down_m="0.4" slow_down_speed_m_s="0.4" turn_gain="1.2" kick_tolerance_m="0.03"/>
  <kick name="short" min_distance_m="0" max_distance_m="5" ball_forward_m="0.1735" ball_side_m="0.05983" angle_deg="0.827">
    <foot duration_s="0.318" sway_m="0.0545" forward_m="0.0208" side_m="0.0194" lift_m="0.0160" pitch_deg="-22.6" lean_deg="-12.4"/>
    <foot duration_s="0.133" sway_m="0.0597" forward_m="-0.0657" side_m="-0.0020" lift_m="0.0222" pitch_deg="-3.3" lean_deg="-3.1"/>
    <foot duration_s="0.170" sway_m="0.0542" forward_m="0.1536" side_m="-0.0101" lift_m="0.0421" pitch_deg="-15.2" lean_deg="-6.8"/>
    <foot duration_s="0.400" sway_m="0.0407" forward_m="0.0573" side_m="0.0385" lift_m="0.0222" pitch_deg="-4.7" lean_deg="-19.0"/>
    <foot duration_s="0.393" sway_m="0.0510" forward_m="0.0014" side_m="-0.0461" lift_m="0.0161" pitch_deg="18.6" lean_deg="-6.7"/>
    <foot duration_s="0.146" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <kick name="long" min_distance_m="5" max_distance_m="40" ball_forward_m="0.150" ball_side_m="0.104" placement_tolerance_m="0.015" angle_deg="9.736" max_speed_rad_s="6.139">
    <foot duration_s="0.743" sway_m="0.0532" forward_m="-0.0290" side_m="0.0449" lift_m="0.0192" pitch_deg="-15.5" lean_deg="-2.5"/>
    <foot duration_s="0.151" sway_m="0.0798" forward_m="-0.0868" side_m="0.0525" lift_m="0.0417" pitch_deg="6.4" lean_deg="17.4"/>
    <foot duration_s="0.125" sway_m="0.0553" forward_m="0.1648" side_m="0.0185" lift_m="0.0057" pitch_deg="-31.6" lean_deg="-3.2"/>
    <foot duration_s="0.253" sway_m="0.0696" forward_m="0.0679" side_m="0.0269" lift_m="0.0033" pitch_deg="-12.6" lean_deg="15.1"/>
    <foot duration_s="0.096" sway_m="0.0563" forward_m="0.1211" side_m="0.0167" lift_m="0.0077" pitch_deg="20.8" lean_deg="-2.7"/>
    <foot duration_s="0.316" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <motion name="get_up_front" lie_first="true" still_rad_s="0.6" still_cycles="3">
    <frame duration_s="0.060">
      <joint name="raj1" deg="78.8"/>
      <joint name="raj2" deg="-41.1"/>
      <joint name="raj3" deg="6.2"/>
      <joint name="raj4" deg="19.0"/>
      <joint name="laj1" deg="78.8"/>
      <joint name="laj2" deg="41.1"/>
      <joint name="laj3" deg="-6.2"/>
      <joint name="laj4" deg="-19.0"/>
      <joint name="rlj1" deg="-19.2"/>
      <joint name="rlj2" deg="3.3"/>
      <joint name="rlj3" deg="-4.5"/>
      <joint name="rlj4" deg="-45.0"/>
      <joint name="rlj5" deg="73.0"/>
      <joint name="rlj6" deg="9.6"/>
      <joint name="llj1" deg="-19.2"/>
      <joint name="llj2" deg="-3.3"/>
      <joint name="llj3" deg="-4.5"/>
      <joint name="llj4" deg="-45.0"/>
      <joint name="llj5" deg="73.0"/>
      <joint name="llj6" deg="-9.6"/>
    </frame>
    <frame duration_s="0.074">
      <joint name="raj1" deg="96.9"/>
      <joint name="raj2" deg="-33.9"/>
      <joint name="raj3" deg="90.6"/>
      <joint name="raj4" deg="4.8"/>
      <joint name="laj1" deg="96.9"/>
      <joint name="laj2" deg="33.9"/>
      <joint name="laj3" deg="-90.6"/>
      <joint name="laj4" deg="-4.8"/>
      <joint name="rlj1" deg="-5.1"/>
      <joint name="rlj2" deg="-6.0"/>
      <joint name="rlj3" deg="8.3"/>
      <joint name="rlj4" deg="-112.2"/>
      <joint name="rlj5" deg="-1.8"/>
      <joint name="rlj6" deg="-2.1"/>
      <joint name="llj1" deg="-5.1"/>
      <joint name="llj2" deg="6.0"/>
      <joint name="llj3" deg="8.3"/>
      <joint name="llj4" deg="-112.2"/>
      <joint name="llj5" deg="-1.8"/>
      <joint name="llj6" deg="2.1"/>
    </frame>
    <frame duration_s="0.127">
      <joint name="raj1" deg="89.4"/>
      <joint name="raj2" deg="-53.7"/>
      <joint name="raj3" deg="85.8"/>
      <joint name="raj4" deg="72.5"/>
      <joint name="laj1" deg="89.4"/>
      <joint name="laj2" deg="53.7"/>
      <joint name="laj3" deg="-85.8"/>
      <joint name="laj4" deg="-72.5"/>
      <joint name="rlj1" deg="-63.9"/>
      <joint name="rlj2" deg="-16.9"/>
      <joint name="rlj3" deg="57.8"/>
      <joint name="rlj4" deg="-115.1"/>
      <joint name="rlj5" deg="22.5"/>
      <joint name="rlj6" deg="-18.8"/>
      <joint name="llj1" deg="-63.9"/>
      <joint name="llj2" deg="16.9"/>
      <joint name="llj3" deg="57.8"/>
      <joint name="llj4" deg="-115.1"/>
      <joint name="llj5" deg="22.5"/>
      <joint name="llj6" deg="18.8"/>
    </frame>
    <frame duration_s="0.209">
      <joint name="raj1" deg="-2.0"/>
      <joint name="raj2" deg="-62.6"/>
      <joint name="raj3" deg="57.7"/>
      <joint name="raj4" deg="73.3"/>
      <joint name="laj1" deg="-2.0"/>
      <joint name="laj2" deg="62.6"/>
      <joint name="laj3" deg="-57.7"/>
      <joint name="laj4" deg="-73.3"/>
      <joint name="rlj1" deg="-75.5"/>
      <joint name="rlj2" deg="-5.9"/>
      <joint name="rlj3" deg="64.3"/>
      <joint name="rlj4" deg="-49.3"/>
      <joint name="rlj5" deg="44.9"/>
      <joint name="rlj6" deg="32.3"/>
      <joint name="llj1" deg="-75.5"/>
      <joint name="llj2" deg="5.9"/>
      <joint name="llj3" deg="64.3"/>
      <joint name="llj4" deg="-49.3"/>
      <joint name="llj5" deg="44.9"/>
      <joint name="llj6" deg="-32.3"/>
    </frame>
    <frame duration_s="0.179">
      <joint name="raj1" deg="-20.3"/>
      <joint name="raj2" deg="-16.6"/>
      <joint name="raj3" deg="52.7"/>
      <joint name="raj4" deg="79.0"/>
      <joint name="laj1" deg="-20.3"/>
      <joint name="laj2" deg="16.6"/>
      <joint name="laj3" deg="-52.7"/>
      <joint name="laj4" deg="-79.0"/>
      <joint name="rlj1" deg="-47.8"/>
      <joint name="rlj2" deg="-29.4"/>
      <joint name="rlj3" deg="98.0"/>
      <joint name="rlj4" deg="-74.6"/>
      <joint name="rlj5" deg="13.5"/>
      <joint name="rlj6" deg="39.6"/>
      <joint name="llj1" deg="-47.8"/>
      <joint name="llj2" deg="29.4"/>
      <joint name="llj3" deg="98.0"/>
      <joint name="llj4" deg="-74.6"/>
      <joint name="llj5" deg="13.5"/>
      <joint name="llj6" deg="-39.6"/>
    </frame>
    <frame duration_s="0.358">
      <joint name="raj1" deg="-1.5"/>
      <joint name="raj2" deg="-8.6"/>
      <joint name="raj3" deg="-2.6"/>
      <joint name="raj4" deg="69.6"/>
      <joint name="laj1" deg="-1.5"/>
      <joint name="laj2" deg="8.6"/>
      <joint name="laj3" deg="2.6"/>
      <joint name="laj4" deg="-69.6"/>
      <joint name="rlj1" deg="-13.6"/>
      <joint name="rlj2" deg="-32.3"/>
      <joint name="rlj3" deg="64.7"/>
      <joint name="rlj4" deg="-59.2"/>
      <joint name="rlj5" deg="13.8"/>
      <joint name="rlj6" deg="12.4"/>
      <joint name="llj1" deg="-13.6"/>
      <joint name="llj2" deg="32.3"/>
      <joint name="llj3" deg="64.7"/>
      <joint name="llj4" deg="-59.2"/>
      <joint name="llj5" deg="13.8"/>
      <joint name="llj6" deg="-12.4"/>
    </frame>
    <frame duration_s="0.367">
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
    <frame duration_s="0.418">
      <joint name="raj1" deg="-100.1"/>
      <joint name="raj2" deg="-40.9"/>
      <joint name="raj3" deg="-73.0"/>
      <joint name="raj4" deg="78.3"/>
      <joint name="laj1" deg="-100.1"/>
      <joint name="laj2" deg="40.9"/>
      <joint name="laj3" deg="73.0"/>
      <joint name="laj4" deg="-78.3"/>
      <joint name="rlj1" deg="-18.1"/>
      <joint name="rlj2" deg="2.4"/>
      <joint name="rlj3" deg="41.2"/>
      <joint name="rlj4" deg="-19.7"/>
      <joint name="rlj5" deg="-15.8"/>
      <joint name="rlj6" deg="33.4"/>
      <joint name="llj1" deg="-18.1"/>
      <joint name="llj2" deg="-2.4"/>
      <joint name="llj3" deg="41.2"/>
      <joint name="llj4" deg="-19.7"/>
      <joint name="llj5" deg="-15.8"/>
      <joint name="llj6" deg="-33.4"/>
    </frame>
    <frame duration_s="0.082">
      <joint name="raj1" deg="2.3"/>
      <joint name="raj2" deg="-35.0"/>
      <joint name="raj3" deg="53.7"/>
      <joint name="raj4" deg="16.7"/>
      <joint name="laj1" deg="2.3"/>
      <joint name="laj2" deg="35.0"/>
      <joint name="laj3" deg="-53.7"/>
      <joint name="laj4" deg="-16.7"/>
      <joint name="rlj1" deg="-60.3"/>
      <joint name="rlj2" deg="-12.9"/>
      <joint name="rlj3" deg="60.9"/>
      <joint name="rlj4" deg="-55.0"/>
      <joint name="rlj5" deg="-3.9"/>
      <joint name="rlj6" deg="-5.0"/>
      <joint name="llj1" deg="-60.3"/>
      <joint name="llj2" deg="12.9"/>
      <joint name="llj3" deg="60.9"/>
      <joint name="llj4" deg="-55.0"/>
      <joint name="llj5" deg="-3.9"/>
      <joint name="llj6" deg="5.0"/>
    </frame>
    <frame duration_s="0.135">
      <joint name="raj1" deg="118.0"/>
      <joint name="raj2" deg="-22.2"/>
      <joint name="raj3" deg="54.0"/>
      <joint name="raj4" deg="37.1"/>
      <joint name="laj1" deg="118.0"/>
      <joint name="laj2" deg="22.2"/>
      <joint name="laj3" deg="-54.0"/>
      <joint name="laj4" deg="-37.1"/>
      <joint name="rlj1" deg="-66.0"/>
      <joint name="rlj2" deg="-30.7"/>
      <joint name="rlj3" deg="91.0"/>
      <joint name="rlj4" deg="-62.4"/>
      <joint name="rlj5" deg="15.2"/>
      <joint name="rlj6" deg="-16.6"/>
      <joint name="llj1" deg="-66.0"/>
      <joint name="llj2" deg="30.7"/>
      <joint name="llj3" deg="91.0"/>
      <joint name="llj4" deg="-62.4"/>
      <joint name="llj5" deg="15.2"/>
      <joint name="llj6" deg="16.6"/>
    </frame>
    <frame duration_s="0.222">
      <joint name="raj1" deg="13.3"/>
      <joint name="raj2" deg="-61.4"/>
      <joint name="raj3" deg="60.2"/>
      <joint name="raj4" deg="28.2"/>
      <joint name="laj1" deg="13.3"/>
      <joint name="laj2" deg="61.4"/>
      <joint name="laj3" deg="-60.2"/>
      <joint name="laj4" deg="-28.2"/>
      <joint name="rlj1" deg="-81.5"/>
      <joint name="rlj2" deg="-26.4"/>
      <joint name="rlj3" deg="41.2"/>
      <joint name="rlj4" deg="-88.5"/>
      <joint name="rlj5" deg="43.8"/>
      <joint name="rlj6" deg="22.5"/>
      <joint name="llj1" deg="-81.5"/>
      <joint name="llj2" deg="26.4"/>
      <joint name="llj3" deg="41.2"/>
      <joint name="llj4" deg="-88.5"/>
      <joint name="llj5" deg="43.8"/>
      <joint name="llj6" deg="-22.5"/>
    </frame>
    <frame duration_s="0.143">
      <joint name="raj1" deg="-19.1"/>
      <joint name="raj2" deg="-42.4"/>
      <joint name="raj3" deg="118.0"/>
      <joint name="raj4" deg="68.2"/>
      <joint name="laj1" deg="-19.1"/>
      <joint name="laj2" deg="42.4"/>
      <joint name="laj3" deg="-118.0"/>
      <joint name="laj4" deg="-68.2"/>
      <joint name="rlj1" deg="-75.5"/>
      <joint name="rlj2" deg="-26.4"/>
      <joint name="rlj3" deg="-4.1"/>
      <joint name="rlj4" deg="-61.3"/>
      <joint name="rlj5" deg="47.4"/>
      <joint name="rlj6" deg="19.4"/>
      <joint name="llj1" deg="-75.5"/>
      <joint name="llj2" deg="26.4"/>
      <joint name="llj3" deg="-4.1"/>
      <joint name="llj4" deg="-61.3"/>
      <joint name="llj5" deg="47.4"/>
      <joint name="llj6" deg="-19.4"/>
    </frame>
    <frame duration_s="0.472">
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
