#include "synthetic_vision.hpp"

#include <cmath>
#include <numbers>

#include "agent/field/field_geometry.hpp"

namespace ssl::agent::testing {

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kHalfCone = 60 * kDeg;

double round_to(double v, double step) { return std::round(v / step) * step; }

}  // namespace

SyntheticVision::SyntheticVision(bool noise, std::uint64_t seed) : noise_(noise), rng_(seed) {
  if (noise_) {
    std::uniform_real_distribution<double> u(-0.005, 0.005);
    calibration_ = {u(rng_), u(rng_), u(rng_)};
  }
}

std::optional<server_bridge::Polar> SyntheticVision::exact(const SyntheticRobot& r, const Eigen::Vector3d& g) const {
  const Eigen::Vector2d rel = r.global.to_relative(g.head<2>());
  const Eigen::Vector3d ego(rel.x(), rel.y(), g.z() - r.torso_height_m);
  const Eigen::Vector3d torso = r.view.level.transpose() * egocentric_to_torso(ego);
  const Eigen::Vector3d camera = r.view.camera_in_torso.inverse() * torso + calibration_;
  const auto p = camera_to_polar(camera);
  if (p.distance_m < 0.1 || std::abs(p.horizontal_rad) > kHalfCone || std::abs(p.vertical_rad) > kHalfCone) {
    return std::nullopt;
  }
  return p;
}

server_bridge::Polar SyntheticVision::noisy(server_bridge::Polar p) {
  if (noise_) {
    std::normal_distribution<double> nd(0, 0.0965);
    std::normal_distribution<double> nh(0, 0.1225 * kDeg);
    std::normal_distribution<double> nv(0, 0.1480 * kDeg);
    p.distance_m += nd(rng_) * p.distance_m / 100;
    p.horizontal_rad += nh(rng_);
    p.vertical_rad += nv(rng_);
  }
  p.distance_m = round_to(p.distance_m, 0.01);
  p.horizontal_rad = round_to(p.horizontal_rad / kDeg, 0.01) * kDeg;
  p.vertical_rad = round_to(p.vertical_rad / kDeg, 0.01) * kDeg;
  return p;
}

std::optional<server_bridge::Polar> SyntheticVision::sight(const SyntheticRobot& r, const Eigen::Vector3d& g) {
  auto p = exact(r, g);
  if (!p) return std::nullopt;
  return noisy(*p);
}

server_bridge::VisionPercept SyntheticVision::see(const SyntheticRobot& r, const std::optional<Eigen::Vector3d>& ball,
                                                  const std::vector<SyntheticPlayer>& players) {
  server_bridge::VisionPercept v;
  for (std::size_t i = 0; i < server_bridge::kLandmarkCount; ++i) {
    v.landmarks[i] = sight(r, landmark_global(static_cast<server_bridge::Landmark>(i)));
  }
  if (ball) v.ball = sight(r, *ball);
  for (const auto& pl : players) {
    server_bridge::SeenPlayer s;
    s.team = pl.team;
    s.unum = pl.unum;
    s.parts[static_cast<std::size_t>(server_bridge::SeenPart::kHead)] =
        sight(r, {pl.global.x(), pl.global.y(), pl.head_height_m});
    s.parts[static_cast<std::size_t>(server_bridge::SeenPart::kRFoot)] = sight(r, {pl.global.x(), pl.global.y(), 0.02});
    bool any = false;
    for (const auto& part : s.parts) any = any || part.has_value();
    if (any) v.players.push_back(s);
  }
  // Lines: the visible stretch of each straight line and of each centre-circle chord, found by
  // sampling (a straight piece meets the convex view cone in one interval).
  std::vector<LineSegment> segments(field_lines().begin(), field_lines().end());
  constexpr int kChords = 20;
  for (int i = 0; i < kChords; ++i) {
    const double a0 = 2 * std::numbers::pi * i / kChords, a1 = 2 * std::numbers::pi * (i + 1) / kChords;
    segments.push_back({kCentreCircleRadius * Eigen::Vector2d(std::cos(a0), std::sin(a0)),
                        kCentreCircleRadius * Eigen::Vector2d(std::cos(a1), std::sin(a1))});
  }
  for (const auto& s : segments) {
    constexpr int kSamples = 300;
    std::optional<server_bridge::Polar> first, last;
    for (int k = 0; k <= kSamples; ++k) {
      const Eigen::Vector2d q = s.a + (s.b - s.a) * (static_cast<double>(k) / kSamples);
      const auto p = exact(r, {q.x(), q.y(), 0});
      if (!p) continue;
      if (!first) first = p;
      last = p;
    }
    if (first && last && (polar_to_camera(*first) - polar_to_camera(*last)).norm() > 0.01) {
      v.lines.push_back({noisy(*first), noisy(*last)});
    }
  }
  return v;
}

}  // namespace ssl::agent::testing
