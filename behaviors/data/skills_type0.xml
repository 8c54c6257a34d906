<?xml version="1.0" encoding="UTF-8"?>
<!-- Skill parameters of NAO hetero type 0, tuned on the stand-in's physics (bench/behaviors). -->
<skills type="0">
  <control gain_per_s="20" max_speed_rad_s="6.0"/>
  <posture foot_height_m="0.35" foot_forward_m="0.0" foot_spread_m="0.01" torso_lean_deg="0" arm_pitch_deg="-90" arm_roll_deg="-10" elbow_deg="30"/>
  <walk step_period_s="0.28" double_support="0.3" lift_m="0.02" sway_m="0.02" max_forward_m="0.05" max_backward_m="0.02" max_side_m="0.02" max_turn_deg="12" step_change_m="0.015" balance_gain="0.0"/>
  <fast_walk step_period_s="0.1" double_support="0" lift_m="0.04205" sway_m="0.0005736" max_forward_m="0.06954" step_change_m="0.02964" balance_gain="-0.01188" foot_height_m="0.3465" foot_forward_m="-0.03569" foot_spread_m="-0.005448" torso_lean_deg="9.852" blend_per_step="0.3804"/>
  <head scan_amplitude_deg="100" scan_period_s="4" pitch_deg="-20"/>
  <approach position_tolerance_m="0.15" heading_tolerance_deg="12" slow_down_m="0.4" turn_gain="1.2" kick_tolerance_m="0.03"/>
  <kick name="short" min_distance_m="0" max_distance_m="5" ball_forward_m="0.14" ball_side_m="0.05">
    <frame duration_s="0.5">
      <joint name="rlj3" deg="23"/>
      <joint name="llj3" deg="23"/>
      <joint name="rlj4" deg="-46"/>
      <joint name="llj4" deg="-46"/>
      <joint name="rlj5" deg="23"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="rlj2" deg="-10"/>
      <joint name="llj2" deg="-10"/>
      <joint name="rlj6" deg="10"/>
      <joint name="llj6" deg="10"/>
      <joint name="raj1" deg="-90"/>
      <joint name="laj1" deg="-90"/>
      <joint name="raj2" deg="-10"/>
      <joint name="laj2" deg="10"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="30"/>
      <joint name="laj4" deg="-30"/>
    </frame>
    <frame duration_s="0.3">
      <joint name="llj3" deg="23"/>
      <joint name="llj4" deg="-46"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj3" deg="30"/>
      <joint name="rlj4" deg="-90"/>
      <joint name="rlj5" deg="60"/>
    </frame>
    <frame duration_s="0.3">
      <joint name="llj3" deg="23"/>
      <joint name="llj4" deg="-46"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj3" deg="0"/>
      <joint name="rlj4" deg="-100"/>
      <joint name="rlj5" deg="70"/>
    </frame>
    <frame duration_s="0.3">
      <joint name="llj3" deg="23"/>
      <joint name="llj4" deg="-46"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj3" deg="60"/>
      <joint name="rlj4" deg="-15"/>
      <joint name="rlj5" deg="0"/>
    </frame>
    <frame duration_s="0.3">
      <joint name="llj3" deg="23"/>
      <joint name="llj4" deg="-46"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj3" deg="30"/>
      <joint name="rlj4" deg="-70"/>
      <joint name="rlj5" deg="40"/>
    </frame>
    <frame duration_s="0.4">
      <joint name="rlj3" deg="23"/>
      <joint name="llj3" deg="23"/>
      <joint name="rlj4" deg="-46"/>
      <joint name="llj4" deg="-46"/>
      <joint name="rlj5" deg="23"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="rlj2" deg="-10"/>
      <joint name="llj2" deg="-10"/>
      <joint name="rlj6" deg="10"/>
      <joint name="llj6" deg="10"/>
    </frame>
    <frame duration_s="0.4">
      <joint name="rlj3" deg="23"/>
      <joint name="llj3" deg="23"/>
      <joint name="rlj4" deg="-46"/>
      <joint name="llj4" deg="-46"/>
      <joint name="rlj5" deg="23"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
    </frame>
  </kick>
  <kick name="long" min_distance_m="5" max_distance_m="40" ball_forward_m="0.14" ball_side_m="0.05">
    <frame duration_s="0.5">
      <joint name="rlj3" deg="23"/>
      <joint name="llj3" deg="23"/>
      <joint name="rlj4" deg="-46"/>
      <joint name="llj4" deg="-46"/>
      <joint name="rlj5" deg="23"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="rlj2" deg="-10"/>
      <joint name="llj2" deg="-10"/>
      <joint name="rlj6" deg="10"/>
      <joint name="llj6" deg="10"/>
      <joint name="raj1" deg="-90"/>
      <joint name="laj1" deg="-90"/>
      <joint name="raj2" deg="-10"/>
      <joint name="laj2" deg="10"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="30"/>
      <joint name="laj4" deg="-30"/>
    </frame>
    <frame duration_s="0.3">
      <joint name="llj3" deg="23"/>
      <joint name="llj4" deg="-46"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj3" deg="30"/>
      <joint name="rlj4" deg="-90"/>
      <joint name="rlj5" deg="60"/>
    </frame>
    <frame duration_s="0.25">
      <joint name="llj3" deg="23"/>
      <joint name="llj4" deg="-46"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj3" deg="0"/>
      <joint name="rlj4" deg="-100"/>
      <joint name="rlj5" deg="70"/>
    </frame>
    <frame duration_s="0.15">
      <joint name="llj3" deg="23"/>
      <joint name="llj4" deg="-46"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj3" deg="60"/>
      <joint name="rlj4" deg="-15"/>
      <joint name="rlj5" deg="0"/>
    </frame>
    <frame duration_s="0.3">
      <joint name="llj3" deg="23"/>
      <joint name="llj4" deg="-46"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj3" deg="30"/>
      <joint name="rlj4" deg="-70"/>
      <joint name="rlj5" deg="40"/>
    </frame>
    <frame duration_s="0.4">
      <joint name="rlj3" deg="23"/>
      <joint name="llj3" deg="23"/>
      <joint name="rlj4" deg="-46"/>
      <joint name="llj4" deg="-46"/>
      <joint name="rlj5" deg="23"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="rlj2" deg="-10"/>
      <joint name="llj2" deg="-10"/>
      <joint name="rlj6" deg="10"/>
      <joint name="llj6" deg="10"/>
    </frame>
    <frame duration_s="0.4">
      <joint name="rlj3" deg="23"/>
      <joint name="llj3" deg="23"/>
      <joint name="rlj4" deg="-46"/>
      <joint name="llj4" deg="-46"/>
      <joint name="rlj5" deg="23"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
    </frame>
  </kick>
  <motion name="get_up_front">
    <frame duration_s="0.3">
      <joint name="rlj3" deg="0"/>
      <joint name="llj3" deg="0"/>
      <joint name="rlj4" deg="0"/>
      <joint name="llj4" deg="0"/>
      <joint name="rlj5" deg="0"/>
      <joint name="llj5" deg="0"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="0"/>
      <joint name="laj1" deg="0"/>
      <joint name="raj2" deg="0"/>
      <joint name="laj2" deg="0"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="0"/>
      <joint name="laj4" deg="0"/>
    </frame>
    <frame duration_s="0.5">
      <joint name="rlj3" deg="60"/>
      <joint name="llj3" deg="60"/>
      <joint name="rlj4" deg="-130"/>
      <joint name="llj4" deg="-130"/>
      <joint name="rlj5" deg="45"/>
      <joint name="llj5" deg="45"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-45"/>
      <joint name="laj1" deg="-45"/>
      <joint name="raj2" deg="0"/>
      <joint name="laj2" deg="0"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="0"/>
      <joint name="laj4" deg="0"/>
    </frame>
    <frame duration_s="0.5">
      <joint name="rlj3" deg="100"/>
      <joint name="llj3" deg="100"/>
      <joint name="rlj4" deg="-130"/>
      <joint name="llj4" deg="-130"/>
      <joint name="rlj5" deg="30"/>
      <joint name="llj5" deg="30"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-110"/>
      <joint name="laj1" deg="-110"/>
      <joint name="raj2" deg="0"/>
      <joint name="laj2" deg="0"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="0"/>
      <joint name="laj4" deg="0"/>
    </frame>
    <frame duration_s="0.3">
      <joint name="rlj3" deg="100"/>
      <joint name="llj3" deg="100"/>
      <joint name="rlj4" deg="-130"/>
      <joint name="llj4" deg="-130"/>
      <joint name="rlj5" deg="30"/>
      <joint name="llj5" deg="30"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-110"/>
      <joint name="laj1" deg="-110"/>
      <joint name="raj2" deg="0"/>
      <joint name="laj2" deg="0"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="0"/>
      <joint name="laj4" deg="0"/>
    </frame>
    <frame duration_s="0.7">
      <joint name="rlj3" deg="60"/>
      <joint name="llj3" deg="60"/>
      <joint name="rlj4" deg="-110"/>
      <joint name="llj4" deg="-110"/>
      <joint name="rlj5" deg="50"/>
      <joint name="llj5" deg="50"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-90"/>
      <joint name="laj1" deg="-90"/>
      <joint name="raj2" deg="-10"/>
      <joint name="laj2" deg="10"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="30"/>
      <joint name="laj4" deg="-30"/>
    </frame>
    <frame duration_s="0.6">
      <joint name="rlj3" deg="23"/>
      <joint name="llj3" deg="23"/>
      <joint name="rlj4" deg="-46"/>
      <joint name="llj4" deg="-46"/>
      <joint name="rlj5" deg="23"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-90"/>
      <joint name="laj1" deg="-90"/>
      <joint name="raj2" deg="-10"/>
      <joint name="laj2" deg="10"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="30"/>
      <joint name="laj4" deg="-30"/>
    </frame>
  </motion>
  <motion name="get_up_back">
    <frame duration_s="0.3">
      <joint name="rlj3" deg="0"/>
      <joint name="llj3" deg="0"/>
      <joint name="rlj4" deg="0"/>
      <joint name="llj4" deg="0"/>
      <joint name="rlj5" deg="0"/>
      <joint name="llj5" deg="0"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-120"/>
      <joint name="laj1" deg="-120"/>
      <joint name="raj2" deg="0"/>
      <joint name="laj2" deg="0"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="0"/>
      <joint name="laj4" deg="0"/>
    </frame>
    <frame duration_s="0.5">
      <joint name="rlj3" deg="100"/>
      <joint name="llj3" deg="100"/>
      <joint name="rlj4" deg="-130"/>
      <joint name="llj4" deg="-130"/>
      <joint name="rlj5" deg="45"/>
      <joint name="llj5" deg="45"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-120"/>
      <joint name="laj1" deg="-120"/>
      <joint name="raj2" deg="0"/>
      <joint name="laj2" deg="0"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="0"/>
      <joint name="laj4" deg="0"/>
    </frame>
    <frame duration_s="0.4">
      <joint name="rlj3" deg="100"/>
      <joint name="llj3" deg="100"/>
      <joint name="rlj4" deg="-130"/>
      <joint name="llj4" deg="-130"/>
      <joint name="rlj5" deg="45"/>
      <joint name="llj5" deg="45"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-60"/>
      <joint name="laj1" deg="-60"/>
      <joint name="raj2" deg="0"/>
      <joint name="laj2" deg="0"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="0"/>
      <joint name="laj4" deg="0"/>
    </frame>
    <frame duration_s="0.6">
      <joint name="rlj3" deg="60"/>
      <joint name="llj3" deg="60"/>
      <joint name="rlj4" deg="-110"/>
      <joint name="llj4" deg="-110"/>
      <joint name="rlj5" deg="50"/>
      <joint name="llj5" deg="50"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-90"/>
      <joint name="laj1" deg="-90"/>
      <joint name="raj2" deg="-10"/>
      <joint name="laj2" deg="10"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="30"/>
      <joint name="laj4" deg="-30"/>
    </frame>
    <frame duration_s="0.6">
      <joint name="rlj3" deg="23"/>
      <joint name="llj3" deg="23"/>
      <joint name="rlj4" deg="-46"/>
      <joint name="llj4" deg="-46"/>
      <joint name="rlj5" deg="23"/>
      <joint name="llj5" deg="23"/>
      <joint name="rlj2" deg="0"/>
      <joint name="llj2" deg="0"/>
      <joint name="rlj6" deg="0"/>
      <joint name="llj6" deg="0"/>
      <joint name="rlj1" deg="0"/>
      <joint name="llj1" deg="0"/>
      <joint name="raj1" deg="-90"/>
      <joint name="laj1" deg="-90"/>
      <joint name="raj2" deg="-10"/>
      <joint name="laj2" deg="10"/>
      <joint name="raj3" deg="0"/>
      <joint name="laj3" deg="0"/>
      <joint name="raj4" deg="30"/>
      <joint name="laj4" deg="-30"/>
    </frame>
  </motion>
</skills>
