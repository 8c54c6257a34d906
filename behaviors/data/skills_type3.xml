<?xml version="1.0" encoding="UTF-8"?>
<!-- Skill parameters of NAO hetero type 3, tuned on the stand-in's physics (bench/behaviors). -->
<skills type="3">
  <control gain_per_s="20" max_speed_rad_s="6.0"/>
  <walk_control gain_per_s="20" max_speed_rad_s="6.0" lead_s="0"/>
  <posture foot_height_m="0.4" foot_forward_m="0.0" foot_spread_m="0.01" torso_lean_deg="0" arm_pitch_deg="-90" arm_roll_deg="-22" elbow_deg="30"/>
  <walk step_period_s="0.28" double_support="0.3" lift_m="0.02" sway_m="0.025" max_forward_m="0.05" max_backward_m="0.02" max_side_m="0.08" max_turn_deg="8" turn_in_place_deg="50" step_change_m="0.015" balance_gain="0.0"/>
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
  <kick name="long" min_distance_m="5" max_distance_m="40" ball_forward_m="0.1774" ball_side_m="0.07273" angle_deg="10.51" max_speed_rad_s="6.139">
    <foot duration_s="0.398" sway_m="0.0376" forward_m="0.0412" side_m="0.0097" lift_m="0.0109" pitch_deg="1.6" lean_deg="-7.5"/>
    <foot duration_s="0.408" sway_m="0.1001" forward_m="-0.0657" side_m="-0.0015" lift_m="0.0121" pitch_deg="3.6" lean_deg="11.4"/>
    <foot duration_s="0.092" sway_m="0.0507" forward_m="0.2387" side_m="0.0154" lift_m="0.0131" pitch_deg="-14.4" lean_deg="1.0"/>
    <foot duration_s="0.466" sway_m="0.0489" forward_m="-0.0365" side_m="0.0160" lift_m="0.0233" pitch_deg="-4.5" lean_deg="0.1"/>
    <foot duration_s="0.271" sway_m="0.0604" forward_m="0.0709" side_m="0.0226" lift_m="0.0195" pitch_deg="3.4" lean_deg="0.6"/>
    <foot duration_s="0.521" sway_m="0.0000" forward_m="0.0000" side_m="0.0000" lift_m="0.0000" pitch_deg="0.0" lean_deg="0.0"/>
  </kick>
  <motion name="get_up_front" lie_first="true" still_rad_s="0.6" still_cycles="3">
    <frame duration_s="0.134">
      <joint name="raj1" deg="91.2"/>
      <joint name="raj2" deg="-3.9"/>
      <joint name="raj3" deg="86.7"/>
      <joint name="raj4" deg="64.3"/>
      <joint name="laj1" deg="91.2"/>
      <joint name="laj2" deg="3.9"/>
      <joint name="laj3" deg="-86.7"/>
      <joint name="laj4" deg="-64.3"/>
      <joint name="rlj1" deg="-5.2"/>
      <joint name="rlj2" deg="4.9"/>
      <joint name="rlj3" deg="15.2"/>
      <joint name="rlj4" deg="-1.5"/>
      <joint name="rlj5" deg="63.1"/>
      <joint name="rlj6" deg="34.8"/>
      <joint name="llj1" deg="-5.2"/>
      <joint name="llj2" deg="-4.9"/>
      <joint name="llj3" deg="15.2"/>
      <joint name="llj4" deg="-1.5"/>
      <joint name="llj5" deg="63.1"/>
      <joint name="llj6" deg="-34.8"/>
    </frame>
    <frame duration_s="0.139">
      <joint name="raj1" deg="10.9"/>
      <joint name="raj2" deg="-20.2"/>
      <joint name="raj3" deg="115.4"/>
      <joint name="raj4" deg="1.0"/>
      <joint name="laj1" deg="10.9"/>
      <joint name="laj2" deg="20.2"/>
      <joint name="laj3" deg="-115.4"/>
      <joint name="laj4" deg="-1.0"/>
      <joint name="rlj1" deg="-40.9"/>
      <joint name="rlj2" deg="-8.6"/>
      <joint name="rlj3" deg="2.5"/>
      <joint name="rlj4" deg="-55.0"/>
      <joint name="rlj5" deg="-40.4"/>
      <joint name="rlj6" deg="-14.0"/>
      <joint name="llj1" deg="-40.9"/>
      <joint name="llj2" deg="8.6"/>
      <joint name="llj3" deg="2.5"/>
      <joint name="llj4" deg="-55.0"/>
      <joint name="llj5" deg="-40.4"/>
      <joint name="llj6" deg="14.0"/>
    </frame>
    <frame duration_s="0.103">
      <joint name="raj1" deg="80.5"/>
      <joint name="raj2" deg="-18.4"/>
      <joint name="raj3" deg="-6.0"/>
      <joint name="raj4" deg="26.0"/>
      <joint name="laj1" deg="80.5"/>
      <joint name="laj2" deg="18.4"/>
      <joint name="laj3" deg="6.0"/>
      <joint name="laj4" deg="-26.0"/>
      <joint name="rlj1" deg="-60.0"/>
      <joint name="rlj2" deg="-1.3"/>
      <joint name="rlj3" deg="36.4"/>
      <joint name="rlj4" deg="-74.0"/>
      <joint name="rlj5" deg="12.1"/>
      <joint name="rlj6" deg="21.9"/>
      <joint name="llj1" deg="-60.0"/>
      <joint name="llj2" deg="1.3"/>
      <joint name="llj3" deg="36.4"/>
      <joint name="llj4" deg="-74.0"/>
      <joint name="llj5" deg="12.1"/>
      <joint name="llj6" deg="-21.9"/>
    </frame>
    <frame duration_s="0.511">
      <joint name="raj1" deg="-9.2"/>
      <joint name="raj2" deg="-11.1"/>
      <joint name="raj3" deg="41.6"/>
      <joint name="raj4" deg="88.0"/>
      <joint name="laj1" deg="-9.2"/>
      <joint name="laj2" deg="11.1"/>
      <joint name="laj3" deg="-41.6"/>
      <joint name="laj4" deg="-88.0"/>
      <joint name="rlj1" deg="-64.3"/>
      <joint name="rlj2" deg="-27.1"/>
      <joint name="rlj3" deg="95.0"/>
      <joint name="rlj4" deg="-117.0"/>
      <joint name="rlj5" deg="38.8"/>
      <joint name="rlj6" deg="34.7"/>
      <joint name="llj1" deg="-64.3"/>
      <joint name="llj2" deg="27.1"/>
      <joint name="llj3" deg="95.0"/>
      <joint name="llj4" deg="-117.0"/>
      <joint name="llj5" deg="38.8"/>
      <joint name="llj6" deg="-34.7"/>
    </frame>
    <frame duration_s="0.329">
      <joint name="raj1" deg="-99.8"/>
      <joint name="raj2" deg="-21.9"/>
      <joint name="raj3" deg="109.3"/>
      <joint name="raj4" deg="7.3"/>
      <joint name="laj1" deg="-99.8"/>
      <joint name="laj2" deg="21.9"/>
      <joint name="laj3" deg="-109.3"/>
      <joint name="laj4" deg="-7.3"/>
      <joint name="rlj1" deg="-46.3"/>
      <joint name="rlj2" deg="-32.3"/>
      <joint name="rlj3" deg="93.8"/>
      <joint name="rlj4" deg="-102.8"/>
      <joint name="rlj5" deg="31.2"/>
      <joint name="rlj6" deg="31.8"/>
      <joint name="llj1" deg="-46.3"/>
      <joint name="llj2" deg="32.3"/>
      <joint name="llj3" deg="93.8"/>
      <joint name="llj4" deg="-102.8"/>
      <joint name="llj5" deg="31.2"/>
      <joint name="llj6" deg="-31.8"/>
    </frame>
    <frame duration_s="0.236">
      <joint name="raj1" deg="26.4"/>
      <joint name="raj2" deg="-34.5"/>
      <joint name="raj3" deg="103.4"/>
      <joint name="raj4" deg="47.1"/>
      <joint name="laj1" deg="26.4"/>
      <joint name="laj2" deg="34.5"/>
      <joint name="laj3" deg="-103.4"/>
      <joint name="laj4" deg="-47.1"/>
      <joint name="rlj1" deg="-32.8"/>
      <joint name="rlj2" deg="-8.2"/>
      <joint name="rlj3" deg="48.3"/>
      <joint name="rlj4" deg="-55.8"/>
      <joint name="rlj5" deg="14.3"/>
      <joint name="rlj6" deg="11.6"/>
      <joint name="llj1" deg="-32.8"/>
      <joint name="llj2" deg="8.2"/>
      <joint name="llj3" deg="48.3"/>
      <joint name="llj4" deg="-55.8"/>
      <joint name="llj5" deg="14.3"/>
      <joint name="llj6" deg="-11.6"/>
    </frame>
    <frame duration_s="0.327">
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
