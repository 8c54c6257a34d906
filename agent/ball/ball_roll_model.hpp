#pragma once
// How a ball rolls on the field of rcssserver3d 0.7.3, as measured (fixtures README and
// traces/ball_roll*.csv): once it rolls, its speed decays exponentially at a rate of about
// 1.05 per second, for 2 m/s and 5 m/s alike (a constant-deceleration term fitted to zero).
// The sheet's linear drag alone (0.385 /s, protocol.md 13.6) would roll three times as far; the
// rest comes from the soft, slipping ball-field contact. The first steps after a trainer
// velocity change (slip to roll, about 2/3 of the speed) are not modelled: the agent only ever
// sees a ball that already rolls.
#include <Eigen/Core>

namespace ssl::agent {

struct BallRollModel {
  double decay_rate_per_s = 1.05;  // least-squares fit to both traces, 0.05 grid
  double rest_speed_m_s = 0.02;    // below this the ball counts as lying still

  double velocity_factor(double dt_s) const;  // v(t + dt) = factor * v(t)
  double travel_factor(double dt_s) const;    // p(t + dt) = p(t) + travel * v(t)

  // Where a ball at p with velocity v comes to rest, and where it is after dt.
  Eigen::Vector2d rest_position(const Eigen::Vector2d& p, const Eigen::Vector2d& v) const;
  Eigen::Vector2d position_after(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double dt_s) const;
  // Time until the speed drops below rest_speed_m_s (0 if it already has).
  double time_to_rest_s(const Eigen::Vector2d& v) const;
};

}  // namespace ssl::agent
