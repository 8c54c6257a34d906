// Fouls that come from robots touching each other (protocol.md 9 "Fouls and penalties"):
// the touching-group rule (AgentCollisionHandler's groups, SoccerRuleAspect::AnalyseTouchGroups,
// PenalizeTouchingFoul, ResetTouchGroups) and the charging rule (AnalyseChargingFouls), with
// the parameters of naosoccersim.rb (rule_params.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "server_bridge/standin/rules/referee.hpp"

namespace ssl::standin {
namespace {

// The angle a - b in (-180, 180] degrees, as a magnitude (gNormalizeRad, gRadToDeg, abs).
double abs_angle_deg(double a_rad, double b_rad) {
  double d = a_rad - b_rad;
  while (d > std::numbers::pi) d -= 2 * std::numbers::pi;
  while (d < -std::numbers::pi) d += 2 * std::numbers::pi;
  return std::abs(d * 180.0 / std::numbers::pi);
}

const RobotView* find_robot(const std::vector<RobotView>& robots, Side side, int unum) {
  for (const RobotView& r : robots) {
    if (r.side == side && r.unum == unum) return &r;
  }
  return nullptr;
}

}  // namespace

// What the robots' collision handlers do during the physics step, for each contact point and
// each handler: a left player remembers the mean point of its contacts with each opponent, and
// the two robots' touch groups are merged (into the older group, as the server merges into the
// lower address).
void Referee::record_contacts(const RefereeView& view) {
  // A robot that left is no longer in anybody's group.
  for (std::size_t t = 0; t < 2; ++t) {
    for (int unum = 1; unum <= 11; ++unum) {
      const Side side = t == 0 ? Side::kLeft : Side::kRight;
      if (find_robot(view.robots, side, unum)) continue;
      touch_[t][static_cast<std::size_t>(unum)] = TouchState{};
      if (side == Side::kLeft) opp_collisions_[static_cast<std::size_t>(unum)].clear();
      for (auto& g : touch_groups_) std::erase(g, Agent{side, unum});
    }
  }
  for (const RobotContact& k : view.robot_contacts) {
    const Agent a{k.side_a, k.unum_a};
    const Agent b{k.side_b, k.unum_b};
    const auto valid = [](const Agent& x) { return x.side != Side::kUnknown && x.unum >= 1 && x.unum <= 11; };
    if (!valid(a) || !valid(b) || a == b || k.handlers <= 0) continue;
    if (a.side != b.side) {
      const Agent& left = a.side == Side::kLeft ? a : b;
      const Agent& right = a.side == Side::kLeft ? b : a;
      auto& list = opp_collisions_[static_cast<std::size_t>(left.unum)];
      auto it = std::find_if(list.begin(), list.end(), [&](const OppCollision& o) { return o.unum == right.unum; });
      for (int h = 0; h < k.handlers; ++h) {
        if (it == list.end()) {
          list.push_back({right.unum, k.point_m, 1});
          it = list.end() - 1;
        } else {
          it->point_m = (it->point_m * it->count + k.point_m) / (it->count + 1);
          ++it->count;
        }
      }
    }
    for (const Agent& x : {a, b}) {
      TouchState& ts = touch(x.side, x.unum);
      if (ts.group < 0) {
        touch_groups_.emplace_back();
        ts.group = static_cast<int>(touch_groups_.size() - 1);
      }
    }
    const int ga = touch(a.side, a.unum).group;
    const int gb = touch(b.side, b.unum).group;
    if (ga == gb) continue;
    const int keep = std::min(ga, gb);
    auto& kept = touch_groups_[static_cast<std::size_t>(keep)];
    auto& dropped = touch_groups_[static_cast<std::size_t>(std::max(ga, gb))];
    for (const Agent& x : dropped) {
      if (std::find(kept.begin(), kept.end(), x) == kept.end()) kept.push_back(x);
    }
    dropped.clear();
    for (const Agent& x : kept) touch(x.side, x.unum).group = keep;
  }
}

// ResetTouchGroups, at the end of every foul pass while the game runs: each robot starts the
// next cycle alone in its group and remembers how big its group was. While the game is paused
// nothing is reset, so groups keep growing then.
void Referee::reset_touch_groups(const Cycle& c) {
  for (const RobotView& r : c.robots) {
    if (r.unum < 1 || r.unum > 11) continue;
    TouchState& ts = touch(r.side, r.unum);
    ts.old_size = static_cast<int>(group_size(ts.group));
  }
  touch_groups_.clear();
  for (const RobotView& r : c.robots) {
    if (r.unum < 1 || r.unum > 11) continue;
    touch_groups_.push_back({Agent{r.side, r.unum}});
    touch(r.side, r.unum).group = static_cast<int>(touch_groups_.size() - 1);
  }
  for (auto& list : opp_collisions_) list.clear();
}

// A player that has just joined a group (it was alone last cycle) making it bigger than
// MaxTouchGroupSize commits the foul if its team has at least half of the group, else the last
// opponent listed does; a goalie that joins hands the foul to a teammate, and goalies are never
// picked from the group. Players with a foul already do not count. Once a group is still too
// big after that, every player's group is examined again, newly joined or not.
void Referee::analyse_touch_groups(Cycle& c, Side side, bool only_newly_joined) {
  const int max_size = params_.max_touch_group_size;
  std::vector<const RobotView*> team;
  for (const RobotView& r : c.robots) {
    if (r.side == side && r.unum >= 1 && r.unum <= 11) team.push_back(&r);
  }
  std::shuffle(team.begin(), team.end(), rng_);
  const auto erase = [&](int group, const Agent& a) {
    if (group >= 0) std::erase(touch_groups_[static_cast<std::size_t>(group)], a);
  };
  for (const RobotView* r : team) {
    const Agent me{r->side, r->unum};
    const int group = touch(me.side, me.unum).group;
    if (enforceable(me.side, me.unum)) {
      if (group_size(group) > 1) erase(group, me);
      continue;
    }
    const int size = static_cast<int>(group_size(group));
    if (!((touch(me.side, me.unum).old_size == 1 || !only_newly_joined) && size > max_size)) continue;
    std::vector<Agent> members = touch_groups_[static_cast<std::size_t>(group)];
    std::shuffle(members.begin(), members.end(), rng_);
    int own = 0;
    int committed = 0;
    std::optional<Agent> last_opponent;
    std::optional<Agent> last_mate;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Agent& m : members) {
      if (enforceable(m.side, m.unum)) {
        ++committed;
        continue;
      }
      if (const RobotView* at = find_robot(c.view->robots, m.side, m.unum)) sum += at->torso_m;
      if (m.side == side) ++own;
      if (m.unum != 1 || max_size < 2) (m.side != side ? last_opponent : last_mate) = m;
    }
    if (size - committed <= max_size) continue;
    const Eigen::Vector3d centre = sum / (size - committed);
    std::optional<Agent> offender;
    if (own >= size - own) {
      offender = me.unum == 1 && max_size > 1 ? last_mate : std::optional(me);
    } else {
      offender = last_opponent;
    }
    if (!offender) continue;
    penalize_touching_foul(c, offender->side, offender->unum, centre);
    erase(group, *offender);
  }
  if (!only_newly_joined) return;
  for (const RobotView* r : team) {
    if (static_cast<int>(group_size(touch(r->side, r->unum).group)) > max_size) {
      analyse_touch_groups(c, side, false);
      break;
    }
  }
}

