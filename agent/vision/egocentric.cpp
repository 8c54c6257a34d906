#include "agent/vision/egocentric.hpp"

#include <cmath>

namespace ssl::agent {

Eigen::Vector3d polar_to_camera(const server_bridge::Polar& p) {
  const double c = std::cos(p.vertical_rad);
  return p.distance_m * Eigen::Vector3d(-std::sin(p.horizontal_rad) * c, std::cos(p.horizontal_rad) * c,
                                        std::sin(p.vertical_rad));
}

server_bridge::Polar camera_to_polar(const Eigen::Vector3d& v) {
  const double d = v.norm();
  server_bridge::Polar p;
  p.distance_m = d;
  // The server takes atan2 in the local frame and subtracts 90 deg, forward being +y.
  p.horizontal_rad = std::atan2(-v.x(), v.y());
  p.vertical_rad = d > 0 ? std::asin(v.z() / d) : 0;
  return p;
}

Eigen::Vector3d ViewGeometry::egocentric(const server_bridge::Polar& p) const {
  return torso_to_egocentric(level * (camera_in_torso * polar_to_camera(p)));
}

server_bridge::Polar ViewGeometry::polar(const Eigen::Vector3d& egocentric_point) const {
  const Eigen::Vector3d torso = level.transpose() * egocentric_to_torso(egocentric_point);
  return camera_to_polar(camera_in_torso.inverse() * torso);
}

}  // namespace ssl::agent
