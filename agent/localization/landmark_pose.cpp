#include "agent/localization/landmark_pose.hpp"

#include <cmath>

namespace ssl::agent {

std::optional<Pose2> pose_from_landmarks(std::span<const LandmarkSighting> landmarks) {
  if (landmarks.size() < 2) return std::nullopt;
  Eigen::Vector2d mean_field = Eigen::Vector2d::Zero();
  Eigen::Vector2d mean_rel = Eigen::Vector2d::Zero();
  for (const auto& l : landmarks) {
    mean_field += l.field;
    mean_rel += l.relative;
  }
  mean_field /= static_cast<double>(landmarks.size());
  mean_rel /= static_cast<double>(landmarks.size());
  // field = p + R(theta) * relative: the rotation from the centred point sets (2D Kabsch).
  double dot = 0, cross = 0;
  for (const auto& l : landmarks) {
    const Eigen::Vector2d r = l.relative - mean_rel;
    const Eigen::Vector2d f = l.field - mean_field;
    dot += r.dot(f);
    cross += r.x() * f.y() - r.y() * f.x();
  }
  if (std::hypot(dot, cross) < 1e-9) return std::nullopt;  // all seen at one point
  Pose2 pose;
  pose.heading_rad = std::atan2(cross, dot);
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  pose.position = mean_field - Eigen::Vector2d(c * mean_rel.x() - s * mean_rel.y(), s * mean_rel.x() + c * mean_rel.y());
  return pose;
}

}  // namespace ssl::agent
