<?xml version="1.0" encoding="UTF-8"?>
<!-- Skill parameters of NAO hetero type 3, tuned on the stand-in's physics (bench/behaviors). -->
<skills type="3">
  <control gain_per_s="20" max_speed_rad_s="6.0"/>
  <walk_control gain_per_s="20" max_speed_rad_s="6.0" lead_s="0"/>
  <posture foot_height_m="0.4" foot_forward_m="0.0" foot_spread_m="0.01" torso_lean_deg="0" arm_pitch_deg="-90" arm_roll_deg="-22" elbow_deg="30"/>
  <walk step_period_s="0.28" double_support="0.3" lift_m="0.02" sway_m="0.02" max_forward_m="0.05" max_backward_m="0.02" max_side_m="0.02" max_turn_deg="8" turn_in_place_deg="25" step_change_m="0.015" balance_gain="0.0"/>
  <fast_walk step_period_s="0.1771" double_support="0.0663" lift_m="0.05001" sway_m="0.007225" max_forward_m="0.19" step_change_m="0.04906" balance_gain="0.1586" foot_height_m="0.3583" foot_forward_m="-0.02002" foot_spread_m="-0.008924" torso_lean_deg="7.09" blend_per_step="0.4198"/>
  <head scan_amplitude_deg="100" scan_period_s="4" pitch_deg="-20"/>
  <approach position_tolerance_m="0.15" heading_tolerance_deg="12" slow_down_m="0.4" slow_down_speed_m_s="0.4" turn_gain="1.2" kick_tolerance_m="0.03"/>
  <kick name="short" min_distance_m="0" max_distance_m="5" ball_forward_m="0.1603" ball_side_m="0.05783" angle_deg="0.5397">
    <foot duration_s="0.482" sway_m="0.0565" forward_m="-0.0037" side_m="0.0216" lift_m="0.0084" pitch_deg="-12.7" lean_deg="-7.8"/>
    <foot duration_s="0.195" sway_m="0.0759" forward_m="-0.0507" side_m="-0.0021" lift_m="0.0196" pitch_deg="0.4" lean_deg="4.2"/>
    <foot duration_s="0.172" sway_m="0.0566" forward_m="0.2112" side_m="-0.0420" lift_m="0.0385" pitch_deg="-12.7" lean_deg="-7.2"/>
    <foot duration_s="0.495" sway_m="0.0516" forward_m="0.0068" side_m="0.0380" lift_m="0.0212" pitch_deg="-5.7" lean_deg="-9.7"/>
    <foot duration_s="0.377" sway_m="0.0358" forward_m="0.0740" side_m="-0.0063" lift_m="0.0112" pitch_deg="24.0" lean_deg="-9.5"/>
    <foot duration_s="0.222" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <kick name="long" min_distance_m="5" max_distance_m="40" ball_forward_m="0.1774" ball_side_m="0.07273" angle_deg="10.51">
    <foot duration_s="0.398" sway_m="0.0376" forward_m="0.0412" side_m="0.0097" lift_m="0.0109" pitch_deg="1.6" lean_deg="-7.5"/>
    <foot duration_s="0.408" sway_m="0.1001" forward_m="-0.0657" side_m="-0.0015" lift_m="0.0121" pitch_deg="3.6" lean_deg="11.4"/>
    <foot duration_s="0.092" sway_m="0.0507" forward_m="0.2387" side_m="0.0154" lift_m="0.0131" pitch_deg="-14.4" lean_deg="1.0"/>
    <foot duration_s="0.466" sway_m="0.0489" forward_m="-0.0365" side_m="0.0160" lift_m="0.0233" pitch_deg="-4.5" lean_deg="0.1"/>
    <foot duration_s="0.271" sway_m="0.0604" forward_m="0.0709" side_m="0.0226" lift_m="0.0195" pitch_deg="3.4" lean_deg="0.6"/>
    <foot duration_s="0.521" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <motion name="get_up_front" lie_first="true" still_rad_s="0.6" still_cycles="3">
    <frame duration_s="0.060">
      <joint name="raj1" deg="108.6"/>
      <joint name="raj2" deg="-4.9"/>
      <joint name="raj3" deg="105.1"/>
      <joint name="raj4" deg="72.8"/>
      <joint name="laj1" deg="108.6"/>
      <joint name="laj2" deg="4.9"/>
      <joint name="laj3" deg="-105.1"/>
      <joint name="laj4" deg="-72.8"/>
      <joint name="rlj1" deg="-10.9"/>
      <joint name="rlj2" deg="2.3"/>
      <joint name="rlj3" deg="23.8"/>
      <joint name="rlj4" deg="-14.5"/>
      <joint name="rlj5" deg="61.7"/>
      <joint name="rlj6" deg="33.6"/>
      <joint name="llj1" deg="-10.9"/>
      <joint name="llj2" deg="-2.3"/>
      <joint name="llj3" deg="23.8"/>
      <joint name="llj4" deg="-14.5"/>
      <joint name="llj5" deg="61.7"/>
      <joint name="llj6" deg="-33.6"/>
    </frame>
    <frame duration_s="0.167">
      <joint name="raj1" deg="-3.9"/>
      <joint name="raj2" deg="-27.1"/>
      <joint name="raj3" deg="80.1"/>
      <joint name="raj4" deg="1.0"/>
      <joint name="laj1" deg="-3.9"/>
      <joint name="laj2" deg="27.1"/>
      <joint name="laj3" deg="-80.1"/>
      <joint name="laj4" deg="-1.0"/>
      <joint name="rlj1" deg="-58.8"/>
      <joint name="rlj2" deg="-24.8"/>
      <joint name="rlj3" deg="-1.8"/>
      <joint name="rlj4" deg="-59.1"/>
      <joint name="rlj5" deg="-37.8"/>
      <joint name="rlj6" deg="-14.7"/>
      <joint name="llj1" deg="-58.8"/>
      <joint name="llj2" deg="24.8"/>
      <joint name="llj3" deg="-1.8"/>
      <joint name="llj4" deg="-59.1"/>
      <joint name="llj5" deg="-37.8"/>
      <joint name="llj6" deg="14.7"/>
    </frame>
    <frame duration_s="0.134">
      <joint name="raj1" deg="93.3"/>
      <joint name="raj2" deg="-14.1"/>
      <joint name="raj3" deg="-15.9"/>
      <joint name="raj4" deg="11.7"/>
      <joint name="laj1" deg="93.3"/>
      <joint name="laj2" deg="14.1"/>
      <joint name="laj3" deg="15.9"/>
      <joint name="laj4" deg="-11.7"/>
      <joint name="rlj1" deg="-56.1"/>
      <joint name="rlj2" deg="-4.5"/>
      <joint name="rlj3" deg="49.9"/>
      <joint name="rlj4" deg="-102.9"/>
      <joint name="rlj5" deg="17.2"/>
      <joint name="rlj6" deg="15.1"/>
      <joint name="llj1" deg="-56.1"/>
      <joint name="llj2" deg="4.5"/>
      <joint name="llj3" deg="49.9"/>
      <joint name="llj4" deg="-102.9"/>
      <joint name="llj5" deg="17.2"/>
      <joint name="llj6" deg="-15.1"/>
    </frame>
    <frame duration_s="0.574">
      <joint name="raj1" deg="13.3"/>
      <joint name="raj2" deg="-23.6"/>
      <joint name="raj3" deg="42.0"/>
      <joint name="raj4" deg="84.8"/>
      <joint name="laj1" deg="13.3"/>
      <joint name="laj2" deg="23.6"/>
      <joint name="laj3" deg="-42.0"/>
      <joint name="laj4" deg="-84.8"/>
      <joint name="rlj1" deg="-62.6"/>
      <joint name="rlj2" deg="-23.1"/>
      <joint name="rlj3" deg="98.0"/>
      <joint name="rlj4" deg="-117.8"/>
      <joint name="rlj5" deg="41.1"/>
      <joint name="rlj6" deg="36.3"/>
      <joint name="llj1" deg="-62.6"/>
      <joint name="llj2" deg="23.1"/>
      <joint name="llj3" deg="98.0"/>
      <joint name="llj4" deg="-117.8"/>
      <joint name="llj5" deg="41.1"/>
      <joint name="llj6" deg="-36.3"/>
    </frame>
    <frame duration_s="0.328">
      <joint name="raj1" deg="-80.5"/>
      <joint name="raj2" deg="-33.5"/>
      <joint name="raj3" deg="84.2"/>
      <joint name="raj4" deg="13.7"/>
      <joint name="laj1" deg="-80.5"/>
      <joint name="laj2" deg="33.5"/>
      <joint name="laj3" deg="-84.2"/>
      <joint name="laj4" deg="-13.7"/>
      <joint name="rlj1" deg="-51.8"/>
      <joint name="rlj2" deg="-34.3"/>
      <joint name="rlj3" deg="92.2"/>
      <joint name="rlj4" deg="-117.7"/>
      <joint name="rlj5" deg="38.3"/>
      <joint name="rlj6" deg="36.7"/>
      <joint name="llj1" deg="-51.8"/>
      <joint name="llj2" deg="34.3"/>
      <joint name="llj3" deg="92.2"/>
      <joint name="llj4" deg="-117.7"/>
      <joint name="llj5" deg="38.3"/>
      <joint name="llj6" deg="-36.7"/>
    </frame>
    <frame duration_s="0.256">
      <joint name="raj1" deg="13.2"/>
      <joint name="raj2" deg="-40.7"/>
      <joint name="raj3" deg="117.9"/>
      <joint name="raj4" deg="50.4"/>
      <joint name="laj1" deg="13.2"/>
      <joint name="laj2" deg="40.7"/>
      <joint name="laj3" deg="-117.9"/>
      <joint name="laj4" deg="-50.4"/>
      <joint name="rlj1" deg="-31.9"/>
      <joint name="rlj2" deg="-6.7"/>
      <joint name="rlj3" deg="47.6"/>
      <joint name="rlj4" deg="-49.6"/>
      <joint name="rlj5" deg="7.1"/>
      <joint name="rlj6" deg="4.3"/>
      <joint name="llj1" deg="-31.9"/>
      <joint name="llj2" deg="6.7"/>
      <joint name="llj3" deg="47.6"/>
      <joint name="llj4" deg="-49.6"/>
      <joint name="llj5" deg="7.1"/>
      <joint name="llj6" deg="-4.3"/>
    </frame>
    <frame duration_s="0.599">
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
  <motion name="get_up_back" lie_first="true" still_rad_s="0.6" still_cycles="3">
    <frame duration_s="0.595">
      <joint name="raj1" deg="-44.1"/>
      <joint name="raj2" deg="-24.5"/>
      <joint name="raj3" deg="-96.2"/>
      <joint name="raj4" deg="65.6"/>
      <joint name="laj1" deg="-44.1"/>
      <joint name="laj2" deg="24.5"/>
      <joint name="laj3" deg="96.2"/>
      <joint name="laj4" deg="-65.6"/>
      <joint name="rlj1" deg="-44.3"/>
      <joint name="rlj2" deg="-4.1"/>
      <joint name="rlj3" deg="25.2"/>
      <joint name="rlj4" deg="-13.7"/>
      <joint name="rlj5" deg="-20.9"/>
      <joint name="rlj6" deg="32.1"/>
      <joint name="llj1" deg="-44.3"/>
      <joint name="llj2" deg="4.1"/>
      <joint name="llj3" deg="25.2"/>
      <joint name="llj4" deg="-13.7"/>
      <joint name="llj5" deg="-20.9"/>
      <joint name="llj6" deg="-32.1"/>
    </frame>
    <frame duration_s="0.104">
      <joint name="raj1" deg="36.0"/>
      <joint name="raj2" deg="-49.7"/>
      <joint name="raj3" deg="-28.7"/>
      <joint name="raj4" deg="8.2"/>
      <joint name="laj1" deg="36.0"/>
      <joint name="laj2" deg="49.7"/>
      <joint name="laj3" deg="28.7"/>
      <joint name="laj4" deg="-8.2"/>
      <joint name="rlj1" deg="-74.3"/>
      <joint name="rlj2" deg="2.8"/>
      <joint name="rlj3" deg="93.9"/>
      <joint name="rlj4" deg="-103.6"/>
      <joint name="rlj5" deg="26.0"/>
      <joint name="rlj6" deg="-9.6"/>
      <joint name="llj1" deg="-74.3"/>
      <joint name="llj2" deg="-2.8"/>
      <joint name="llj3" deg="93.9"/>
      <joint name="llj4" deg="-103.6"/>
      <joint name="llj5" deg="26.0"/>
      <joint name="llj6" deg="9.6"/>
    </frame>
    <frame duration_s="0.195">
      <joint name="raj1" deg="70.1"/>
      <joint name="raj2" deg="-10.4"/>
      <joint name="raj3" deg="-7.4"/>
      <joint name="raj4" deg="59.9"/>
      <joint name="laj1" deg="70.1"/>
      <joint name="laj2" deg="10.4"/>
      <joint name="laj3" deg="7.4"/>
      <joint name="laj4" deg="-59.9"/>
      <joint name="rlj1" deg="-88.0"/>
      <joint name="rlj2" deg="-34.2"/>
      <joint name="rlj3" deg="91.6"/>
      <joint name="rlj4" deg="-94.1"/>
      <joint name="rlj5" deg="9.1"/>
      <joint name="rlj6" deg="-20.7"/>
      <joint name="llj1" deg="-88.0"/>
      <joint name="llj2" deg="34.2"/>
      <joint name="llj3" deg="91.6"/>
      <joint name="llj4" deg="-94.1"/>
      <joint name="llj5" deg="9.1"/>
      <joint name="llj6" deg="20.7"/>
    </frame>
    <frame duration_s="0.122">
      <joint name="raj1" deg="104.5"/>
      <joint name="raj2" deg="-41.6"/>
      <joint name="raj3" deg="59.0"/>
      <joint name="raj4" deg="3.0"/>
      <joint name="laj1" deg="104.5"/>
      <joint name="laj2" deg="41.6"/>
      <joint name="laj3" deg="-59.0"/>
      <joint name="laj4" deg="-3.0"/>
      <joint name="rlj1" deg="-83.6"/>
      <joint name="rlj2" deg="-34.9"/>
      <joint name="rlj3" deg="48.8"/>
      <joint name="rlj4" deg="-116.3"/>
      <joint name="rlj5" deg="29.2"/>
      <joint name="rlj6" deg="12.2"/>
      <joint name="llj1" deg="-83.6"/>
      <joint name="llj2" deg="34.9"/>
      <joint name="llj3" deg="48.8"/>
      <joint name="llj4" deg="-116.3"/>
      <joint name="llj5" deg="29.2"/>
      <joint name="llj6" deg="-12.2"/>
    </frame>
    <frame duration_s="0.088">
      <joint name="raj1" deg="-89.7"/>
      <joint name="raj2" deg="-73.4"/>
      <joint name="raj3" deg="68.1"/>
      <joint name="raj4" deg="9.5"/>
      <joint name="laj1" deg="-89.7"/>
      <joint name="laj2" deg="73.4"/>
      <joint name="laj3" deg="-68.1"/>
      <joint name="laj4" deg="-9.5"/>
      <joint name="rlj1" deg="-49.0"/>
      <joint name="rlj2" deg="-35.8"/>
      <joint name="rlj3" deg="-4.6"/>
      <joint name="rlj4" deg="-43.1"/>
      <joint name="rlj5" deg="47.5"/>
      <joint name="rlj6" deg="22.1"/>
      <joint name="llj1" deg="-49.0"/>
      <joint name="llj2" deg="35.8"/>
      <joint name="llj3" deg="-4.6"/>
      <joint name="llj4" deg="-43.1"/>
      <joint name="llj5" deg="47.5"/>
      <joint name="llj6" deg="-22.1"/>
    </frame>
    <frame duration_s="0.566">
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
