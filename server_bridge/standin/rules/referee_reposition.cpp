// How the referee moves a robot: SoccerRuleAspect::MoveAgent and its safe-reposition search
// (GetSafeReposition and its two helpers; protocol.md 9, 13.7). The target is tried first;
// while it is unsafe (behind a goal, too near the ball, or a sphere of AgentRadius about it
// touches another robot's bounding box), positions one AgentRadius further along x and y are
// queued nearest-to-the-robot first and tried in turn, at most MaxNumSafeRepositionAttempts
// times; if none is safe the robot goes to the original target after all.
#include <algorithm>
#include <cmath>

#include "core/logging/logging.hpp"
#include "server_bridge/standin/rules/referee.hpp"

namespace ssl::standin {
namespace {

Eigen::AlignedBox3d box_of(const RobotView& r) {
  if (!r.box_m.isEmpty()) return r.box_m;
  Eigen::AlignedBox3d b;
  if (r.bounds_m.isEmpty()) {
    b.extend(r.torso_m);
  } else {
    b.extend(Eigen::Vector3d(r.bounds_m.min().x(), r.bounds_m.min().y(), r.torso_m.z()));
    b.extend(Eigen::Vector3d(r.bounds_m.max().x(), r.bounds_m.max().y(), r.torso_m.z()));
  }
  return b;
}

}  // namespace

void Referee::move_robot(Cycle& c, RobotView& r, const Eigen::Vector3d& torso, bool safe, bool avoid_ball) {
  motion(r.side, r.unum).time_since_moved = 0;
  const Eigen::Vector3d target = safe ? safe_reposition(c, torso, r.side, r.unum, avoid_ball) : torso;
  const Eigen::Vector3d shift = target - r.torso_m;
  r.torso_m = target;
  r.velocity_m_s.setZero();  // SoccerBase::MoveAgent zeroes every body's velocities
  if (!r.bounds_m.isEmpty()) r.bounds_m.translate(shift.head<2>());
  if (!r.box_m.isEmpty()) r.box_m.translate(shift);
  auto& moves = c.actions.move_robots;
  const auto it = std::find_if(moves.begin(), moves.end(), [&](const RobotMove& m) { return m.side == r.side && m.unum == r.unum; });
  if (it != moves.end()) {
    it->torso_m = target;
  } else {
    moves.push_back({r.side, r.unum, target});
  }
}

// A robot not counted inside its own penalty area may not be put into it (the area grown by
// AgentRadius) while the area already holds the most players allowed: the position goes past
// the area's front edge if it lay in front of the robot, else past the side edge it lay beyond.
bool Referee::adjust_for_penalty_area(const Eigen::Vector2d& agent, Side side, int unum, Eigen::Vector2d& pos) const {
  const std::size_t t = team(side);
  if (fouls_[t][static_cast<std::size_t>(unum)].inside_own_area != 0) return false;
  if (inside_own_area_[t] + repos_inside_own_area_[t] < params_.max_players_inside_own_area) return false;
  const Eigen::AlignedBox2d& area = own_penalty_area(side);
  const double pad = params_.agent_radius;
  if (!(pos.x() > area.min().x() - pad && pos.x() < area.max().x() + pad && pos.y() > area.min().y() - pad &&
        pos.y() < area.max().y() + pad)) {
    return false;
  }
  const bool in_front = side == Side::kLeft ? pos.x() > agent.x() : pos.x() < agent.x();
  if (in_front) {
    pos.x() = side == Side::kLeft ? area.max().x() + pad : area.min().x() - pad;
  } else if (pos.y() > agent.y() || (pos.y() == agent.y() && pos.y() < 0)) {
    pos.y() = area.max().y() + pad;
  } else {
    pos.y() = area.min().y() - pad;
  }
  return true;
}

// The next positions to try from `current`: one AgentRadius along x away from the robot's own
// position (both ways when level with it; never beyond a goal line) and along y (both ways
// when level), each adjusted for the penalty area, queued by distance to the robot unless one
// queued already lies within half an AgentRadius of it.
void Referee::sample_positions(const Eigen::Vector2d& agent, Side side, int unum, const Eigen::Vector2d& current,
                               std::vector<Eigen::Vector2d>& candidates) const {
  const double r = params_.agent_radius;
  const double hl = params_.field_length / 2;
  std::vector<Eigen::Vector2d> fresh;
  Eigen::Vector2d xmove = current;
  if (side == Side::kLeft) {
    xmove.x() = current.x() + r * (agent.x() < current.x() ? 1 : -1);
  } else {
    xmove.x() = current.x() + r * (agent.x() > current.x() ? -1 : 1);
  }
  if (std::abs(xmove.x()) <= hl) {
    adjust_for_penalty_area(agent, side, unum, xmove);
    fresh.push_back(xmove);
  }
  if (current.x() == agent.x()) {
    Eigen::Vector2d xmove2 = current;
    xmove2.x() = current.x() + (side == Side::kLeft ? r : -r);
    if (std::abs(xmove2.x()) <= hl) {
      adjust_for_penalty_area(agent, side, unum, xmove2);
      fresh.push_back(xmove2);
    }
  }
  if (current.y() == agent.y()) {
    Eigen::Vector2d towards_centre = current;
    towards_centre.y() = current.y() + r * (agent.y() < 0 ? 1 : -1);
    adjust_for_penalty_area(agent, side, unum, towards_centre);
    fresh.push_back(towards_centre);
    Eigen::Vector2d away = current;
    away.y() = current.y() + r * (agent.y() < 0 ? -1 : 1);
    adjust_for_penalty_area(agent, side, unum, away);
    fresh.push_back(away);
  } else {
    Eigen::Vector2d ymove = current;
    ymove.y() = current.y() + r * (agent.y() < current.y() ? 1 : -1);
    adjust_for_penalty_area(agent, side, unum, ymove);
    fresh.push_back(ymove);
  }
  for (const Eigen::Vector2d& p : fresh) {
    const double d = (p - agent).norm();
    bool add = true;
    std::size_t k = candidates.size();
    for (; k > 0; --k) {
      const Eigen::Vector2d& q = candidates[k - 1];
      if ((q - p).norm() < r / 2) {
        add = false;
        break;
      }
      if (d >= (q - agent).norm()) break;
    }
    if (add) candidates.insert(candidates.begin() + static_cast<std::ptrdiff_t>(k), p);
  }
}

Eigen::Vector3d Referee::safe_reposition(const Cycle& c, const Eigen::Vector3d& target, Side side, int unum,
                                         bool avoid_ball) {
  Eigen::Vector3d pos = target;
  if (params_.max_safe_reposition_attempts <= 0 || side == Side::kUnknown || params_.agent_radius <= 0) return pos;
  const auto self = std::find_if(c.robots.begin(), c.robots.end(),
                                 [&](const RobotView& r) { return r.side == side && r.unum == unum; });
  if (self == c.robots.end()) return pos;
  const Eigen::Vector2d agent = self->torso_m.head<2>();
  const double radius = params_.agent_radius;
  std::vector<Eigen::Vector2d> candidates;

  // A target the penalty-area rule would move is not used as it is, nor adjusted: the search
  // starts from the first position sampled about it.
  Eigen::Vector2d initial = target.head<2>();
  bool unsafe = adjust_for_penalty_area(agent, side, unum, initial);
  if (unsafe) {
    sample_positions(agent, side, unum, target.head<2>(), candidates);
    if (candidates.empty()) {
      core::logger("standin")->error("failed to safely reposition player {} ({})", unum, side == Side::kLeft ? "left" : "right");
      return target;
    }
    pos.head<2>() = candidates.front();
    candidates.erase(candidates.begin());
  }

  const double ball_clearance = std::max(2 * radius, params_.pass_mode_min_opp_ball_dist);
  for (int attempts = 0; attempts < params_.max_safe_reposition_attempts;) {
    unsafe = std::abs(pos.x()) > params_.field_length / 2 && std::abs(pos.y()) < params_.goal_width / 2 + radius;
    if (!unsafe && avoid_ball) unsafe = (c.ball.head<2>() - pos.head<2>()).norm() < ball_clearance;
    // Teammates first (not the robot itself), then opponents, as the server checks them.
    for (const bool mates : {true, false}) {
      for (const RobotView& r : c.robots) {
        if (unsafe) break;
        if ((r.side == side) != mates || (mates && r.unum == unum)) continue;
        unsafe = box_of(r).squaredExteriorDistance(pos) <= radius * radius;
      }
    }
    if (unsafe) sample_positions(agent, side, unum, pos.head<2>(), candidates);
    if (!unsafe || candidates.empty()) break;
    pos.head<2>() = candidates.front();
    candidates.erase(candidates.begin());
    ++attempts;
  }
  if (unsafe) {
    core::logger("standin")->error("failed to safely reposition player {} ({})", unum, side == Side::kLeft ? "left" : "right");
    pos = target;
  }

  // Keep count of those moved into, or out of, the own area for the rest of the cycle.
  const std::size_t t = team(side);
  const bool inside = fouls_[t][static_cast<std::size_t>(unum)].inside_own_area == 1;
  const bool lands_inside = own_penalty_area(side).contains(pos.head<2>());
  if (!inside && lands_inside) {
    ++repos_inside_own_area_[t];
  } else if (inside && !lands_inside) {
    --repos_inside_own_area_[t];
  }
  return pos;
}

}  // namespace ssl::standin
