#pragma once
// The soccer field as the agent knows it (protocol.md 5.1 and 8): landmark positions, field
// lines and goal geometry, all in the global frame of the server (left team's goal at x = -15).
// The agent works in its team-mirrored frame; `mirror_for` turns global facts into it. Flag
// names are global for both teams (protocol.md 5.1), so a right-team agent mirrors them.
#include <Eigen/Core>

#include <array>
#include <span>

#include "server_bridge/percept/percept.hpp"

namespace ssl::agent {

inline constexpr double kFieldLength = 30.0;
inline constexpr double kFieldWidth = 20.0;
inline constexpr double kGoalWidth = 2.1;
inline constexpr double kGoalHeight = 0.8;
inline constexpr double kPenaltyLength = 1.8;
inline constexpr double kPenaltyWidth = 6.0;
inline constexpr double kCentreCircleRadius = 2.0;
inline constexpr double kBallRadius = 0.042;

// Global position of a landmark: corner flags on the ground, goal posts at their top (z 0.8).
Eigen::Vector3d landmark_global(server_bridge::Landmark l);

// A global fact in the frame of a team: the right team sees the field turned by 180 degrees.
inline Eigen::Vector2d mirror_for(server_bridge::Side side, const Eigen::Vector2d& global) {
  return side == server_bridge::Side::kRight ? Eigen::Vector2d(-global) : global;
}
inline Eigen::Vector3d mirror_for(server_bridge::Side side, const Eigen::Vector3d& global) {
  return side == server_bridge::Side::kRight ? Eigen::Vector3d(-global.x(), -global.y(), global.z()) : global;
}

// Landmark position in the team's frame (x towards the opponent goal).
inline Eigen::Vector3d landmark_for(server_bridge::Side side, server_bridge::Landmark l) {
  return mirror_for(side, landmark_global(l));
}

struct LineSegment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

// The straight lines drawn on the field: 4 boundary lines, the halfway line and the 6 penalty
// box segments. The field is symmetric, so the same set holds in both teams' frames.
std::span<const LineSegment> field_lines();

// Distance of a ground point from the nearest drawn line, the centre circle included (its
// chords, protocol.md 5.1, lie within a few mm of the circle).
double distance_to_nearest_line(const Eigen::Vector2d& p);

}  // namespace ssl::agent