// The offender steps AgentRadius away from the group's centre, from where it stood at the start
// of the cycle (TouchingFoulBeamPenalty is false), through the safe-reposition search.
void Referee::penalize_touching_foul(Cycle& c, Side side, int unum, const Eigen::Vector3d& group_centre) {
  PlayerFouls& f = fouls(side, unum);
  ++f.foul_time;
  f.last = FoulType::kTouching;
  const RobotView* start = find_robot(c.view->robots, side, unum);
  auto robot = std::find_if(c.robots.begin(), c.robots.end(), [&](const RobotView& r) { return r.side == side && r.unum == unum; });
  if (!start || robot == c.robots.end()) return;
  Eigen::Vector3d p = start->torso_m;
  const Eigen::Vector2d away = p.head<2>() - group_centre.head<2>();
  // The server normalises without a guard; a robot exactly at the centre stays put here.
  if (away.norm() > 0) p.head<2>() += away.normalized() * params_.agent_radius;
  move_robot(c, *robot, p);
}

// A left player's contacts with each opponent, judged once per cycle on the robots' mean
// velocity over the last three cycles. Near the ball (ChargingMaxBallRulesDist), a robot
// charges when it moves fast enough and more towards the opponent than towards the ball; if
// neither does, the one further from the ball charges when their approach angles differ enough
// (or the other stands). Far from the ball both are suspects. Either way the charger must close
// in on the contact fast enough, the contact must not be at the ball, and both charging cancels
// out. Not called: goalies in their own (stretched) area, players recently moved by the
// referee, fallen or already fouling; players who touched the ball within ChargingImmunityTime
// are immune, and pass some immunity on to whom they charge; at most one call per
// ChargingCollisionMinTime of contact.
void Referee::analyse_charging_fouls(Cycle& c) {
  if (!params_.use_charging) return;
  struct Info {
    Side side = Side::kLeft;
    int unum = 1;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    Eigen::Vector3d vel = Eigen::Vector3d::Zero();
    double ball_dist = 0;
    double speed = 0;
    double angle_to_ball_deg = 0;
  };
  const auto info_of = [&](const RobotView& r) {
    Info i;
    i.side = r.side;
    i.unum = r.unum;
    i.pos = r.torso_m;
    for (const Eigen::Vector3d& v : motion(r.side, r.unum).velocities) i.vel += v;
    i.vel /= 3.0;
    i.ball_dist = (i.pos.head<2>() - c.ball.head<2>()).norm();
    i.speed = i.vel.head<2>().norm();
    i.angle_to_ball_deg = abs_angle_deg(std::atan2(i.vel.y(), i.vel.x()), std::atan2(c.ball.y() - i.pos.y(), c.ball.x() - i.pos.x()));
    return i;
  };
  const double steps = 1.0 / params_.step_s;
  const double immunity = params_.charging_immunity_time * steps;
  const double min_time = static_cast<double>(static_cast<float>(params_.charging_collision_min_time)) * steps;
  const double p_min_speed = params_.charging_min_speed;
  auto next = fouls_;  // the rule reads this cycle's counters and writes the next ones
  for (const RobotView& left : c.robots) {
    if (left.side != Side::kLeft || left.unum < 1 || left.unum > 11) continue;
    const auto& collisions = opp_collisions_[static_cast<std::size_t>(left.unum)];
    if (collisions.empty()) continue;
    const Info me = info_of(left);
    for (const OppCollision& k : collisions) {
      const RobotView* right = find_robot(c.robots, Side::kRight, k.unum);
      if (!right) continue;
      const std::array<Info, 2> a{me, info_of(*right)};
      bool skip = false;
      for (const Info& x : a) {
        skip = skip || fouls(x.side, x.unum).not_standing != 0 || motion(x.side, x.unum).time_since_moved < steps ||
               enforceable(x.side, x.unum);
      }
      if (skip) continue;
      std::array<bool, 2> goalie{false, false};
      for (std::size_t i = 0; i < 2; ++i) {
        if (a[i].unum != 1) continue;
        const Eigen::AlignedBox2d& area = own_penalty_area(a[i].side);
        const bool towards_goal = a[i].side == Side::kLeft ? a[i].pos.x() <= area.max().x() : a[i].pos.x() >= area.min().x();
        goalie[i] = towards_goal && a[i].pos.y() >= area.min().y() && a[i].pos.y() <= area.max().y();
      }
      std::array<double, 2> angle_to_opp{};
      for (std::size_t i = 0; i < 2; ++i) {
        const Eigen::Vector3d to = a[1 - i].pos - a[i].pos;
        angle_to_opp[i] = abs_angle_deg(std::atan2(a[i].vel.y(), a[i].vel.x()), std::atan2(to.y(), to.x()));
      }
      std::array<bool, 2> charging{true, true};
      if (a[0].ball_dist < params_.charging_max_ball_rules_dist || a[1].ball_dist < params_.charging_max_ball_rules_dist) {
        for (std::size_t i = 0; i < 2; ++i) {
          charging[i] = a[i].angle_to_ball_deg >= angle_to_opp[i] &&
                        a[i].angle_to_ball_deg >= params_.charging_min_ball_speed_angle_deg && a[i].speed >= p_min_speed;
        }
        if (!charging[0] && !charging[1]) {
          // Both heading for the ball.
          const double delta_dist = std::abs(a[0].ball_dist - a[1].ball_dist);
          const double delta_angle = std::abs(angle_to_opp[0] - angle_to_opp[1]);
          if (delta_dist > params_.charging_min_delta_dist) {
            charging[0] = a[0].ball_dist > a[1].ball_dist &&
                          (delta_angle > params_.charging_min_delta_angle_deg || a[1].speed < p_min_speed);
            charging[1] = a[1].ball_dist > a[0].ball_dist &&
                          (delta_angle > params_.charging_min_delta_angle_deg || a[0].speed < p_min_speed);
          }
        }
      }
      const Eigen::Vector3d& contact = k.point_m;
      for (std::size_t i = 0; i < 2; ++i) {
        // Towards the point halfway between the contact and the other robot.
        Eigen::Vector2d to = (contact.head<2>() + a[1 - i].pos.head<2>()) / 2 - a[i].pos.head<2>();
        if (to.norm() > 0) to.normalize();
        const double closing = a[i].vel.head<2>().dot(to);
        charging[i] = charging[i] && a[i].speed >= p_min_speed && closing >= params_.charging_min_collision_speed;
      }
      for (std::size_t i = 0; i < 2; ++i) {
        if (!charging[i]) continue;
        const PlayerFouls& mine = fouls(a[i].side, a[i].unum);
        PlayerFouls& theirs = next[team(a[1 - i].side)][static_cast<std::size_t>(a[1 - i].unum)];
        if (goalie[i]) {
          theirs.time_since_ball_touch = 0;
        } else if (mine.time_since_ball_touch < immunity) {
          theirs.time_since_ball_touch = std::min(theirs.time_since_ball_touch, mine.time_since_ball_touch);
        }
        theirs.charging_time = std::min(theirs.charging_time, mine.charging_time);
      }
      const double ball_to_contact = (contact.head<2>() - c.ball.head<2>()).norm();
      if ((charging[0] && charging[1]) || ball_to_contact < params_.charging_min_coll_ball_dist) charging = {false, false};
      for (std::size_t i = 0; i < 2; ++i) {
        const PlayerFouls& mine = fouls(a[i].side, a[i].unum);
        if (charging[i] && !goalie[i] && mine.charging_time >= min_time && mine.time_since_ball_touch >= immunity) {
          PlayerFouls& out = next[team(a[i].side)][static_cast<std::size_t>(a[i].unum)];
          out.foul_time = mine.foul_time + 1;
          out.last = FoulType::kCharging;
        }
      }
      if (!charging[0] && !charging[1]) {
        for (const Info& x : a) next[team(x.side)][static_cast<std::size_t>(x.unum)].charging_time = 0;
      }
    }
  }
  fouls_ = next;
}

}  // namespace ssl::standin
