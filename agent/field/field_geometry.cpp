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

}  // namespace

std::span<const LineSegment> field_lines() { return kLines; }

double distance_to_nearest_line(const Eigen::Vector2d& p) {
  // Every straight line is axis-aligned, so a segment's squared distance needs no division
  // (this runs for every particle and line point, self_localizer.cpp).
  double best2 = 1e300;
  for (const auto& s : kLines) {
    const double lo_x = std::min(s.a.x(), s.b.x()), hi_x = std::max(s.a.x(), s.b.x());
    const double lo_y = std::min(s.a.y(), s.b.y()), hi_y = std::max(s.a.y(), s.b.y());
    const double dx = std::max({lo_x - p.x(), 0.0, p.x() - hi_x});
    const double dy = std::max({lo_y - p.y(), 0.0, p.y() - hi_y});
    best2 = std::min(best2, dx * dx + dy * dy);
  }
  return std::min(std::sqrt(best2), std::abs(p.norm() - kCentreCircleRadius));
}

}  // namespace ssl::agent
