#pragma once
// A See as the real server would send it for a robot at a known global pose: every landmark,
// the ball, other players' parts and the visible pieces of the field lines, in the camera's
// polar coordinates, cut to the 120 x 120 deg view cone, and, on request, with the sheet's noise
// model (protocol.md 5.1): distance error N(0, 0.0965) x d / 100, angle errors N(0, 0.1225 deg)
// and N(0, 0.1480 deg), a fixed calibration offset U(-0.005, 0.005) m per axis in the camera
// frame, and rounding to 0.01 (degrees and metres as printed).
#include <Eigen/Core>

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "agent/field/pose2.hpp"
#include "agent/vision/egocentric.hpp"
#include "server_bridge/percept/percept.hpp"

namespace ssl::agent::testing {

struct SyntheticRobot {
  Pose2 global;                  // torso centre over the ground and heading, server's global frame
  double torso_height_m = 0.385; // type 0 standing (fixtures README)
  ViewGeometry view;             // camera in the torso, torso tilt
};

struct SyntheticPlayer {
  std::string team;
  int unum = 0;
  Eigen::Vector2d global = Eigen::Vector2d::Zero();
  double head_height_m = 0.54;
};

class SyntheticVision {
 public:
  SyntheticVision(bool noise, std::uint64_t seed);

  server_bridge::VisionPercept see(const SyntheticRobot& robot, const std::optional<Eigen::Vector3d>& ball_global,
                                   const std::vector<SyntheticPlayer>& players = {});
  // The polar sighting of one global point, or nullopt outside the view cone.
  std::optional<server_bridge::Polar> sight(const SyntheticRobot& robot, const Eigen::Vector3d& global);

 private:
  std::optional<server_bridge::Polar> exact(const SyntheticRobot& robot, const Eigen::Vector3d& global) const;
  server_bridge::Polar noisy(server_bridge::Polar p);

  bool noise_;
  std::mt19937_64 rng_;
  Eigen::Vector3d calibration_ = Eigen::Vector3d::Zero();
};

}  // namespace ssl::agent::testing
