#pragma once
// Ground truth of one match from the monitor stream (training only: the players' observations
// never see it): where each robot of the match and the ball are, and the centralized critic's
// input built from them (envs.md 3.6: positions / 10, x clipped to ±1.5, y to ±1).
#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

#include "server_bridge/net/monitor_state.hpp"

namespace ssl::gym {

struct RobotKey {
  server_bridge::Side side = server_bridge::Side::kLeft;
  int unum = 1;
};

struct FieldTruth {
  std::optional<Eigen::Vector2d> ball;
  std::vector<std::optional<Eigen::Vector2d>> robots;  // in the order of the keys asked for
  std::vector<double> uprightness;                     // 1 upright, 0 lying

  bool complete() const;
};

FieldTruth field_truth(const server_bridge::GroundTruth& truth, std::span<const RobotKey> keys);

// Every robot's (x, y), then the ball's when `ball_after` robots have been written (the
// original's order: the learners, the ball, then the opponent), normalised and clipped.
// Unknown positions are 0. out.size() must be 2 * (robots + 1).
void central_features(const FieldTruth& t, int ball_after, std::span<float> out);

// Whether a ball position is outside the field lines (protocol.md: 30 x 20 m).
bool ball_out_of_field(const Eigen::Vector2d& ball, double half_length_m = 15.0, double half_width_m = 10.0);

}  // namespace ssl::gym
