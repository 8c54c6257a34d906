#include "agent/ball/ball_filter.hpp"

#include <Eigen/LU>

namespace ssl::agent {

void BallFilter::start_at(const Eigen::Vector2d& position, double sigma_m) {
  estimate_.position = position;
  estimate_.velocity.setZero();
  estimate_.covariance.setZero();
  estimate_.covariance.topLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() * sigma_m * sigma_m;
  estimate_.covariance.bottomRightCorner<2, 2>() =
      Eigen::Matrix2d::Identity() * params_.initial_speed_sigma_m_s * params_.initial_speed_sigma_m_s;
  estimate_.valid = true;
  jumps_ = 0;
}

void BallFilter::predict(double dt_s) {
  if (!estimate_.valid || dt_s <= 0) return;
  const double a = model_.travel_factor(dt_s);
  const double e = model_.velocity_factor(dt_s);
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * a;
  f.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * e;
  estimate_.position += a * estimate_.velocity;
  estimate_.velocity *= e;
  // White acceleration noise over the step (discrete constant-acceleration form).
  const double q = params_.accel_sigma_m_s2 * params_.accel_sigma_m_s2;
  const double dt2 = dt_s * dt_s;
  Eigen::Matrix4d qm = Eigen::Matrix4d::Zero();
  qm.topLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() * q * dt2 * dt2 / 4;
  qm.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * q * dt2 * dt_s / 2;
  qm.bottomLeftCorner<2, 2>() = qm.topRightCorner<2, 2>();
  qm.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * q * dt2;
  estimate_.covariance = f * estimate_.covariance * f.transpose() + qm;
}

void BallFilter::observe(const Eigen::Vector2d& z, double sigma_m, double time_s) {
  estimate_.last_seen_s = time_s;
  if (!estimate_.valid) {
    start_at(z, sigma_m);
    return;
  }
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * sigma_m * sigma_m;
  const Eigen::Matrix2d s = estimate_.covariance.topLeftCorner<2, 2>() + r;
  const Eigen::Vector2d innovation = z - estimate_.position;
  const Eigen::Matrix2d s_inv = s.inverse();
  if (innovation.dot(s_inv * innovation) > params_.gate_mahalanobis2) {
    if (++jumps_ >= params_.jumps_to_restart) start_at(z, sigma_m);
    return;
  }
  jumps_ = 0;
  const Eigen::Matrix<double, 4, 2> k = estimate_.covariance.leftCols<2>() * s_inv;
  Eigen::Vector4d x;
  x << estimate_.position, estimate_.velocity;
  x += k * innovation;
  estimate_.position = x.head<2>();
  estimate_.velocity = x.tail<2>();
  // Joseph form keeps the covariance symmetric and positive.
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h.leftCols<2>().setIdentity();
  const Eigen::Matrix4d i_kh = Eigen::Matrix4d::Identity() - k * h;
  estimate_.covariance = i_kh * estimate_.covariance * i_kh.transpose() + k * r * k.transpose();
}

}  // namespace ssl::agent
