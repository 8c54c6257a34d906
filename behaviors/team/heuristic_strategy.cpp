#include "behaviors/team/heuristic_strategy.hpp"

#include <algorithm>
#include <cmath>

#include "agent/world/game_state_tracker.hpp"

namespace ssl::behaviors {

using agent::BehaviourId;
using agent::Decision;
using agent::TeamPlayMode;

namespace {

const Eigen::Vector2d kOpponentGoal(15.0, 0.0);
const Eigen::Vector2d kOwnGoal(-15.0, 0.0);
// An opponent whose torso is this close to the ball is at it, and one this much nearer than
// us got there first. Two robots aligning a kick on either side of the ball nudge it with
// their steps and neither ever stands still aligned: such a contest held the ball for most
// of a 3 v 3 game (bench_game).
constexpr double kOpponentAtBall_m = 0.5, kFirstBy_m = 0.3;
constexpr double kOpponentMaxAge_s = 1.0;
constexpr double kBlockDistance_m = 1.2;

// A teammate with an opponent this close is marked: no pass to it if another is free.
bool marked(const agent::WorldState& w, const Eigen::Vector2d& teammate) {
  for (const auto& o : w.opponents)
    if (o.known() && (o.position - teammate).norm() < 1.0) return true;
  return false;
}

double face(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

bool ours_to_play(TeamPlayMode m) {
  switch (m) {
    case TeamPlayMode::kOurKickOff: case TeamPlayMode::kOurKickIn: case TeamPlayMode::kOurCornerKick:
    case TeamPlayMode::kOurGoalKick: case TeamPlayMode::kOurFreeKick: case TeamPlayMode::kOurDirectFreeKick:
    case TeamPlayMode::kTheirOffside: case TeamPlayMode::kOurPass: case TeamPlayMode::kPlayOn:
      return true;
    default:
      return false;
  }
}

bool theirs_to_play(TeamPlayMode m) {
  switch (m) {
    case TeamPlayMode::kTheirKickOff: case TeamPlayMode::kTheirKickIn: case TeamPlayMode::kTheirCornerKick:
    case TeamPlayMode::kTheirGoalKick: case TeamPlayMode::kTheirFreeKick: case TeamPlayMode::kTheirDirectFreeKick:
    case TeamPlayMode::kOurOffside: case TeamPlayMode::kTheirPass:
      return true;
    default:
      return false;
  }
}

}  // namespace

double HeuristicStrategy::ball_cost(const Eigen::Vector2d& position, const Eigen::Vector2d& ball,
                                    bool goal_side) {
  // Being goal-side of the ball (x smaller) means the kick toward the opponent needs no detour.
  const double detour = goal_side && position.x() > ball.x() ? 1.0 + (position.x() - ball.x()) : 0.0;
  return (ball - position).norm() + detour;
}

bool HeuristicStrategy::is_best_placed(const agent::WorldState& w) const {
  const Eigen::Vector2d ball = w.ball.position;
  const bool goal_side = !formation_->pass_only;
  const double mine = ball_cost(w.self.pose.position, ball, goal_side) +
                      (w.self.fall != agent::FallState::kUpright ? 3.0 : 0.0);
  for (int i = 0; i < agent::kTeamSize; ++i) {
    const int unum = i + 1;
    if (unum == w.game.unum) continue;
    const auto& t = w.teammates[static_cast<std::size_t>(i)];
    if (!t.known() || w.game.game_time_s - t.last_update_s > 3.0) continue;
    if (formation_->slot(unum).role == Role::kGoalie) continue;  // the goalie only clears
    const double theirs = ball_cost(t.position, ball, goal_side) + (t.fallen ? 3.0 : 0.0);
    if (theirs < mine - 0.2 || (std::abs(theirs - mine) <= 0.2 && unum < w.game.unum)) return false;
  }
  return true;
}

Eigen::Vector2d HeuristicStrategy::kick_target(const agent::WorldState& w) const {
  const Eigen::Vector2d ball = w.ball.position;
  if (formation_->pass_only) return pass_target(w);
  if ((kOpponentGoal - ball).norm() < formation_->shoot_distance_m) return kOpponentGoal;
  // A pass to the teammate furthest up the field that is ahead of the ball and free of
  // nearby opponents; else up the field toward the goal.
  Eigen::Vector2d best = kOpponentGoal;
  double best_x = ball.x() + 2.0;
  for (int i = 0; i < agent::kTeamSize; ++i) {
    const auto& t = w.teammates[static_cast<std::size_t>(i)];
    if (i + 1 == w.game.unum || !t.known() || t.fallen) continue;
    if (t.position.x() <= best_x || (t.position - ball).norm() > formation_->pass_distance_m) continue;
    if (marked(w, t.position)) continue;
    best_x = t.position.x();
    best = t.position + Eigen::Vector2d(1.0, 0.0);  // lead the receiver
  }
  return best;
}

Eigen::Vector2d HeuristicStrategy::pass_target(const agent::WorldState& w) const {
  if (auto t = nearest_free_teammate(w)) return *t;
  // No teammate seen or heard (just after a beam, or the head turned away): a drill's teammates
  // hold their spots, so the nearest spot is where one will be. A shot would end the drill.
  std::optional<Eigen::Vector2d> best;
  double best_d = 0;
  for (int unum = 1; unum <= agent::kTeamSize; ++unum) {
    if (unum == w.game.unum || !formation_->slot(unum).defined) continue;
    const Eigen::Vector2d spot = formation_->position(unum, w.ball.position);
    const double d = (spot - w.ball.position).norm();
    if (!best || d < best_d) best = spot, best_d = d;
  }
  return best.value_or(kOpponentGoal);
}

std::optional<Eigen::Vector2d> HeuristicStrategy::nearest_free_teammate(const agent::WorldState& w) const {
  // Free of opponents if one is, else the nearest at all: in a drill a marked pass still beats
  // none. The kick aims at the receiver itself; it has no run to lead.
  std::optional<Eigen::Vector2d> best, best_free;
  double best_d = 0, best_free_d = 0;
  for (int i = 0; i < agent::kTeamSize; ++i) {
    const auto& t = w.teammates[static_cast<std::size_t>(i)];
    if (i + 1 == w.game.unum || !t.known() || t.fallen) continue;
    const double d = (t.position - w.ball.position).norm();
    if (!best || d < best_d) best = t.position, best_d = d;
    if (!marked(w, t.position) && (!best_free || d < best_free_d)) best_free = t.position, best_free_d = d;
  }
  return best_free ? best_free : best;
}

bool HeuristicStrategy::opponent_has_ball(const agent::WorldState& w) const {
  const Eigen::Vector2d ball = w.ball.position;
  const double mine = (w.self.pose.position - ball).norm();
  for (const auto& o : w.opponents) {
    if (!o.known() || o.fallen || w.game.game_time_s - o.last_update_s > kOpponentMaxAge_s) continue;
    const double theirs = (o.position - ball).norm();
    if (theirs < kOpponentAtBall_m && theirs + kFirstBy_m < mine) return true;
  }
  return false;
}

Decision HeuristicStrategy::block(const agent::WorldState& w) const {
  const Eigen::Vector2d ball = w.ball.position;
  const Eigen::Vector2d d = kOwnGoal - ball;
  const Eigen::Vector2d p =
      ball + (d.norm() > 1e-3 ? Eigen::Vector2d(d / d.norm()) : Eigen::Vector2d(-1, 0)) * kBlockDistance_m;
  return Decision::walk_to({p, face(p, ball)});
}

Decision HeuristicStrategy::hold_formation(const agent::WorldState& w, bool keep_away) const {
  const Eigen::Vector2d ball = w.ball.position;
  Eigen::Vector2d p = formation_->position(w.game.unum, ball);
  if (keep_away) {
    const Eigen::Vector2d d = p - ball;
    const double r = formation_->set_play_distance_m + 0.3;
    if (d.norm() < r) p = ball + (d.norm() > 1e-3 ? Eigen::Vector2d(d / d.norm()) : Eigen::Vector2d(-1, 0)) * r;
  }
  return Decision::walk_to({p, face(p, ball)});
}

Decision HeuristicStrategy::goalie(const agent::WorldState& w) const {
  const Eigen::Vector2d ball = w.ball.position;
  const auto m = w.game.team_play_mode;
  if ((ball - kOwnGoal).norm() < formation_->goalie_kick_distance_m + 1.5 && ours_to_play(m) &&
      (ball - w.self.pose.position).norm() < formation_->goalie_kick_distance_m) {
    Decision clear = Decision::kick_to({0.0, ball.y() > 0 ? 6.0 : -6.0}, 1.0);
    clear.fresh = true;  // a second clearance is a second kick, as for the field players
    return clear;
  }
  // On the line from the goal centre to the ball, 1 m out, facing the ball.
  const Eigen::Vector2d d = ball - kOwnGoal;
  const Eigen::Vector2d p = kOwnGoal + (d.norm() > 1e-3 ? Eigen::Vector2d(d / d.norm()) : Eigen::Vector2d(1, 0)) * 1.0;
  return Decision::walk_to({p, face(p, ball)});
}

Decision HeuristicStrategy::decide(const agent::WorldState& w) const {
  const auto m = w.game.team_play_mode;
  const int unum = w.game.unum;
  if (unum == 0 || m == TeamPlayMode::kGameOver || m == TeamPlayMode::kUnknown) return Decision::stand();
  if (m == TeamPlayMode::kBeforeKickOff || m == TeamPlayMode::kOurGoal || m == TeamPlayMode::kTheirGoal) {
    const auto& s = formation_->slot(unum);
    return Decision{BehaviourId::kBeam, {s.kickoff, 0.0}, 0, {}};
  }
  const bool is_goalie = formation_->slot(unum).role == Role::kGoalie;
  if (!w.ball.known) return Decision{BehaviourId::kTurnTo, {w.self.pose.position, w.self.pose.heading_rad + 1.0}, 0, {}};
  if (is_goalie) return goalie(w);
  if (theirs_to_play(m)) return hold_formation(w, true);
  if (m == TeamPlayMode::kOurKickOff && unum != 10 && !is_best_placed(w)) return hold_formation(w, false);
  if (ours_to_play(m) && is_best_placed(w)) {
    if (m == TeamPlayMode::kPlayOn && opponent_has_ball(w)) return block(w);
    const Eigen::Vector2d target = kick_target(w);
    Decision d = Decision::kick_to(target, std::min(1.0, (target - w.ball.position).norm() / 15.0));
    // Decided anew this cycle, as every heuristic decision is: still the one to play the ball
    // after a kick has finished, the player kicks again rather than stand in the finished one.
    d.fresh = true;
    return d;
  }
  return hold_formation(w, false);
}

}  // namespace ssl::behaviors
