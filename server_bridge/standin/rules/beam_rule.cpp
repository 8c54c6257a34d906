#include "server_bridge/standin/rules/beam_rule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "server_bridge/standin/rules/referee.hpp"

namespace ssl::standin {

double team_yaw_offset_rad(server_bridge::Side side) {
  return (side == server_bridge::Side::kRight ? 90.0 : -90.0) * std::numbers::pi / 180.0;
}

std::optional<BeamPlacement> beam_placement(const BeamRequest& request, server_bridge::Side side,
                                            server_bridge::PlayMode mode, const RuleParams& params,
                                            std::mt19937_64& rng) {
  if (!beam_allowed(mode) || side == server_bridge::Side::kUnknown) return std::nullopt;
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  // The noise is added first, then the result is clamped (BeamEffector order).
  double x = request.x_m + params.beam_noise_xy * noise(rng);
  double y = request.y_m + params.beam_noise_xy * noise(rng);
  const double rot_deg = request.rot_deg + params.beam_noise_angle_deg * noise(rng);
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(rot_deg)) return std::nullopt;
  if (!params.start_any_field_position) {
    x = std::clamp(x, -params.field_length / 2, 0.0);
    y = std::clamp(y, -params.field_width / 2, params.field_width / 2);
  }
  BeamPlacement out;
  out.torso_m = Eigen::Vector3d(x, y, params.agent_radius);
  if (side == server_bridge::Side::kRight) out.torso_m.head<2>() *= -1.0;  // FlipView
  out.yaw_rad = rot_deg * std::numbers::pi / 180.0 + team_yaw_offset_rad(side);
  return out;
}

}  // namespace ssl::standin
