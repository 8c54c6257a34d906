#include "behaviors/skills/ball_approach.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "behaviors/skills/walk_to.hpp"

namespace ssl::behaviors {

namespace {

constexpr double kRadius = 0.45;     // the circle round the ball a robot walks on
constexpr double kClearance = 0.22;  // the torso's half width, the ball's radius and a margin
constexpr double kLeadRad = 0.9;     // past the tangent point: the next point is never at the feet
constexpr double kArriveM = 0.25;    // from here on a goal's final heading is turned to
// Off the way by more than this, a robot stops and turns on the spot: on the way, where the walk
// may curve out a smaller error as it goes, and arriving, where the heading is the kick's.
constexpr double kCurveUpToRad = 0.45, kTurnOnSpotRad = 0.3, kWalkAgainRad = 0.1;
constexpr double kPassSpeed = 0.3;  // m/s through a point on the way

}  // namespace

Eigen::Vector2d round_the_ball(const Eigen::Vector2d& self, const Eigen::Vector2d& ball,
                               const Eigen::Vector2d& goal) {
  const Eigen::Vector2d way = goal - self;
  const double t = std::clamp((ball - self).dot(way) / std::max(way.squaredNorm(), 1e-9), 0.0, 1.0);
  if ((self + t * way - ball).norm() > kClearance) return goal;
  const Eigen::Vector2d rel = self - ball, to_goal = goal - ball;
  const double from = std::atan2(rel.y(), rel.x());
  const double go = agent::wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - from);
  // Along the tangent from the robot to the circle, then round it, on the side the goal is.
  const double tangent = std::acos(std::min(1.0, kRadius / std::max(rel.norm(), 1e-6)));
  const double a = from + std::copysign(std::min(std::abs(go), tangent + kLeadRad), go);
  return ball + kRadius * Eigen::Vector2d(std::cos(a), std::sin(a));
}

bool lined_up(const Eigen::Vector2d& self, const Eigen::Vector2d& facing, const Eigen::Vector2d& spot,
              double heading_error_rad, double slack) {
  const Eigen::Vector2d from_spot = self - spot;
  const double behind = -from_spot.dot(facing);
  const double beside = std::abs(from_spot.dot(Eigen::Vector2d(-facing.y(), facing.x())));
  return from_spot.norm() < 0.7 * slack && behind > -0.05 * slack && beside < (0.06 + 0.5 * behind) * slack &&
         std::abs(heading_error_rad) < 0.35 * slack;
}

double near_ball_speed(double ball_distance_m, const WalkCommand& max) {
  return std::clamp(0.8 * (ball_distance_m - 0.3), kPassSpeed, max.forward_m_s);
}

WalkCommand steer_to(const agent::Pose2& self, const Eigen::Vector2d& goal,
                     std::optional<double> final_heading, const ApproachParams& p, const SteerLimits& limits,
                     bool walk_at_rest, SteerState& state) {
  const Eigen::Vector2d rel = self.to_relative(goal);
  const double d = rel.norm();
  const bool arriving = final_heading && d < kArriveM;
  double error =
      arriving ? agent::wrap_angle(*final_heading - self.heading_rad) : std::atan2(rel.y(), rel.x());
  // Past the half turn the shorter way flips with every wobble: keep the way already turning.
  if (state.turning && state.turn_sign != 0 && std::abs(error) > 2.6 &&
      std::copysign(1.0, error) != state.turn_sign)
    error = state.turn_sign * (2 * std::numbers::pi - std::abs(error));
  if (std::abs(error) > (arriving ? kTurnOnSpotRad : kCurveUpToRad) && !state.turning) {
    state.turning = true;
    state.settled = walk_at_rest;
  }
  if (std::abs(error) < kWalkAgainRad) state.turning = false;
  if (state.turning && !state.settled) {
    state.settled = walk_at_rest;
    if (!state.settled) return {};  // stopping first
  }
  WalkCommand c;
  c.turn_rad_s = state.turning
                     ? WalkTo::on_the_spot_turn(error, limits.max.turn_rad_s, limits.turn_step_rad)
                     : std::clamp(p.turn_gain * error, -limits.max.turn_rad_s, limits.max.turn_rad_s);
  if (std::abs(c.turn_rad_s) > 1e-3) state.turn_sign = std::copysign(1.0, c.turn_rad_s);
  if (state.turning) return c;
  if (arriving) {
    // Into place in the slow gait, which places the feet precisely.
    c.forward_m_s =
        std::clamp(1.5 * rel.x(), -limits.precise.forward_m_s * 0.5, limits.precise.forward_m_s * 0.6);
    c.left_m_s = std::clamp(2.0 * rel.y(), -limits.precise.left_m_s, limits.precise.left_m_s);
  } else {
    const double slowing = WalkTo::arrival_speed(d, p, limits.max.forward_m_s);
    const double speed = std::min({limits.max.forward_m_s, limits.speed_cap_m_s,
                                   final_heading ? slowing : std::max(kPassSpeed, slowing)});
    c.forward_m_s = speed * std::max(0.0, std::cos(error));
  }
  // A fast gait falls in a curve at the on-the-spot turn rate.
  const double share = std::min(1.0, std::max(0.0, c.forward_m_s) / std::max(limits.max.forward_m_s, 1e-6));
  const double turn_max =
      c.forward_m_s > 0 ? limits.walking_turn_rad_s * (1.0 - 0.6 * share) : limits.max.turn_rad_s;
  c.turn_rad_s = std::clamp(c.turn_rad_s, -turn_max, turn_max);
  return c;
}

}  // namespace ssl::behaviors
