#include "server_bridge/standin/sense/vision_sensor.hpp"

#include <cmath>

#include "server_bridge/standin/sense/field_markings.hpp"

namespace ssl::standin {
namespace {

using server_bridge::Polar;

// Team-mirrored ground truth: SoccerBase::FlipView turns the right team's view by 180 degrees.
Eigen::Vector3d flip_for(server_bridge::Side side, const Eigen::Vector3d& v) {
  return side == server_bridge::Side::kRight ? Eigen::Vector3d(-v.x(), -v.y(), v.z()) : v;
}

class Sensor {
 public:
  Sensor(const Camera& camera, const VisionOptions& options, std::mt19937_64& rng)
      : camera_(camera), options_(options), rng_(rng), world_to_camera_(camera.pose.inverse()) {}

  // A point object (flag, post, ball, body part). The server drops it by its true distance and
  // reports distance and angles of the position shifted by the calibration error
  // (DynamicAxisPercept).
  std::optional<Polar> object(const Eigen::Vector3d& world) {
    const Eigen::Vector3d local = to_camera(world);
    if (local.norm() <= options_.cone.min_distance_m) return std::nullopt;
    Polar p = to_polar(local + calibration());
    if (!in_view_angles(p, options_.cone)) return std::nullopt;
    add_noise(p);
    return p;
  }

  std::optional<server_bridge::SeenLine> line(const FieldSegment& s) {
    const Eigen::Vector3d a = to_camera(s.begin_m) + calibration();
    const Eigen::Vector3d b = to_camera(s.end_m) + calibration();
    const auto clipped = clip_segment_to_view(a, b, options_.cone);
    if (!clipped) return std::nullopt;
    server_bridge::SeenLine seen{to_polar(clipped->first), to_polar(clipped->second)};
    add_noise(seen.a);
    add_noise(seen.b);
    return seen;
  }

 private:
  Eigen::Vector3d to_camera(const Eigen::Vector3d& world) const { return world_to_camera_ * world; }
  Eigen::Vector3d calibration() const {
    return options_.noise.enabled ? camera_.calibration_offset_m : Eigen::Vector3d::Zero();
  }
  void add_noise(Polar& p) {
    const VisionNoise& n = options_.noise;
    if (!n.enabled) return;
    p.distance_m += std::normal_distribution<double>(0.0, n.distance_sigma)(rng_) * p.distance_m / 100.0;
    p.horizontal_rad += std::normal_distribution<double>(0.0, n.horizontal_sigma_rad)(rng_);
    p.vertical_rad += std::normal_distribution<double>(0.0, n.vertical_sigma_rad)(rng_);
  }

  const Camera& camera_;
  const VisionOptions& options_;
  std::mt19937_64& rng_;
  Eigen::Isometry3d world_to_camera_;
};

}  // namespace

Eigen::Vector3d draw_calibration_offset(const VisionNoise& noise, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-noise.calibration_abs_m, noise.calibration_abs_m);
  const double x = u(rng);
  const double y = u(rng);
  const double z = u(rng);
  return {x, y, z};
}

VisionSense sense_vision(const Camera& camera, const VisionWorld& world, const VisionOptions& options,
                         std::mt19937_64& rng) {
  Sensor sensor(camera, options, rng);
  VisionSense v;
  const auto& landmarks = landmark_positions();
  for (std::size_t i = 0; i < landmarks.size(); ++i) v.landmarks[i] = sensor.object(landmarks[i]);
  v.ball = sensor.object(world.ball_m);

  for (const VisibleRobot& robot : world.robots) {
    if (robot.team.empty()) continue;
    server_bridge::SeenPlayer seen{robot.team, robot.unum, {}};
    bool any = false;
    for (std::size_t k = 0; k < server_bridge::kSeenPartCount; ++k) {
      if (!robot.parts_m[k]) continue;
      seen.parts[k] = sensor.object(*robot.parts_m[k]);
      any = any || seen.parts[k].has_value();
    }
    // An agent with no visible part gets no P entry (AddSense returns on an empty list).
    if (any) v.players.push_back(std::move(seen));
  }

  if (options.sense_my_position) v.my_position_m = flip_for(camera.side, camera.pose.translation());
  if (options.sense_my_orientation) {
    // The camera's forward axis (+y), mirrored, as a heading: 0 faces the opponent goal.
    const Eigen::Vector3d forward = flip_for(camera.side, camera.pose.linear().col(1));
    v.my_orientation_rad = std::atan2(forward.y(), forward.x());
  }
  if (options.sense_ball_position) v.ball_position_m = flip_for(camera.side, world.ball_m);

  if (options.sense_lines) {
    for (const FieldSegment& s : field_segments()) {
      if (auto seen = sensor.line(s)) v.lines.push_back(*seen);
    }
  }
  return v;
}

}  // namespace ssl::standin
