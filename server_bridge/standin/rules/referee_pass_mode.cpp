// Pass mode (protocol.md 9, NEWS 0.7.2): a team near a still ball may ask for a few seconds
// free of opponents, at the price of not scoring until the ball has been passed on.
#include <algorithm>

#include "server_bridge/standin/rules/referee.hpp"

namespace ssl::standin {

// CanActivatePassMode: PlayOn only, not again within PassModeRetryWaitTime, no teammate touching
// the ball, the ball nearly still, the requester within 0.5 m and no opponent within 1 m.
bool Referee::can_activate_pass_mode(const Cycle& c, Agent a) const {
  if (play_mode_ != PlayMode::kPlayOn || a.side == Side::kUnknown) return false;
  if (time_s_ - pass_[team(a.side)].last_time_in_pass_mode < params_.pass_mode_retry_wait_time) return false;
  if (std::any_of(touching_.begin(), touching_.end(), [&](const Agent& t) { return t.side == a.side; })) return false;
  if (c.ball_velocity.norm() > params_.pass_mode_max_ball_speed) return false;
  const RobotView* requester = nullptr;
  for (const RobotView& r : c.robots) {
    if (r.side == a.side && r.unum == a.unum) requester = &r;
  }
  if (!requester) return false;
  auto ball_dist = [&](const RobotView& r) { return (r.torso_m.head<2>() - c.ball.head<2>()).norm(); };
  if (ball_dist(*requester) > params_.pass_mode_max_ball_dist) return false;
  for (const RobotView& r : c.robots) {
    if (r.side == opponent(a.side) && ball_dist(r) < params_.pass_mode_min_opp_ball_dist) return false;
  }
  return true;
}

// UpdatePassMode: lasts PassModeDuration or until the first touch; meanwhile the opponents are
// kept PassModeMinOppBallDist (+0.1) from the ball and the normal PlayOn rules apply.
void Referee::update_pass_mode(Cycle& c, Side side) {
  paused_ = false;
  PassState& p = pass_[team(side)];
  p.last_time_in_pass_mode = time_s_;
  p.touched_unum = -1;
  p.multiple_touched = false;
  p.ball_left_circle = false;
  p.cleared_to_score = false;
  pass_[team(opponent(side))].last_time_in_pass_mode = -1000;
  if (mode_time_s() >= params_.pass_mode_duration) {
    set_play_mode(PlayMode::kPlayOn);
  } else if (last_touch_ && last_touch_->time_s >= last_mode_change_s_) {
    set_play_mode(PlayMode::kPlayOn);
  }
  update_play_on(c);
  if (play_mode_ == (side == Side::kLeft ? PlayMode::kPassLeft : PlayMode::kPassRight)) {
    p.ball_m = c.ball;
    repel_players(c, c.ball, params_.pass_mode_min_opp_ball_dist, opponent(side), 0.1);
  }
}

std::optional<double> Referee::pass_mode_score_wait_s(Side side) const {
  if (play_mode_ != PlayMode::kPlayOn || side == Side::kUnknown) return std::nullopt;
  const PassState& p = pass_[team(side)];
  const double since = time_s_ - p.last_time_in_pass_mode;
  if (!(since < params_.pass_mode_score_wait_time) || p.cleared_to_score) return std::nullopt;
  return params_.pass_mode_score_wait_time - since;
}

// After a pass mode the team may score once the ball has left the 1 m circle and two different
// teammates have touched it, or after PassModeScoreWaitTime (UpdatePassModeScoringCheckValues).
void Referee::update_pass_mode_scoring(const Cycle& c) {
  Side side = Side::kUnknown;
  for (const Side s : {Side::kLeft, Side::kRight}) {
    const PassState& p = pass_[team(s)];
    if (time_s_ - p.last_time_in_pass_mode < params_.pass_mode_score_wait_time && !p.cleared_to_score) {
      side = s;
      break;
    }
  }
  if (side == Side::kUnknown) return;
  PassState& p = pass_[team(side)];
  if (!p.ball_left_circle && (c.ball.head<2>() - p.ball_m.head<2>()).norm() >= params_.pass_mode_min_opp_ball_dist) {
    p.ball_left_circle = true;
  }
  for (const Agent& a : touching_) {
    if (a.side != side) continue;
    if (p.touched_unum > 0 && (p.touched_unum != a.unum || p.multiple_touched)) {
      p.multiple_touched = true;
      if (p.ball_left_circle) p.cleared_to_score = true;
      break;
    }
    p.touched_unum = a.unum;
  }
}

}  // namespace ssl::standin
