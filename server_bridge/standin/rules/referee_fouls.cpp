// Fallen robots, illegal defence and crowding, and the order of the whole foul pass
// (AutomaticSimpleReferee, CalculateDistanceArrays, ProcessAgentState, AnalyseFouls,
// ClearPlayersAutomatic; protocol.md 9 "Fouls and penalties"). Counters are in cycles, as in the
// server, and are reset while the game is paused.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "server_bridge/standin/rules/referee.hpp"
#include "server_bridge/standin/rules/reposition.hpp"

namespace ssl::standin {

bool Referee::enforceable(Side side, int unum) const {
  // MaxFoulTime is 0, so a detected foul is enforced in the same cycle; charging, touching and
  // self-collision fouls are enforced whatever the count (HaveEnforceableFoul).
  const PlayerFouls& f = fouls_[team(side)][static_cast<std::size_t>(unum)];
  return f.last != FoulType::kNone && (f.foul_time > 0 || f.last == FoulType::kCharging ||
                                       f.last == FoulType::kTouching || f.last == FoulType::kSelfCollision);
}

void Referee::reset_player_fouls(PlayerFouls& f) const {
  f = PlayerFouls{};
  // "Considers player has been standing for some time" (ResetFoulCounterPlayer).
  f.standing = static_cast<int>(std::lround(5.0 / params_.step_s));
  // Both truncated to whole cycles; the collision time is a float in the server, 0.2f / 0.02
  // is a hair above 10.
  f.time_since_ball_touch = static_cast<int>(params_.charging_immunity_time / params_.step_s);
  f.charging_time = static_cast<int>(static_cast<double>(static_cast<float>(params_.charging_collision_min_time)) / params_.step_s);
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
    // CalculateDistanceArrays / ProcessAgentState: the distances to the ball, who is in the own
    // penalty area, and for how long each robot has not stood (torso below 0.25 m) or lain
    // (below 0.15 m).
    const std::size_t t = team(side);
    inside_own_area_[t] = 0;
    repos_inside_own_area_[t] = 0;
    ball_dist_[t].fill(1000.0);
    closest_ball_dist_[t] = 1000.0;
    for (const RobotView& r : c.robots) {
      if (r.side != side || r.unum < 1 || r.unum > 11) continue;
      PlayerFouls& f = fouls(side, r.unum);
      const double d = (r.torso_m.head<2>() - c.ball.head<2>()).norm();
      ball_dist_[t][static_cast<std::size_t>(r.unum)] = d;
      closest_ball_dist_[t] = std::min(closest_ball_dist_[t], d);
      f.prev_inside_own_area = f.inside_own_area;
      if (own_penalty_area(side).contains(r.torso_m.head<2>()) && !enforceable(side, r.unum)) {
        ++inside_own_area_[t];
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
      ++f.time_since_ball_touch;
      ++f.charging_time;
      ++motion(side, r.unum).time_since_moved;
    }
    rank_ball_distances(side);
  }
  // UpdateTimesSinceLastBallTouch: touching the ball gives immunity from charging.
  for (const RobotView& r : c.robots) {
    if (r.touches_ball && r.unum >= 1 && r.unum <= 11) fouls(r.side, r.unum).time_since_ball_touch = 0;
  }
  analyse_charging_fouls(c);
  for (const Side side : {Side::kLeft, Side::kRight}) analyse_fouls(c, side);
  const bool left_first_touch = std::uniform_int_distribution<int>(0, 1)(rng_) == 0;
  analyse_touch_groups(c, left_first_touch ? Side::kLeft : Side::kRight);
  analyse_touch_groups(c, left_first_touch ? Side::kRight : Side::kLeft);
  const bool left_first = std::uniform_int_distribution<int>(0, 1)(rng_) == 0;
  clear_players_automatic(c, left_first ? Side::kLeft : Side::kRight);
  clear_players_automatic(c, left_first ? Side::kRight : Side::kLeft);
  reset_touch_groups(c);
}

// SimpleOrder on the distances to the ball: rank 1 is the nearest; players with an enforceable
// foul are not ranked (-1) and do not count; absent players stand at 1000 m.
void Referee::rank_ball_distances(Side side) {
  const std::size_t t = team(side);
  ball_rank_[t].fill(1);
  for (int a = 1; a <= 11; ++a) {
    const auto ia = static_cast<std::size_t>(a);
    if (enforceable(side, a)) {
      ball_rank_[t][ia] = -1;
      continue;
    }
    for (int b = a + 1; b <= 11; ++b) {
      if (enforceable(side, b)) continue;
      const auto ib = static_cast<std::size_t>(b);
      ++ball_rank_[t][ball_dist_[t][ia] >= ball_dist_[t][ib] ? ia : ib];
    }
  }
}

// The last three torso velocities of every robot, sampled after the play-mode rules of the cycle
// moved (and so stopped) some of them; the charging rule averages them.
void Referee::record_velocities(const Cycle& c) {
  for (const RobotView& r : c.robots) {
    if (r.unum < 1 || r.unum > 11) continue;
    auto& v = motion(r.side, r.unum).velocities;
    v[2] = v[1];
    v[1] = v[0];
    v[0] = r.velocity_m_s;
  }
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
    const PlayMode m = play_mode_;
    const bool check_crowding = !((m == PlayMode::kKickOffLeft && side == Side::kLeft) ||
                                  (m == PlayMode::kKickOffRight && side == Side::kRight));
    const std::size_t t = team(side);
    const auto u = static_cast<std::size_t>(unum);
    const bool opp_near = closest_ball_dist_[team(opponent(side))] < params_.min_opp_distance;
    const bool crowding =
        check_crowding && unum != 1 && opp_near &&
        ((ball_dist_[t][u] <= params_.min_3pl_distance + 0.01 && ball_rank_[t][u] == 3) ||
         (ball_dist_[t][u] <= params_.min_2pl_distance + 0.01 && ball_rank_[t][u] == 2));
    const bool goalie_role = unum == 1;
    const double ground_max = goalie_role ? params_.goalie_ground_max_time : params_.ground_max_time;
    const double not_standing_max = goalie_role ? params_.goalie_not_standing_max_time : params_.not_standing_max_time;
    if (crowding) {
      // The second or third nearest to the ball, too near it, while an opponent is near too.
      ++f.foul_time;
      f.last = FoulType::kCrowding;
    } else if (too_many) {
      // Illegal defence: the last to enter is put just outside the area, at the nearer edge
      // (PenalizeIllegelDefenseFoul; repositioned, not beamed, since 0.7.3).
      ++f.foul_time;
      f.last = FoulType::kIllegalDefence;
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
      f.last = FoulType::kIncapable;
    } else {
      f.foul_time = 0;
      f.last = FoulType::kNone;
    }
  }
}

