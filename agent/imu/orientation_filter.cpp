#include "agent/imu/orientation_filter.hpp"

#include <algorithm>
#include <cmath>

namespace ssl::agent {

double TorsoTilt::tilt_rad() const { return std::acos(std::clamp(up.normalized().z(), -1.0, 1.0)); }
double TorsoTilt::pitch_rad() const { return std::atan2(-up.y(), up.z()); }
double TorsoTilt::roll_rad() const { return std::atan2(-up.x(), up.z()); }

Eigen::Matrix3d TorsoTilt::level_rotation() const {
  return Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

void OrientationFilter::update(const Eigen::Vector3d* gyro_rad_s, const Eigen::Vector3d* accel_m_s2, double dt_s) {
  if (gyro_rad_s) {
    // A world-fixed vector seen from a frame turning at w changes as -w x v.
    const Eigen::Vector3d w = *gyro_rad_s;
    const double angle = w.norm() * dt_s;
    if (angle > 1e-12) {
      tilt_.up = Eigen::AngleAxisd(-angle, w.normalized()) * tilt_.up;
    }
    vertical_rate_ = w.dot(tilt_.up.normalized());
  } else {
    vertical_rate_ = 0;
  }
  if (accel_m_s2) {
    const double norm = accel_m_s2->norm();
    if (norm > 1e-6 && std::abs(norm - kGravity) < params_.accel_tolerance * kGravity) {
      const Eigen::Vector3d measured = *accel_m_s2 / norm;
      const double gain = cycles_since_reset_ < params_.settle_cycles ? 1.0 : params_.accel_gain;
      tilt_.up = ((1 - gain) * tilt_.up + gain * measured).normalized();
      ++cycles_since_reset_;
    }
  }
  tilt_.up.normalize();
}

}  // namespace ssl::agent
