// Fallen robots and illegal defence (AutomaticSimpleReferee, ProcessAgentState, AnalyseFouls,
// ClearPlayersAutomatic; protocol.md 9 "Fouls and penalties"). Counters are in cycles, as in the
// server, and are reset while the game is paused.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "server_bridge/standin/rules/referee.hpp"
#include "server_bridge/standin/rules/reposition.hpp"

namespace ssl::standin {

bool Referee::enforceable(Side side, int unum) const {
  // MaxFoulTime is 0, so a detected foul is enforced in the same cycle.
  const PlayerFouls& f = fouls_[team(side)][static_cast<std::size_t>(unum)];
  return f.last != Foul::kNone && f.foul_time > 0;
}

void Referee::reset_player_fouls(PlayerFouls& f) const {
  f = PlayerFouls{};
  // "Considers player has been standing for some time" (ResetFoulCounterPlayer).
  f.standing = static_cast<int>(std::lround(5.0 / params_.step_s));
}

void Referee::reset_fouls() {
  for (auto& t : fouls_) {
    for (PlayerFouls& f : t) reset_player_fouls(f);
  }
}

void Referee::automatic_referee(Cycle& c) {
  if (paused_) {
    reset_fouls();
    return;
  }
  const double steps = 1.0 / params_.step_s;
  for (const Side side : {Side::kLeft, Side::kRight}) {
    // CalculateDistanceArrays / ProcessAgentState: who is in the own penalty area, and for how
    // long each robot has not stood (torso below 0.25 m) or lain (below 0.15 m).
    inside_own_area_[team(side)] = 0;
    for (const RobotView& r : c.robots) {
      if (r.side != side || r.unum < 1 || r.unum > 11) continue;
      PlayerFouls& f = fouls(side, r.unum);
      f.prev_inside_own_area = f.inside_own_area;
      if (own_penalty_area(side).contains(r.torso_m.head<2>()) && !enforceable(side, r.unum)) {
        ++inside_own_area_[team(side)];
        f.inside_own_area = 1;
      } else {
        f.inside_own_area = 0;
      }
      const bool in_field = std::abs(r.torso_m.y()) < params_.field_width / 2 + 0.1;
      if (r.torso_m.z() < params_.not_standing_height && in_field) {
        ++f.not_standing;
        f.standing = 0;
      }
      if (r.torso_m.z() < params_.on_ground_height && in_field) ++f.ground;
      if (r.torso_m.z() >= params_.not_standing_height) {
        ++f.standing;
        f.ground = 0;
      }
      if (f.standing > params_.standing_reset_time * steps) f.not_standing = 0;
    }
  }
  for (const Side side : {Side::kLeft, Side::kRight}) analyse_fouls(c, side);
  const bool left_first = std::uniform_int_distribution<int>(0, 1)(rng_) == 0;
  clear_players_automatic(c, left_first ? Side::kLeft : Side::kRight);
  clear_players_automatic(c, left_first ? Side::kRight : Side::kLeft);
}

void Referee::analyse_fouls(Cycle& c, Side side) {
  const double steps = 1.0 / params_.step_s;
  const Eigen::Vector2d own_goal(side == Side::kLeft ? -params_.field_length / 2 : params_.field_length / 2, 0);
  // Rank of the distance to the own goal among the players already inside the area (the goalie
  // counts as 0, newcomers and players outside as far away), for the case of the goalie
  // entering a full area.
  std::array<double, 12> goal_dist;
  goal_dist.fill(1000.0);
  for (const RobotView& r : c.robots) {
    if (r.side != side || r.unum < 1 || r.unum > 11) continue;
    const PlayerFouls& f = fouls(side, r.unum);
    if (f.inside_own_area == 1 && f.prev_inside_own_area == 1) goal_dist[static_cast<std::size_t>(r.unum)] = (r.torso_m.head<2>() - own_goal).norm();
    if (f.inside_own_area == 1 && r.unum == 1) goal_dist[1] = 0.0;
  }
  auto goal_rank = [&](int unum) {
    int rank = 1;
    for (int other = 1; other <= 11; ++other) {
      if (other == unum || enforceable(side, other)) continue;
      const double d = goal_dist[static_cast<std::size_t>(other)];
      const double mine = goal_dist[static_cast<std::size_t>(unum)];
      if (other < unum ? d < mine : d <= mine) ++rank;
    }
    return rank;
  };

  std::vector<int> unums(11);
  std::iota(unums.begin(), unums.end(), 1);
  std::shuffle(unums.begin(), unums.end(), rng_);
  const int max_inside = params_.max_players_inside_own_area;
  for (const int unum : unums) {
    auto robot = std::find_if(c.robots.begin(), c.robots.end(), [&](const RobotView& r) { return r.side == side && r.unum == unum; });
    if (robot == c.robots.end() || enforceable(side, unum)) continue;
    PlayerFouls& f = fouls(side, unum);
    const PlayerFouls& goalie = fouls(side, 1);
    const bool goalie_just_entered = goalie.prev_inside_own_area == 0 && goalie.inside_own_area == 1;
    const bool too_many = inside_own_area_[team(side)] > max_inside && unum != 1 && f.inside_own_area == 1 &&
                          (f.prev_inside_own_area == 0 || (goalie_just_entered && goal_rank(unum) == max_inside + 1));
    const bool goalie_role = unum == 1;
    const double ground_max = goalie_role ? params_.goalie_ground_max_time : params_.ground_max_time;
    const double not_standing_max = goalie_role ? params_.goalie_not_standing_max_time : params_.not_standing_max_time;
    if (too_many) {
      // Illegal defence: the last to enter is put just outside the area, at the nearer edge
      // (PenalizeIllegelDefenseFoul; repositioned, not beamed, since 0.7.3).
      ++f.foul_time;
      f.last = Foul::kIllegalDefence;
      --inside_own_area_[team(side)];
      const Eigen::AlignedBox2d& area = own_penalty_area(side);
      const double pad = params_.agent_radius;
      Eigen::Vector3d p = robot->torso_m;
      const double x_target = std::abs(area.min().x() - p.x()) < std::abs(area.max().x() - p.x()) ? area.min().x() - pad
                                                                                                  : area.max().x() + pad;
      const double y_target = std::abs(area.min().y() - p.y()) < std::abs(area.max().y() - p.y()) ? area.min().y() - pad
                                                                                                  : area.max().y() + pad;
      if (std::abs(y_target - p.y()) < std::abs(x_target - p.x())) {
        p.y() = y_target;
      } else {
        p.x() = x_target;
      }
      if (std::abs(p.x()) > params_.field_length / 2 && std::abs(p.y()) < params_.goal_width / 2 + params_.agent_radius) {
        p.y() = (params_.goal_width / 2 + params_.agent_radius + 0.001) * (p.y() < 0 ? -1 : 1);  // not into the goal
      }
      move_robot(c, *robot, p);
    } else if (f.ground > ground_max * steps || f.not_standing > not_standing_max * steps) {
      ++f.foul_time;
      f.last = Foul::kIncapable;
    } else {
      f.foul_time = 0;
      f.last = Foul::kNone;
    }
  }
}

// An illegal defender has been moved already and is forgiven. An incapable (fallen) robot is
// held in the air for FoulHoldTime, then put beside the field on the side away from the ball.
void Referee::clear_players_automatic(Cycle& c, Side side) {
  std::vector<RobotView*> team;
  for (RobotView& r : c.robots) {
    if (r.side == side && r.unum >= 1 && r.unum <= 11) team.push_back(&r);
  }
  std::shuffle(team.begin(), team.end(), rng_);
  for (RobotView* r : team) {
    if (!enforceable(side, r->unum)) continue;
    PlayerFouls& f = fouls(side, r->unum);
    if (f.last == Foul::kIllegalDefence) {
      reset_player_fouls(f);
      continue;
    }
    if (f.foul_time <= params_.foul_hold_time / params_.step_s) {
      ++f.foul_time;
      Eigen::Vector3d p = r->torso_m;
      p.z() = 1.0 + f.foul_time * 0.01;
      move_robot(c, *r, p);
      continue;
    }
    move_robot(c, *r, reposition_outside_position(side, r->unum, c.ball.y(), params_));
    reset_player_fouls(f);
  }
}

}  // namespace ssl::standin
