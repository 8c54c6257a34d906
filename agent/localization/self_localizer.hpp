#pragma once
// Self localization in the team-mirrored field frame: a particle filter (Monte Carlo
// localization) fed with odometry every cycle and with flags, goal posts and line points on
// vision cycles (every third, protocol.md 4). A particle filter rather than an EKF because the
// field is symmetric for lines and a kidnap (beam, referee repositioning, protocol.md 13.7) must
// be recovered from: when the observations stop fitting the particles (their mean likelihood
// collapses), the filter re-initialises around the pose the landmarks give on their own
// (sensor resetting).
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "agent/field/pose2.hpp"
#include "agent/localization/field_sightings.hpp"

namespace ssl::agent {

struct SelfLocalizerParams {
  int particles = 200;
  // Odometry noise per predict: a floor plus a fraction of the motion.
  double odo_xy_sigma_m = 0.004;
  double odo_xy_fraction = 0.1;
  double odo_heading_sigma_rad = 0.002;
  double odo_heading_fraction = 0.1;
  // Observation models: sigma = base + per_m * distance.
  double landmark_range_sigma_m = 0.05;
  double landmark_range_sigma_per_m = 0.03;
  double landmark_bearing_sigma_rad = 0.035;
  double line_sigma_m = 0.06;
  double line_sigma_per_m = 0.03;
  int max_line_points = 24;
  double outlier_floor = 1e-3;  // a sighting never multiplies a weight by less than this
  // Kidnap: the per-observation mean likelihood under this, for this many vision frames.
  double kidnap_quality = 0.08;
  int kidnap_frames = 2;
  // Spread of a re-initialisation around a landmark pose.
  double reset_xy_sigma_m = 0.15;
  double reset_heading_sigma_rad = 0.06;
  std::uint64_t seed = 1;
};

struct PoseEstimate {
  Pose2 pose;
  Eigen::Vector2d position_sigma_m = Eigen::Vector2d::Constant(10);
  double heading_sigma_rad = 3;
  bool valid = false;        // initialised from sightings at least once
  double quality = 0;        // mean per-sighting likelihood of the last vision frame, 0..1
  int resets = 0;            // re-initialisations so far (first fix and kidnaps)
};

class SelfLocalizer {
 public:
  explicit SelfLocalizer(SelfLocalizerParams params = {});

  // Motion since the last call in the robot's own frame (x forward, y left, heading change).
  void predict(const Pose2& odometry_delta);
  // One See's sightings.
  void correct(const FieldSightings& sightings);

  // Known placement (e.g. the behaviour beamed the robot): particles around `pose`.
  void reset_to(const Pose2& pose, double xy_sigma_m, double heading_sigma_rad);
  // Lost: particles all over the team frame.
  void reset_uniform();

  const PoseEstimate& estimate() const { return estimate_; }

  struct Particle {
    Pose2 pose;
    double weight = 1;
  };
  const std::vector<Particle>& particles() const { return particles_; }

 private:
  // The log-likelihoods of one pose: of the landmarks and of the line points.
  struct LogLikelihood {
    double landmarks = 0, lines = 0;
  };
  LogLikelihood log_likelihood(const Pose2& pose, const FieldSightings& s) const;
  // The fit of one See to the particles: of all sightings and of the landmarks alone.
  struct Quality {
    double all = 0, landmarks = 1;
  };
  Quality weigh(const FieldSightings& s);  // multiplies in the likelihoods
  void resample();
  void update_estimate();

  SelfLocalizerParams params_;
  std::vector<Particle> particles_;
  std::vector<Particle> scratch_;
  std::vector<double> log_w_, log_landmarks_;
  std::mt19937_64 rng_;
  PoseEstimate estimate_;
  int low_quality_frames_ = 0;
};

}  // namespace ssl::agent
