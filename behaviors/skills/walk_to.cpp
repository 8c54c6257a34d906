#include "behaviors/skills/walk_to.hpp"

#include <algorithm>
#include <cmath>

#include "behaviors/skills/detour.hpp"

namespace ssl::behaviors {

void WalkTo::start(const SkillContext& ctx, const agent::Decision& d) {
  target_ = d.target;
  if (turn_only_) target_.position = ctx.world.self.pose.position;
}

WalkCommand WalkTo::command_to(const agent::Pose2& self, const agent::Pose2& target, const SkillParams& p,
                               const WalkCommand& max, bool turn_only, bool* arrived) {
  const auto& a = p.approach;
  const Eigen::Vector2d rel = self.to_relative(target.position);
  const double dist = turn_only ? 0.0 : rel.norm();
  // Far away: face the way there and walk forward (the fastest direction); close: hold the
  // wanted heading and step sideways and forward into place.
  const double bearing = std::atan2(rel.y(), rel.x());
  const double heading_error = agent::wrap_angle(target.heading_rad - self.heading_rad);
  const double turn_error = dist > 0.6 ? bearing : heading_error;
  const bool in_place = dist < a.position_tolerance_m;
  const bool facing = std::abs(heading_error) < a.heading_tolerance_rad;
  if (arrived) *arrived = in_place && facing;
  WalkCommand c;
  // Turning a lot: turn on the spot first (it turns several times faster than a walk may curve),
  // it is cheaper than walking a curve with the wrong heading.
  const bool turn_first = std::abs(turn_error) > 0.6;
  const double straight = turn_first ? 0.0 : 1.0;
  c.turn_rad_s = in_place || turn_first
                     ? on_the_spot_turn(turn_error, max.turn_rad_s, p.walk.turn_in_place_rad)
                     : std::clamp(a.turn_gain * turn_error, -max.turn_rad_s, max.turn_rad_s);
  if (in_place) {
    if (facing) c.turn_rad_s = 0;
    return c;
  }
  const double scale = std::min(1.0, dist / std::max(a.slow_down_m, 1e-3));
  const Eigen::Vector2d dir = rel / std::max(dist, 1e-6);
  const double ahead = arrival_speed(dist, a, max.forward_m_s);
  c.forward_m_s = dir.x() * straight * (dir.x() >= 0 ? ahead : scale * max.forward_m_s * 0.5);
  c.left_m_s = dir.y() * scale * straight * max.left_m_s;
  // Less turn the faster forward: the fast gaits fall in a curve at full speed and the top
  // turn rate (type 0 even at half of it, bench_skills), and a game's walks curve all the time.
  if (max.forward_m_s > 0 && c.forward_m_s > 0) {
    const double turn_max =
        walking_turn_rad_s(p.walk) * (1.0 - 0.6 * std::min(1.0, c.forward_m_s / max.forward_m_s));
    c.turn_rad_s = std::clamp(c.turn_rad_s, -turn_max, turn_max);
  }
  return c;
}

double WalkTo::arrival_speed(double dist_m, const ApproachParams& a, double max_forward_m_s) {
  const double at_slow_down = a.slow_down_speed_m_s > 0 ? a.slow_down_speed_m_s : max_forward_m_s;
  return std::min(max_forward_m_s, at_slow_down * dist_m / std::max(a.slow_down_m, 1e-3));
}

double WalkTo::on_the_spot_turn(double error_rad, double max_turn_rad_s, double turn_step_rad) {
  return std::copysign(max_turn_rad_s * std::min(1.0, std::abs(error_rad) / std::max(turn_step_rad, 1e-3)),
                       error_rad);
}

agent::Pose2 WalkTo::waypoint(const agent::WorldState& w, const agent::Pose2& target) {
  const auto via = detour(w.self.pose.position, target.position, other_robots(w));
  if (!via) return target;
  // Toward the waypoint, facing the way there: it is a point to pass, not a pose to take.
  const Eigen::Vector2d d = *via - w.self.pose.position;
  return {*via, std::atan2(d.y(), d.x())};
}

Status WalkTo::step(const SkillContext& ctx, SkillOutput& out) {
  bool arrived = false;
  WalkCommand c =
      command_to(ctx.world.self.pose, target_, ctx.params, engine_->max_speed(), turn_only_, &arrived);
  if (!turn_only_ && !arrived) {
    const agent::Pose2 aim = waypoint(ctx.world, target_);
    if (aim.position != target_.position)
      c = command_to(ctx.world.self.pose, aim, ctx.params, engine_->max_speed(), false, nullptr);
  }
  out.targets = engine_->step(arrived ? WalkCommand{} : c, ctx.dt_s, ctx.world.self.tilt);
  out.walking = true;
  return arrived && engine_->at_rest() ? Status::kDone : Status::kRunning;
}

}  // namespace ssl::behaviors
