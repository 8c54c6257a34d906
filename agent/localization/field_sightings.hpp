#pragma once
// What one See tells self localization: the flags and goal posts (whose field positions are
// known, protocol.md 5.1, mirrored for the right team) and points on the drawn lines, each
// relative to the robot on the ground plane (x forward, y left).
#include <Eigen/Core>

#include <vector>

#include "agent/vision/egocentric.hpp"
#include "server_bridge/percept/percept.hpp"

namespace ssl::agent {

struct LandmarkSighting {
  server_bridge::Landmark id{};
  Eigen::Vector2d field = Eigen::Vector2d::Zero();     // where it is, team frame
  Eigen::Vector2d relative = Eigen::Vector2d::Zero();  // where it was seen, robot frame
};

struct FieldSightings {
  std::vector<LandmarkSighting> landmarks;
  std::vector<Eigen::Vector2d> line_points;  // segment end points (on a line, clipped or not)

  bool empty() const { return landmarks.empty() && line_points.empty(); }
  void clear() { landmarks.clear(); line_points.clear(); }
};

// Fills `out` (cleared first) from a See.
void collect_field_sightings(const server_bridge::VisionPercept& vision, const ViewGeometry& view,
                             server_bridge::Side side, FieldSightings& out);

}  // namespace ssl::agent
