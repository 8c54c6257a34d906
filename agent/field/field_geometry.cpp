#include "agent/field/field_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace ssl::agent {

using server_bridge::Landmark;

Eigen::Vector3d landmark_global(Landmark l) {
  constexpr double hx = kFieldLength / 2, hy = kFieldWidth / 2, gy = kGoalWidth / 2;
  switch (l) {
    case Landmark::kF1L: return {-hx, hy, 0};
    case Landmark::kF2L: return {-hx, -hy, 0};
    case Landmark::kF1R: return {hx, hy, 0};
    case Landmark::kF2R: return {hx, -hy, 0};
    case Landmark::kG1L: return {-hx, gy, kGoalHeight};
    case Landmark::kG2L: return {-hx, -gy, kGoalHeight};
    case Landmark::kG1R: return {hx, gy, kGoalHeight};
    case Landmark::kG2R: return {hx, -gy, kGoalHeight};
  }
  return Eigen::Vector3d::Zero();
}

namespace {

constexpr double kHx = kFieldLength / 2;
constexpr double kHy = kFieldWidth / 2;
constexpr double kBoxX = kHx - kPenaltyLength;
constexpr double kBoxY = kPenaltyWidth / 2;

const std::array<LineSegment, 11> kLines{{
    {{-kHx, kHy}, {kHx, kHy}},
    {{-kHx, -kHy}, {kHx, -kHy}},
    {{-kHx, -kHy}, {-kHx, kHy}},
    {{kHx, -kHy}, {kHx, kHy}},
    {{0, -kHy}, {0, kHy}},
    {{-kHx, kBoxY}, {-kBoxX, kBoxY}},
    {{-kHx, -kBoxY}, {-kBoxX, -kBoxY}},
    {{-kBoxX, -kBoxY}, {-kBoxX, kBoxY}},
    {{kHx, kBoxY}, {kBoxX, kBoxY}},
    {{kHx, -kBoxY}, {kBoxX, -kBoxY}},
    {{kBoxX, -kBoxY}, {kBoxX, kBoxY}},
}};

double distance_to_segment(const Eigen::Vector2d& p, const LineSegment& s) {
  const Eigen::Vector2d d = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (s.a + t * d - p).norm();
}

}  // namespace

std::span<const LineSegment> field_lines() { return kLines; }

double distance_to_nearest_line(const Eigen::Vector2d& p) {
  double best = std::abs(p.norm() - kCentreCircleRadius);
  for (const auto& s : kLines) best = std::min(best, distance_to_segment(p, s));
  return best;
}

}  // namespace ssl::agent
