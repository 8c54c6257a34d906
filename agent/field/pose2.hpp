#pragma once
// A pose on the field plane: position (m) and heading (rad, counter-clockwise from +x), in the
// team-mirrored field frame of protocol.md 6.3 (x towards the opponent goal, own half x < 0).
#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace ssl::agent {

// Wraps an angle into (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

struct Pose2 {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading_rad = 0;

  // A point given relative to the robot (x forward, y left) in field coordinates.
  Eigen::Vector2d to_field(const Eigen::Vector2d& relative) const {
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    return position + Eigen::Vector2d(c * relative.x() - s * relative.y(), s * relative.x() + c * relative.y());
  }
  // A field point relative to the robot (x forward, y left).
  Eigen::Vector2d to_relative(const Eigen::Vector2d& field) const {
    const Eigen::Vector2d d = field - position;
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  }
  // This pose moved by a motion given in its own frame (odometry).
  Pose2 moved(const Pose2& delta) const {
    return {to_field(delta.position), wrap_angle(heading_rad + delta.heading_rad)};
  }
  // The frame this pose is given in, seen from the pose: p.moved(p.inverse()) is the identity.
  Pose2 inverse() const { return {to_relative(Eigen::Vector2d::Zero()), wrap_angle(-heading_rad)}; }
};

}  // namespace ssl::agent
