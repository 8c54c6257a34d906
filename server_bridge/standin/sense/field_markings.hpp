#pragma once
// What the camera can see of the field itself: the corner flags and goal posts (by their global
// names) and the field-line segments, in world coordinates (protocol.md 5.1, 8). Immutable.
#include <Eigen/Core>

#include <array>
#include <span>

#include "server_bridge/percept/percept.hpp"

namespace ssl::standin {

struct FieldSegment {
  Eigen::Vector3d begin_m;
  Eigen::Vector3d end_m;
};

// Indexed by server_bridge::Landmark: corner flags on the ground, goal posts at their top (z 0.8).
const std::array<Eigen::Vector3d, server_bridge::kLandmarkCount>& landmark_positions();

// The halfway line, the goal lines, the sidelines, the 6 penalty-box segments and the centre
// circle as 10 chords, in the order the real server lists them (see field_markings.cpp).
std::span<const FieldSegment> field_segments();

inline constexpr std::size_t kCentreCircleChords = 10;

}  // namespace ssl::standin
