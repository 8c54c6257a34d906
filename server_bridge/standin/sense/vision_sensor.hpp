#pragma once
// What one robot's camera sees in one cycle (protocol.md 5.1): flags and goal posts, the ball,
// every initialised robot's head, lower arms and feet (its own included: the server does not
// hide them), and the field lines clipped to the view. No occlusion. Pure apart from the RNG.
#include <Eigen/Geometry>

#include <array>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "server_bridge/percept/percept.hpp"
#include "server_bridge/percept/play_mode.hpp"
#include "server_bridge/standin/sense/sense_frame.hpp"
#include "server_bridge/standin/sense/view_geometry.hpp"

namespace ssl::standin {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

// RestrictedVisionPerceptor's defaults (SetNoiseParams(0.0965, 0.1225, 0.1480, 0.005)). In its
// code the 0.1480 generator is added to the horizontal angle (mTheta) and the 0.1225 one to the
// vertical angle (mPhi); protocol.md 5.1 lists them the other way round. The source wins here.
struct VisionNoise {
  bool enabled = true;                               // addNoise true in naoneckhead.rsg
  double distance_sigma = 0.0965;                    // d += N(0, sigma) * d / 100
  double horizontal_sigma_rad = 0.1480 * kDegToRad;  // h += N(0, sigma)
  double vertical_sigma_rad = 0.1225 * kDegToRad;    // v += N(0, sigma)
  double calibration_abs_m = 0.005;                  // per-axis constant offset, U(-a, a)
};

struct VisionOptions {
  ViewCone cone;
  VisionNoise noise;
  bool sense_lines = true;  // setSenseLine true
  // Ground-truth perceptors; false in naoneckhead.rsg, true in the trace captures.
  bool sense_my_position = false;
  bool sense_my_orientation = false;
  bool sense_ball_position = false;
};

// One robot as others see it, world positions of its seen parts (body centres).
struct VisibleRobot {
  std::string team;  // empty before init: the server lists no P entry for such a robot
  std::optional<int> unum;
  std::array<std::optional<Eigen::Vector3d>, server_bridge::kSeenPartCount> parts_m;
};

struct VisionWorld {
  Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  std::vector<VisibleRobot> robots;  // listed in this order
};

struct Camera {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // camera (head) frame to world
  server_bridge::Side side = server_bridge::Side::kLeft;   // mirrors the ground truth only
  Eigen::Vector3d calibration_offset_m = Eigen::Vector3d::Zero();  // camera frame, see below
};

// The robot's constant calibration error, drawn once when its camera is created. It is added
// to every relative position in the camera frame (protocol.md 5.1, fixed in 0.7.3).
Eigen::Vector3d draw_calibration_offset(const VisionNoise& noise, std::mt19937_64& rng);

// Noise-free polar values are rounded to 0.01 only by the writer. With noise disabled the RNG is
// not used.
VisionSense sense_vision(const Camera& camera, const VisionWorld& world, const VisionOptions& options,
                         std::mt19937_64& rng);

}  // namespace ssl::standin
