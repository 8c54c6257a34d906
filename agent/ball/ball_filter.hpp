#pragma once
// The ball on the ground plane, team field frame: a linear Kalman filter on position and
// velocity whose motion model is the measured roll (ball_roll_model.hpp). Sightings come every
// third cycle (protocol.md 4) as field points; their noise grows with distance (protocol.md
// 5.1) and with the robot's own pose uncertainty. A kick shows up as an innovation far outside
// the gate; the filter then restarts at the sighting instead of averaging it away.
#include <Eigen/Core>

#include "agent/ball/ball_roll_model.hpp"

namespace ssl::agent {

struct BallFilterParams {
  double accel_sigma_m_s2 = 1.5;    // unmodelled accelerations (touches, bounces)
  double gate_mahalanobis2 = 16.0;  // chi-square, 2 dof: beyond this a sighting is a jump
  int jumps_to_restart = 2;         // consecutive jumps before restarting at the sighting
  double initial_speed_sigma_m_s = 2.0;
};

struct BallEstimate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity() * 100;
  bool valid = false;
  double last_seen_s = -1;  // time of the last sighting, -1 before the first
};

class BallFilter {
 public:
  explicit BallFilter(BallFilterParams params = {}, BallRollModel model = {}) : params_(params), model_(model) {}

  void predict(double dt_s);
  // A sighting in the team field frame with its standard deviation per axis.
  void observe(const Eigen::Vector2d& position, double sigma_m, double time_s);
  void reset() { estimate_ = {}; jumps_ = 0; }

  const BallEstimate& estimate() const { return estimate_; }
  Eigen::Vector2d rest_position() const { return model_.rest_position(estimate_.position, estimate_.velocity); }
  const BallRollModel& model() const { return model_; }

 private:
  void start_at(const Eigen::Vector2d& position, double sigma_m);

  BallFilterParams params_;
  BallRollModel model_;
  BallEstimate estimate_;
  int jumps_ = 0;
};

}  // namespace ssl::agent
