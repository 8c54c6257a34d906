#pragma once
// The camera's polar coordinates and its view cone (protocol.md 5.1). Points are in the camera
// frame of the NAO: +y forward, +x right, +z up.
#include <Eigen/Core>

#include <numbers>
#include <optional>
#include <utility>

#include "server_bridge/percept/percept.hpp"

namespace ssl::standin {

struct ViewCone {
  // setViewCones 120 120: visible while |h| <= 60 deg and |v| <= 60 deg.
  double half_horizontal_rad = std::numbers::pi / 3;
  double half_vertical_rad = std::numbers::pi / 3;
  double min_distance_m = 0.1;  // nearer objects are dropped
  // The real server clips lines on an image plane at this focal length, which also acts as
  // the near plane for segments reaching behind the camera (RestrictedVisionPerceptor).
  double near_plane_m = 0.1;
};

// Horizontal angle positive to the left with 0 straight ahead, vertical angle positive up.
server_bridge::Polar to_polar(const Eigen::Vector3d& p_camera);

// Inside the cone by its polar angles alone.
bool in_view_angles(const server_bridge::Polar& p, const ViewCone& cone);

// Inside the cone by its polar angles and not too near. Exactly on the edge counts as inside,
// as in the server's "> half cone" test.
bool in_view(const server_bridge::Polar& p, const ViewCone& cone);

// The part of a segment that the camera sees. If both end points are in view the segment is
// kept whole; otherwise it is clipped to the view pyramid (|x| <= y tan(h/2), |z| <= y tan(v/2),
// y >= near plane), which is how the server's SenseLine treats it; a segment cut at both ends
// comes out in the server's edge order (top, bottom, left, right). nullopt: nothing visible.
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> clip_segment_to_view(const Eigen::Vector3d& a,
                                                                                const Eigen::Vector3d& b,
                                                                                const ViewCone& cone);

}  // namespace ssl::standin
