#include "server_bridge/standin/rules/referee.hpp"

#include <cmath>
#include <type_traits>

namespace ssl::standin {

Referee::Referee(RuleParams params, std::uint64_t seed, RefereeMode mode)
    : params_(params), mode_(mode), rng_(seed) {
  const double hl = params_.field_length / 2;
  const double hw = params_.field_width / 2;
  // The halves are oversized towards the sides and ends so nobody sneaks up from behind; the
  // penalty areas are exact (SoccerRuleAspect::UpdateCachedInternal).
  left_half_ = Eigen::AlignedBox2d(Eigen::Vector2d(-hl - 10, -hw - 10), Eigen::Vector2d(0, hw + 10));
  right_half_ = Eigen::AlignedBox2d(Eigen::Vector2d(0, -hw - 10), Eigen::Vector2d(hl + 10, hw + 10));
  const double aw = (params_.penalty_width + params_.goal_width) / 2;
  left_area_ = Eigen::AlignedBox2d(Eigen::Vector2d(-hl, -aw), Eigen::Vector2d(-hl + params_.penalty_length, aw));
  right_area_ = Eigen::AlignedBox2d(Eigen::Vector2d(hl - params_.penalty_length, -aw), Eigen::Vector2d(hl, aw));
  reset_fouls();
}

double Referee::mode_time_s() const {
  switch (play_mode_) {
    case PlayMode::kBeforeKickOff: return lead_time_s_;
    case PlayMode::kGameOver: return fup_time_s_;
    default: return time_s_ - last_mode_change_s_;
  }
}

void Referee::set_play_mode(PlayMode m) {
  if (m == play_mode_) return;
  play_mode_ = m;
  last_mode_change_s_ = time_s_;
  lead_time_s_ = 0;
  fup_time_s_ = 0;
}

// GameStateAspect::KickOff: "None" tosses a coin, except that the first kick-off of a new half
// chosen this way goes to the team that did not get the previous coin-tossed one.
void Referee::kick_off(Side side) {
  if (side == Side::kUnknown) {
    side = std::uniform_int_distribution<int>(0, 1)(rng_) == 0 ? Side::kLeft : Side::kRight;
    if (half_ != last_kick_off_half_) {
      if (next_half_kick_off_ != Side::kUnknown) side = next_half_kick_off_;
      next_half_kick_off_ = opponent(side);  // ChangeSidesInSecondHalf is false
    }
  }
  set_play_mode(side == Side::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight);
  last_kick_off_half_ = half_;
}

Referee::Cycle Referee::begin(const RefereeView& view) const {
  Cycle c{view.ball_m, view.ball_velocity_m_s, view.robots, view.agent_count, view.ball_in_goal_box, {}, &view};
  return c;
}

// BallStateAspect: the last robot that touched the ball and when (game time), and the last ball
// position inside the field (|x| < 15 + r, |y| < 10 + r, with 1 mm slack).
void Referee::record_ball(const RefereeView& view) {
  touching_.clear();
  for (const RobotView& r : view.robots) {
    if (!r.touches_ball) continue;
    touching_.push_back({r.side, r.unum});
    last_touch_ = Touch{{r.side, r.unum}, time_s_};
  }
  ball_on_field_ = std::abs(view.ball_m.x()) < params_.field_length / 2 + params_.ball_radius + 0.001 &&
                   std::abs(view.ball_m.y()) < params_.field_width / 2 + params_.ball_radius + 0.001;
  if (ball_on_field_) last_valid_ball_ = view.ball_m;
}

RefereeActions Referee::step(const RefereeView& view) {
  // The robots' collision handlers ran during the physics step.
  record_contacts(view);
  Cycle c = begin(view);
  // The (pass) effector acts before the physics step, on the referee state of the last cycle.
  if (mode_ == RefereeMode::kOn) {
    for (const auto& request : view.pass_requests) {
      const Agent a{request.side, request.unum};
      if (can_activate_pass_mode(c, a)) {
        pass_[team(a.side)].ball_m = c.ball;
        set_play_mode(a.side == Side::kLeft ? PlayMode::kPassLeft : PlayMode::kPassRight);
      }
    }
  }
  // GameStateAspect runs before the ball state and the rules (naosoccersim.rb order).
  if (play_mode_ == PlayMode::kBeforeKickOff) {
    lead_time_s_ += params_.step_s;
  } else if (play_mode_ == PlayMode::kGameOver) {
    fup_time_s_ += params_.step_s;
  } else {
    time_s_ += params_.step_s;
  }
  record_ball(view);
  if (mode_ == RefereeMode::kOn) update(c);
  return std::move(c.actions);
}

RefereeActions Referee::apply(const TrainerCommand& command, const RefereeView& view) {
  Cycle c = begin(view);
  std::visit(
      [&](const auto& cmd) {
        using T = std::decay_t<decltype(cmd)>;
        if constexpr (std::is_same_v<T, trainer::SetPlayMode>) {
          set_play_mode(cmd.mode);
        } else if constexpr (std::is_same_v<T, trainer::KickOff>) {
          kick_off(cmd.side);
        } else if constexpr (std::is_same_v<T, trainer::SetTime>) {
          if (cmd.time_s >= 0) time_s_ = cmd.time_s;
        } else if constexpr (std::is_same_v<T, trainer::SetScore>) {
          score_ = {cmd.left, cmd.right};
        } else {
          drop_ball(c, c.ball);
        }
      },
      command);
  return std::move(c.actions);
}

void Referee::update(Cycle& c) {
  check_time();
  update_kick_off_scoring(c);
  switch (play_mode_) {
    case PlayMode::kBeforeKickOff: update_before_kick_off(c); break;
    case PlayMode::kPlayOn: update_play_on(c); break;
    case PlayMode::kKickOffLeft: update_kick_off(c, Side::kLeft); break;
    case PlayMode::kKickOffRight: update_kick_off(c, Side::kRight); break;
    case PlayMode::kFreeKickLeft:
    case PlayMode::kDirectFreeKickLeft:
    case PlayMode::kKickInLeft:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kCornerKickLeft: update_set_piece(c, Side::kLeft, play_mode_); break;
    case PlayMode::kFreeKickRight:
    case PlayMode::kDirectFreeKickRight:
    case PlayMode::kKickInRight:
    case PlayMode::kGoalKickRight:
    case PlayMode::kCornerKickRight: update_set_piece(c, Side::kRight, play_mode_); break;
    case PlayMode::kPassLeft: update_pass_mode(c, Side::kLeft); break;
    case PlayMode::kPassRight: update_pass_mode(c, Side::kRight); break;
    case PlayMode::kGoalLeft:
      clear_players_before_kick_off(c, Side::kRight);
      update_goal(c);
      break;
    case PlayMode::kGoalRight:
      clear_players_before_kick_off(c, Side::kLeft);
      update_goal(c);
      break;
    case PlayMode::kGameOver: paused_ = false; break;  // AutomaticQuit is false
    // Offside is off in 0.7.3 (UpdateOffside is compiled out): the mode holds until changed.
    case PlayMode::kOffsideLeft:
    case PlayMode::kOffsideRight:
    case PlayMode::kUnknown: break;
  }
  record_velocities(c);
  automatic_referee(c);
}

// Halves of RuleHalfTime: back to BeforeKickOff after the first, GameOver after the second.
void Referee::check_time() {
  if (half_ == 1 && time_s_ >= params_.half_time) {
    if (params_.single_half_time) {
      set_play_mode(PlayMode::kGameOver);
    } else {
      set_play_mode(PlayMode::kBeforeKickOff);
      half_ = 2;
    }
  } else if (half_ == 2 && time_s_ >= 2 * params_.half_time) {
    set_play_mode(PlayMode::kGameOver);
  }
}

// After a kick-off taken with more than two agents, the kicking team may score only once an
// opponent has touched the ball, or one of its own has touched it outside the centre circle.
void Referee::update_kick_off_scoring(const Cycle& c) {
  if (allow_kick_off_team_to_score_ || !last_kick_off_taker_) return;
  const Side kicking = last_kick_off_taker_->side;
  bool by_kicking = false;
  bool by_other = false;
  for (const Agent& a : touching_) (a.side == kicking ? by_kicking : by_other) = true;
  const bool outside_circle = c.ball.head<2>().norm() > params_.free_kick_distance;
  allow_kick_off_team_to_score_ = by_other || (by_kicking && outside_circle);
}

void Referee::update_before_kick_off(Cycle& c) {
  if (c.agent_count == 0) return;
  // The ball is held at the centre every cycle, so trainer ball moves are undone.
  move_ball(c, Eigen::Vector3d(0, 0, params_.ball_radius));
  paused_ = true;
  if (!params_.start_any_field_position) {
    if (std::uniform_int_distribution<int>(0, 1)(rng_) == 0) {
      clear_players_box(c, right_half_, params_.free_kick_move_dist, Side::kLeft);
      clear_players_box(c, left_half_, params_.free_kick_move_dist, Side::kRight);
    } else {
      clear_players_box(c, left_half_, params_.free_kick_move_dist, Side::kRight);
      clear_players_box(c, right_half_, params_.free_kick_move_dist, Side::kLeft);
    }
  }
}

void Referee::update_kick_off(Cycle& c, Side side) {
  paused_ = false;
  reset_kick_checks();
  allow_kick_off_team_to_score_ = true;
  clear_players_before_kick_off(c, side);
  if (params_.drop_ball_time > 0 && mode_time_s() > params_.drop_ball_time) {
    drop_ball(c, c.ball);
    return;
  }
  // The first touch after the mode change starts play.
  if (!last_touch_ || !(last_touch_->time_s > last_mode_change_s_)) return;
  if (c.agent_count > 2) {
    set_kick_taken(*last_touch_, true);
    last_kick_off_taker_ = last_touch_->agent;
    allow_kick_off_team_to_score_ = false;
  }
  set_play_mode(PlayMode::kPlayOn);
}

// Kick-in, free kick, goal kick and corner: the same pattern in UpdateKickIn, UpdateFreeKick,
// UpdateGoalKick and UpdateCornerKick. Nothing happens in the first RuleKickInPauseTime; then
// the opponents are cleared, the ball is placed and the kicking team's players too close to it
// repelled once; after RuleDropBallTime without a touch the ball is dropped.
void Referee::update_set_piece(Cycle& c, Side side, PlayMode mode) {
  paused_ = false;
  if (mode_time_s() < params_.kick_in_pause_time) {
    repel_for_kick_ = true;
    return;
  }
  reset_kick_checks();
  const bool goal_kick = mode == PlayMode::kGoalKickLeft || mode == PlayMode::kGoalKickRight;
  const bool free_kick = mode == PlayMode::kFreeKickLeft || mode == PlayMode::kFreeKickRight ||
                         mode == PlayMode::kDirectFreeKickLeft || mode == PlayMode::kDirectFreeKickRight;
  if (free_kick) {
    // A free kick inside a penalty area is taken from the nearer front corner of the area.
    for (const auto* area : {&left_area_, &right_area_}) {
      if (!area->contains(free_kick_pos_.head<2>())) continue;
      free_kick_pos_.x() = area == &left_area_ ? area->max().x() : area->min().x();
      free_kick_pos_.y() = free_kick_pos_.y() < 0 ? area->min().y() : area->max().y();
      break;
    }
  }
  if (goal_kick) {
    clear_players_box(c, own_penalty_area(side), params_.free_kick_move_dist, opponent(side));
  } else {
    clear_players_circle(c, free_kick_pos_, params_.free_kick_distance, params_.free_kick_move_dist, opponent(side));
  }
  if (params_.drop_ball_time > 0 && mode_time_s() > params_.drop_ball_time) {
    drop_ball(c, free_kick_pos_);
    return;
  }
  // Goal kicks and corners wait for any touch at all before placing the ball.
  const bool corner = mode == PlayMode::kCornerKickLeft || mode == PlayMode::kCornerKickRight;
  if ((goal_kick || corner) && !last_touch_) return;
  const double earliest = last_mode_change_s_ + params_.kick_in_pause_time + 0.03;
  if (last_touch_ && last_touch_->time_s > earliest && !repel_for_kick_) {
    if (!goal_kick) {
      const bool indirect = mode == PlayMode::kKickInLeft || mode == PlayMode::kKickInRight ||
                            mode == PlayMode::kFreeKickLeft || mode == PlayMode::kFreeKickRight;
      set_kick_taken(*last_touch_, indirect);
      set_play_mode(PlayMode::kPlayOn);
      return;
    }
    // A goal kick ends only once the ball has left the penalty area (or the field).
    const Eigen::Vector2d b = c.ball.head<2>();
    const Eigen::AlignedBox2d& area = own_penalty_area(side);
    const bool out_front = side == Side::kLeft ? b.x() > area.max().x() : b.x() < area.min().x();
    if (!area.contains(b) && (!ball_on_field_ || out_front || b.y() < area.min().y() || b.y() > area.max().y())) {
      set_kick_taken(*last_touch_, false);
      set_play_mode(PlayMode::kPlayOn);
    }
    return;
  }
  repel_players_for_kick(c, side);
  move_ball(c, free_kick_pos_);
}

void Referee::update_goal(Cycle& c) {
  paused_ = true;
  if (mode_time_s() < params_.goal_pause_time) return;
  move_ball(c, Eigen::Vector3d(0, 0, params_.ball_radius));
  // The team that conceded kicks off: Goal_Left means the left team scored.
  kick_off(play_mode_ == PlayMode::kGoalLeft ? Side::kRight : Side::kLeft);
}

void Referee::update_play_on(Cycle& c) {
  paused_ = false;
  update_pass_mode_scoring(c);
  if (check_free_kick_taker_foul()) return;
  if (check_goal(c)) return;
  check_ball_left_field(c);
}

// A goal: the ball touched a goal's GoalBox (the physics reports it), or else is fully past the
// goal line (|x| >= 15 + r) having crossed it between the posts below the bar, judged from its
// path along its velocity (CheckGoal's analytic fallback). `goal` is the side whose goal it is.
bool Referee::check_goal(Cycle& c) {
  Side goal = c.ball_in_goal_box;
  if (goal == Side::kUnknown) {
    const double line_x = params_.field_length / 2 + params_.ball_radius;
    const double beyond = std::abs(c.ball.x()) - line_x;
    if (beyond < 0) return false;
    // Only a ball that was still in front of the line a moment ago (one second back along its
    // velocity) counts, so a ball rolling in from behind the goal does not.
    if (std::abs(c.ball.x() - c.ball_velocity.x()) > line_x) return false;
    // The server divides by the signed x of the unit velocity, so into the right goal the point
    // is found back along the path, on the line, but into the left goal as far again ahead of
    // the ball; a ball at rest (a zero velocity normalised) never counts.
    const double speed = c.ball_velocity.norm();
    if (!(speed > 0) || c.ball_velocity.x() == 0) return false;
    const Eigen::Vector3d direction = c.ball_velocity / speed;
    const Eigen::Vector3d cross = c.ball - direction * (beyond / direction.x());
    if (!(std::abs(cross.y()) < params_.goal_width / 2 && cross.z() < params_.goal_height)) return false;
    goal = c.ball.x() < 0 ? Side::kLeft : Side::kRight;
  }
  if (!allow_kick_off_team_to_score_ && last_kick_off_taker_ && last_kick_off_taker_->side != goal) {
    punish_indirect_kick_goal(c, *last_kick_off_taker_, goal);
    return true;
  }
  if (const auto kick = last_kick_from_free_kick()) {
    if ((indirect_kick_ || kick->agent.side == goal) && c.agent_count > 2) {
      punish_indirect_kick_goal(c, kick->agent, goal);
      return true;
    }
  }
  const Side scorer = opponent(goal);
  const PassState& p = pass_[team(scorer)];
  if (time_s_ - p.last_time_in_pass_mode < params_.pass_mode_score_wait_time && !p.cleared_to_score) {
    award_goal_kick(goal);
    return true;
  }
  ++score_[team(scorer)];
  set_play_mode(scorer == Side::kLeft ? PlayMode::kGoalLeft : PlayMode::kGoalRight);
  return true;
}

// Over a goal line: goal kick for the defenders if the attackers touched it last, else a corner;
// over a sideline: kick-in for the opponents of the last toucher (CheckBallLeftField).
bool Referee::check_ball_left_field(Cycle& c) {
  if (ball_on_field_) {
    free_kick_pos_ = last_valid_ball_;
    free_kick_pos_.z() = params_.ball_radius;
    return false;
  }
  if (!last_touch_) return true;
  const Side toucher = last_touch_->agent.side;
  const bool ball_left_half = c.ball.x() < 0;
  if (std::abs(c.ball.x()) >= params_.field_length / 2) {
    if (toucher == Side::kLeft && !ball_left_half) {
      award_goal_kick(Side::kRight);
    } else if (toucher == Side::kRight && ball_left_half) {
      award_goal_kick(Side::kLeft);
    } else if (toucher == Side::kLeft) {
      award_corner_kick(c, Side::kRight);
    } else {
      award_corner_kick(c, Side::kLeft);
    }
  } else if (std::abs(c.ball.y()) >= params_.field_width / 2) {
    award_kick_in(opponent(toucher));
  } else {
    move_ball(c, last_valid_ball_);
    return false;
  }
  return true;
}

void Referee::award_goal_kick(Side side) {
  const double x = params_.field_length / 2 - params_.goal_kick_dist;
  free_kick_pos_ = Eigen::Vector3d(side == Side::kLeft ? -x : x, 0, params_.ball_radius);
  repel_for_kick_ = true;
  set_play_mode(side == Side::kLeft ? PlayMode::kGoalKickLeft : PlayMode::kGoalKickRight);
}

// Corners are taken at |y| = (FieldWidth + GoalWidth)/4 - r, "a temp value for RoboCup 2012".
void Referee::award_corner_kick(Cycle& c, Side side) {
  const double y = (params_.field_width + params_.goal_width) / 4 - params_.ball_radius;
  const double x = params_.field_length / 2 - params_.ball_radius;
  free_kick_pos_ = Eigen::Vector3d(side == Side::kLeft ? x : -x, c.ball.y() > 0 ? y : -y, params_.ball_radius);
  repel_for_kick_ = true;
  set_play_mode(side == Side::kLeft ? PlayMode::kCornerKickLeft : PlayMode::kCornerKickRight);
}

void Referee::award_kick_in(Side side) {
  free_kick_pos_ = last_valid_ball_;
  const double y = params_.field_width / 2 - params_.ball_radius;
  free_kick_pos_.y() = free_kick_pos_.y() > 0 ? y : -y;
  free_kick_pos_.z() = params_.ball_radius;
  repel_for_kick_ = true;
  set_play_mode(side == Side::kLeft ? PlayMode::kKickInLeft : PlayMode::kKickInRight);
}

void Referee::award_free_kick(Side side, bool indirect) {
  repel_for_kick_ = true;
  if (side == Side::kLeft) {
    set_play_mode(indirect ? PlayMode::kFreeKickLeft : PlayMode::kDirectFreeKickLeft);
  } else {
    set_play_mode(indirect ? PlayMode::kFreeKickRight : PlayMode::kDirectFreeKickRight);
  }
}

// A goal that may not count: into the taker's own goal it is a corner for the other team,
// otherwise a goal kick for the team scored on (PunishIndirectKickGoal).
void Referee::punish_indirect_kick_goal(Cycle& c, Agent taker, Side scored_on_goal) {
  indirect_kick_ = false;
  if (taker.side == scored_on_goal) {
    award_corner_kick(c, opponent(taker.side));
  } else {
    award_goal_kick(scored_on_goal);
  }
}

void Referee::reset_kick_checks() {
  check_free_kick_taker_foul_ = false;
  indirect_kick_ = false;
  pass_[0].last_time_in_pass_mode = -1000;
  pass_[1].last_time_in_pass_mode = -1000;
}

void Referee::set_kick_taken(const Touch& t, bool indirect) {
  check_free_kick_taker_foul_ = true;
  last_free_kick_time_s_ = t.time_s;
  last_free_kick_taker_ = t.agent;
  indirect_kick_ = indirect;
}

// The last touch still belongs to the set-piece kick: the taker, within 0.1 s of taking it.
std::optional<Referee::Touch> Referee::last_kick_from_free_kick() const {
  if (!last_free_kick_taker_ || !last_touch_) return std::nullopt;
  if (last_touch_->time_s - last_free_kick_time_s_ < 0.1 && last_touch_->agent == *last_free_kick_taker_) {
    return last_touch_;
  }
  return std::nullopt;
}

// The taker of a set piece touching the ball again before anybody else gives the opponents an
// indirect free kick (CheckFreeKickTakerFoul).
bool Referee::check_free_kick_taker_foul() {
  if (!check_free_kick_taker_foul_ || !last_free_kick_taker_ || !last_touch_) return false;
  if (last_kick_from_free_kick()) return false;
  check_free_kick_taker_foul_ = false;
  indirect_kick_ = false;
  if (last_touch_->agent == *last_free_kick_taker_) {
    award_free_kick(opponent(last_free_kick_taker_->side), true);
    return true;
  }
  return false;
}

}  // namespace ssl::standin
