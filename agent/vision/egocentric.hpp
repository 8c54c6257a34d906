#pragma once
// Seen objects in the robot's levelled egocentric frame. Vision is polar in the camera (head)
// frame (protocol.md 5.1: distance, horizontal angle positive to the left, vertical angle
// positive up; the NAO's local forward is +y). The camera pose in the torso frame comes from the
// kinematics and the torso tilt from the IMU filter; together they give each seen point
// relative to the torso centre in a frame with x forward, y left and z up, aligned with the
// robot's heading and level with the ground, where a field pose turns it into a field point.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "server_bridge/percept/percept.hpp"

namespace ssl::agent {

// Camera-frame vector (x right, y forward, z up) of a polar sighting, and back.
Eigen::Vector3d polar_to_camera(const server_bridge::Polar& p);
server_bridge::Polar camera_to_polar(const Eigen::Vector3d& v);

// How the camera looks at the world this cycle.
struct ViewGeometry {
  Eigen::Isometry3d camera_in_torso = Eigen::Isometry3d::Identity();  // forward kinematics
  Eigen::Matrix3d level = Eigen::Matrix3d::Identity();                 // TorsoTilt::level_rotation

  // Point relative to the torso centre: x forward, y left, z up (levelled).
  Eigen::Vector3d egocentric(const server_bridge::Polar& p) const;
  // The inverse, for generating sightings: a levelled egocentric point as the camera sees it.
  server_bridge::Polar polar(const Eigen::Vector3d& egocentric_point) const;
};

// The torso frame (x right, y forward) against the egocentric frame (x forward, y left).
inline Eigen::Vector3d torso_to_egocentric(const Eigen::Vector3d& t) { return {t.y(), -t.x(), t.z()}; }
inline Eigen::Vector3d egocentric_to_torso(const Eigen::Vector3d& e) { return {-e.y(), e.x(), e.z()}; }

}  // namespace ssl::agent
