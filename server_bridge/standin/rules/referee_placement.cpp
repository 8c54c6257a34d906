// Where the referee puts the ball and the robots: MoveBall, ClearPlayers, RepelPlayers, DropBall
// of SoccerRuleAspect (protocol.md 9, 13.7).
#include <algorithm>
#include <cmath>

#include "server_bridge/standin/rules/referee.hpp"

namespace ssl::standin {
namespace {

Eigen::AlignedBox2d footprint(const RobotView& r) {
  if (!r.bounds_m.isEmpty()) return r.bounds_m;
  return Eigen::AlignedBox2d(r.torso_m.head<2>(), r.torso_m.head<2>());
}

// The robots of one team, in a random order as the server shuffles them.
std::vector<RobotView*> team_of(std::vector<RobotView>& robots, Side side, std::mt19937_64& rng) {
  std::vector<RobotView*> out;
  for (RobotView& r : robots) {
    if (r.side == side) out.push_back(&r);
  }
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

}  // namespace

void Referee::move_ball(Cycle& c, const Eigen::Vector3d& p) {
  c.ball = p;
  c.ball_velocity.setZero();
  c.actions.move_ball_m = p;
}

// Players of `side` whose footprint reaches into the circle go to `min_dist` from its centre
// towards their own goal, or sideways when that would leave the field.
void Referee::clear_players_circle(Cycle& c, const Eigen::Vector3d& centre, double radius, double min_dist,
                                   Side side) {
  const double hl = params_.field_length / 2;
  for (RobotView* r : team_of(c.robots, side, rng_)) {
    if (footprint(*r).squaredExteriorDistance(centre.head<2>()) > radius * radius) continue;
    Eigen::Vector3d p = r->torso_m;
    const bool left = side == Side::kLeft;
    if (left ? centre.x() - min_dist < -hl : centre.x() + min_dist > hl) {
      p.y() = centre.y() < 0 ? centre.y() + min_dist : centre.y() - min_dist;
    } else {
      p.x() = left ? centre.x() - min_dist : centre.x() + min_dist;
    }
    move_robot(c, *r, p);
  }
}

// Players of `side` whose footprint touches the box go to `min_dist` beyond its own-goal edge.
void Referee::clear_players_box(Cycle& c, const Eigen::AlignedBox2d& box, double min_dist, Side side) {
  for (RobotView* r : team_of(c.robots, side, rng_)) {
    if (!box.intersects(footprint(*r))) continue;
    Eigen::Vector3d p = r->torso_m;
    p.x() = side == Side::kLeft ? box.min().x() - min_dist : box.max().x() + min_dist;
    move_robot(c, *r, p);
  }
}

// Kick-off: the defenders leave the kicking team's half and the centre circle; the kicking
// team's players in the defenders' half go back, except those wholly inside the circle.
void Referee::clear_players_before_kick_off(Cycle& c, Side kicking) {
  if (params_.start_any_field_position || kicking == Side::kUnknown) return;
  const Side defending = opponent(kicking);
  clear_players_box(c, defending == Side::kRight ? left_half_ : right_half_, params_.free_kick_move_dist, defending);
  clear_players_circle(c, Eigen::Vector3d::Zero(), params_.free_kick_distance, params_.free_kick_move_dist, defending);
  const Eigen::AlignedBox2d& other_half = kicking == Side::kRight ? left_half_ : right_half_;
  const double r2 = params_.free_kick_distance * params_.free_kick_distance;
  for (RobotView* r : team_of(c.robots, kicking, rng_)) {
    const Eigen::AlignedBox2d f = footprint(*r);
    if (!other_half.intersects(f)) continue;
    bool inside_circle = true;
    for (int corner = 0; corner < 4; ++corner) {
      inside_circle = inside_circle && f.corner(static_cast<Eigen::AlignedBox2d::CornerType>(corner)).squaredNorm() < r2;
    }
    if (inside_circle) continue;
    Eigen::Vector3d p = r->torso_m;
    p.x() = kicking == Side::kLeft ? other_half.min().x() - params_.free_kick_move_dist
                                   : other_half.max().x() + params_.free_kick_move_dist;
    move_robot(c, *r, p);
  }
}

// Players of `side` nearer than `radius` (in the plane) are pushed out radially to radius + pad
// (RepelPlayers: its callers never ask the search to avoid the ball).
void Referee::repel_players(Cycle& c, const Eigen::Vector3d& centre, double radius, Side side, double pad) {
  for (RobotView* r : team_of(c.robots, side, rng_)) {
    const Eigen::Vector2d away = r->torso_m.head<2>() - centre.head<2>();
    if (away.norm() >= radius) continue;
    // A robot exactly on the spot is pushed towards its own goal.
    const Eigen::Vector2d dir = away.norm() > 1e-9 ? away.normalized()
                                                   : Eigen::Vector2d(side == Side::kLeft ? -1.0 : 1.0, 0.0);
    Eigen::Vector3d p = r->torso_m;
    p.head<2>() = centre.head<2>() + dir * (radius + pad);
    move_robot(c, *r, p, true, false);  // the safe search, but the ball is not avoided
  }
}

// Once per set piece: the kicking team's own players within KickRepelDist of the ball step back.
void Referee::repel_players_for_kick(Cycle& c, Side side) {
  if (!repel_for_kick_) return;
  repel_players(c, free_kick_pos_, params_.kick_repel_dist, side, 0.0);
  repel_for_kick_ = false;
}

// A ball in a penalty area goes to the area's front corner on its side, a ball on or past a
// sideline just inside it; both teams are cleared from the FreeKickDistance circle; PlayOn.
void Referee::drop_ball(Cycle& c, Eigen::Vector3d pos) {
  if (left_area_.contains(pos.head<2>())) {
    pos.x() = left_area_.max().x();
    pos.y() = pos.y() < 0 ? left_area_.min().y() : left_area_.max().y();
  } else if (right_area_.contains(pos.head<2>())) {
    pos.x() = right_area_.min().x();
    pos.y() = pos.y() < 0 ? right_area_.min().y() : right_area_.max().y();
  }
  const double hw = params_.field_width / 2;
  if (pos.y() <= -hw) {
    pos.y() = -hw + params_.ball_radius;
  } else if (pos.y() >= hw) {
    pos.y() = hw - params_.ball_radius;
  }
  move_ball(c, pos);
  const bool left_first = std::uniform_int_distribution<int>(0, 1)(rng_) == 0;
  for (const Side s : {left_first ? Side::kLeft : Side::kRight, left_first ? Side::kRight : Side::kLeft}) {
    clear_players_circle(c, pos, params_.free_kick_distance, params_.free_kick_move_dist, s);
  }
  reset_kick_checks();
  set_play_mode(PlayMode::kPlayOn);
}

}  // namespace ssl::standin