// Every enforceable foul is recorded, in every cycle it stays enforceable (a held robot's foul
// once per cycle of the hold). An illegal defender or a touching offender has been moved
// already and is forgiven. Any other offender (fallen, charging, crowding) is held in the air
// for FoulHoldTime, then put beside the field on the side away from the ball.
void Referee::clear_players_automatic(Cycle& c, Side side) {
  std::vector<RobotView*> team;
  for (RobotView& r : c.robots) {
    if (r.side == side && r.unum >= 1 && r.unum <= 11) team.push_back(&r);
  }
  std::shuffle(team.begin(), team.end(), rng_);
  for (RobotView* r : team) {
    if (!enforceable(side, r->unum)) continue;
    PlayerFouls& f = fouls(side, r->unum);
    c.actions.fouls.push_back({f.last, side, r->unum});
    if (f.last == FoulType::kIllegalDefence || f.last == FoulType::kTouching) {
      reset_player_fouls(f);
      continue;
    }
    if (f.foul_time <= params_.foul_hold_time / params_.step_s) {
      ++f.foul_time;
      Eigen::Vector3d p = r->torso_m;
      p.z() = 1.0 + f.foul_time * 0.01;
      move_robot(c, *r, p, false);
      continue;
    }
    Eigen::Vector3d p = reposition_outside_position(side, r->unum, c.ball.y(), params_);
    if (params_.foul_hold_time > 0) p.z() = params_.agent_radius;
    move_robot(c, *r, p);
    reset_player_fouls(f);
  }
}

}  // namespace ssl::standin
