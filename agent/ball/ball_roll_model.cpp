#include "agent/ball/ball_roll_model.hpp"

#include <cmath>

namespace ssl::agent {

double BallRollModel::velocity_factor(double dt_s) const { return std::exp(-decay_rate_per_s * dt_s); }

double BallRollModel::travel_factor(double dt_s) const {
  return (1 - std::exp(-decay_rate_per_s * dt_s)) / decay_rate_per_s;
}

Eigen::Vector2d BallRollModel::rest_position(const Eigen::Vector2d& p, const Eigen::Vector2d& v) const {
  return p + v / decay_rate_per_s;
}

Eigen::Vector2d BallRollModel::position_after(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double dt_s) const {
  return p + travel_factor(dt_s) * v;
}

double BallRollModel::time_to_rest_s(const Eigen::Vector2d& v) const {
  const double s = v.norm();
  return s <= rest_speed_m_s ? 0 : std::log(s / rest_speed_m_s) / decay_rate_per_s;
}

}  // namespace ssl::agent
