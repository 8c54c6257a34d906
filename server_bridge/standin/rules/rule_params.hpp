#pragma once
// The soccer variables of naosoccersim.rb that the referee and the beam/init rules read
// (protocol.md 8, 9, 13.7), as one immutable value. Distances in metres, times in seconds.
namespace ssl::standin {

struct RuleParams {
  double field_length = 30.0;
  double field_width = 20.0;
  double goal_width = 2.1;
  double goal_height = 0.8;
  double penalty_length = 1.8;
  double penalty_width = 3.9;       // plus the goal width: the area is 6.0 wide
  double free_kick_distance = 2.0;  // FreeKickDistance: also the centre-circle radius
  double free_kick_move_dist = 2.5;
  double kick_repel_dist = 0.5;
  double goal_kick_dist = 1.0;
  double ball_radius = 0.042;
  double agent_radius = 0.4;

  double goal_pause_time = 3.0;     // RuleGoalPauseTime
  double kick_in_pause_time = 1.0;  // RuleKickInPauseTime
  double half_time = 300.0;         // RuleHalfTime
  double drop_ball_time = 15.0;     // RuleDropBallTime
  bool single_half_time = false;
  bool start_any_field_position = false;

  // Fallen robots (ProcessAgentState heights; *MaxTime in seconds) and illegal defence.
  double not_standing_height = 0.25;
  double on_ground_height = 0.15;
  double not_standing_max_time = 30;
  double ground_max_time = 15;
  double goalie_not_standing_max_time = 60;
  double goalie_ground_max_time = 30;
  double standing_reset_time = 0.5;
  int max_players_inside_own_area = 3;
  double foul_hold_time = 0.5;  // FoulHoldTime: a fouling robot is held in the air this long

  // Crowding (MinOppDistance, Min2PlDistance, Min3PlDistance): off since 2017, all 0.
  double min_opp_distance = 0;
  double min_2pl_distance = 0;
  double min_3pl_distance = 0;
  // Touching groups: more robots than this touching each other is a foul (MaxTouchGroupSize).
  int max_touch_group_size = 2;
  // Charging (UseCharging, Charging*; angles in degrees, ImmunityTime an integer number of
  // seconds as the server reads it into an int).
  bool use_charging = true;
  double charging_min_speed = 0.4;
  double charging_min_ball_speed_angle_deg = 30;
  double charging_min_delta_dist = 0.05;
  double charging_min_delta_angle_deg = 15;
  int charging_immunity_time = 1;
  double charging_collision_min_time = 0.2;
  double charging_max_ball_rules_dist = 1;
  double charging_min_coll_ball_dist = 0.1;
  double charging_min_collision_speed = 0.2;
  // The safe-reposition search's bound (MaxNumSafeRepositionAttempts); 0 turns it off.
  int max_safe_reposition_attempts = 100;

  // Pass mode (SoccerRuleAspect defaults; NEWS 0.7.2).
  double pass_mode_max_ball_speed = 0.05;
  double pass_mode_max_ball_dist = 0.5;
  double pass_mode_min_opp_ball_dist = 1.0;
  double pass_mode_duration = 4.0;
  double pass_mode_score_wait_time = 10.0;
  double pass_mode_retry_wait_time = 3.0;

  // Beam (BeamNoiseXY, BeamNoiseAngle in degrees).
  double beam_noise_xy = 0.05;
  double beam_noise_angle_deg = 10.0;

  double step_s = 0.02;  // one simulation cycle
};

}  // namespace ssl::standin
