#include "agent/decision/observation.hpp"

#include <algorithm>
#include <cmath>

#include "agent/field/field_geometry.hpp"

namespace ssl::agent {

namespace {

constexpr double kXScale = kFieldLength / 2;
constexpr double kYScale = kFieldWidth / 2;
constexpr double kDistanceScale = kFieldLength;
constexpr double kSpeedScale = 5.0;

bool our_set_piece(TeamPlayMode m) {
  switch (m) {
    case TeamPlayMode::kOurKickOff: case TeamPlayMode::kOurKickIn: case TeamPlayMode::kOurCornerKick:
    case TeamPlayMode::kOurGoalKick: case TeamPlayMode::kOurFreeKick: case TeamPlayMode::kOurDirectFreeKick:
    case TeamPlayMode::kOurPass: case TeamPlayMode::kTheirOffside:
      return true;
    default:
      return false;
  }
}

bool their_set_piece(TeamPlayMode m) {
  switch (m) {
    case TeamPlayMode::kTheirKickOff: case TeamPlayMode::kTheirKickIn: case TeamPlayMode::kTheirCornerKick:
    case TeamPlayMode::kTheirGoalKick: case TeamPlayMode::kTheirFreeKick: case TeamPlayMode::kTheirDirectFreeKick:
    case TeamPlayMode::kTheirPass: case TeamPlayMode::kOurOffside:
      return true;
    default:
      return false;
  }
}

struct Writer {
  std::vector<float>& out;
  void put(double v) { out.push_back(static_cast<float>(v)); }
};

}  // namespace

Observation build_observation(const WorldState& w, ObservationParams params) {
  Observation o;
  o.features.reserve(kObservationSize);
  Writer f{o.features};
  const double now = w.game.game_time_s;
  auto confidence = [&](double last_s) {
    return last_s < 0 ? 0.0 : std::exp(-std::max(0.0, now - last_s) / params.confidence_time_s);
  };
  const Eigen::Vector2d ball = w.ball.position;
  const Pose2& me = w.self.pose;
  f.put(me.position.x() / kXScale);
  f.put(me.position.y() / kYScale);
  f.put(std::cos(me.heading_rad));
  f.put(std::sin(me.heading_rad));
  f.put((ball - me.position).norm() / kDistanceScale);
  f.put(is_fallen(w.self.fall) ? 1 : 0);

  f.put(ball.x() / kXScale);
  f.put(ball.y() / kYScale);
  f.put(w.ball.velocity.x() / kSpeedScale);
  f.put(w.ball.velocity.y() / kSpeedScale);
  f.put(w.ball.rest_position.x() / kXScale);
  f.put(w.ball.rest_position.y() / kYScale);
  f.put(w.ball.known ? std::max(confidence(w.ball.last_seen_s), 0.1) : 0.0);

  f.put(w.game.team_play_mode == TeamPlayMode::kPlayOn ? 1 : 0);
  f.put(our_set_piece(w.game.team_play_mode) ? 1 : 0);
  f.put(their_set_piece(w.game.team_play_mode) ? 1 : 0);
  f.put(std::clamp(w.game.our_score - w.game.their_score, -5, 5) / 5.0);

  auto player = [&](const PlayerEstimate& p) {
    if (!p.known()) {
      for (int i = 0; i < 4; ++i) f.put(0);
      return;
    }
    f.put(p.position.x() / kXScale);
    f.put(p.position.y() / kYScale);
    f.put((ball - p.position).norm() / kDistanceScale);
    f.put(confidence(p.last_update_s));
  };
  for (int u = 1; u <= kTeamSize; ++u) {
    if (u == std::max(w.game.unum, 1)) continue;  // self is first; before the unum is known slot 1 is skipped
    player(w.teammates[static_cast<std::size_t>(u - 1)]);
  }
  for (const auto& p : w.opponents) player(p);
  return o;
}

const std::vector<std::string>& observation_feature_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"self_x", "self_y", "self_cos_heading", "self_sin_heading", "self_ball_distance",
                               "self_fallen", "ball_x", "ball_y", "ball_vx", "ball_vy", "ball_rest_x", "ball_rest_y",
                               "ball_confidence", "play_on", "our_set_piece", "their_set_piece", "score_difference"};
    for (int i = 1; i <= kTeamSize - 1; ++i) {
      for (const char* s : {"_x", "_y", "_ball_distance", "_confidence"}) n.push_back("mate" + std::to_string(i) + s);
    }
    for (int i = 1; i <= kTeamSize; ++i) {
      for (const char* s : {"_x", "_y", "_ball_distance", "_confidence"}) n.push_back("opp" + std::to_string(i) + s);
    }
    return n;
  }();
  return names;
}

}  // namespace ssl::agent
