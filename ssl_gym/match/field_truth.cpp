#include "ssl_gym/match/field_truth.hpp"

#include <algorithm>
#include <cmath>

namespace ssl::gym {

bool FieldTruth::complete() const {
  return ball && std::all_of(robots.begin(), robots.end(), [](const auto& r) { return r.has_value(); });
}

FieldTruth field_truth(const server_bridge::GroundTruth& truth, std::span<const RobotKey> keys) {
  FieldTruth t;
  if (truth.ball_m) t.ball = truth.ball_m->head<2>();
  t.robots.assign(keys.size(), std::nullopt);
  t.uprightness.assign(keys.size(), 0.0);
  for (const auto& r : truth.robots) {
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (r.side == keys[k].side && r.unum == keys[k].unum) {
        t.robots[k] = r.torso_m.head<2>();
        t.uprightness[k] = r.uprightness;
      }
    }
  }
  return t;
}

void central_features(const FieldTruth& t, int ball_after, std::span<float> out) {
  std::size_t at = 0;
  auto put = [&](const std::optional<Eigen::Vector2d>& p) {
    const Eigen::Vector2d v = p ? Eigen::Vector2d(*p / 10.0) : Eigen::Vector2d::Zero();
    out[at++] = static_cast<float>(std::clamp(v.x(), -1.5, 1.5));
    out[at++] = static_cast<float>(std::clamp(v.y(), -1.0, 1.0));
  };
  for (std::size_t k = 0; k < t.robots.size(); ++k) {
    if (static_cast<int>(k) == ball_after) put(t.ball);
    put(t.robots[k]);
  }
  if (ball_after >= static_cast<int>(t.robots.size())) put(t.ball);
}

bool ball_out_of_field(const Eigen::Vector2d& ball, double half_length_m, double half_width_m) {
  return std::abs(ball.x()) > half_length_m || std::abs(ball.y()) > half_width_m;
}

}  // namespace ssl::gym
