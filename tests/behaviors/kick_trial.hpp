#pragma once
// One kick on the in-process stand-in, judged by ground truth (tests and benchmarks): the robot
// stands at `start` facing `heading_rad` and looks for two seconds, then kicks toward a target
// `target_m` from the ball at (-3, 0) in the direction `target_rad`, for at most `max_cycles`,
// with the shipped skills (or SSL_SKILLS_DIR's) unless `params` is given.
// SSL_DEBUG_KICK=1 prints what the robot believes, and the truth, every half second.
#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "behaviors/skills/kick_to.hpp"
#include "solo_robot.hpp"

namespace ssl::behaviors::testing {

struct KickTrial {
  double distance_m = 0;     // how far the ball ended up from where it lay
  double direction_rad = 0;  // its error from the target's direction
  double time_s = 0;         // from the decision to the kick's end (or the time limit)
  bool kicked = false, fell = false;
  KickTo::PhaseCycles phases;
  int placements_refused = 0;  // stops whose placement was judged off
  // Where the ball lay when the kick motion started, relative to the torso (forward, left): by
  // ground truth, and as the robot believed it, which the kick's placement was judged on.
  std::optional<Eigen::Vector2d> placed_truth, placed_belief;
};

inline const Eigen::Vector2d kKickTrialBall(-3.0, 0.0);

inline KickTrial kick_trial(int type, const Eigen::Vector2d& start, double heading_rad, double target_m,
                            double target_rad, int max_cycles, const SkillParams* params = nullptr) {
  const Eigen::Vector2d& ball0 = kKickTrialBall;
  const Eigen::Vector2d target =
      ball0 + target_m * Eigen::Vector2d(std::cos(target_rad), std::sin(target_rad));
  auto decide = [](agent::Decision d) { return [d](const agent::WorldState&) { return d; }; };
  SoloRobot robot(type, decide(agent::Decision::stand()), quiet_sim(), {}, params);
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot.place(start.x(), start.y(), heading_rad);
  robot.trainer(server_bridge::trainer::ball_position({ball0.x(), ball0.y(), 0.042}));
  robot.run(100);  // stand and look: the ball filter and self localization settle
  robot.player().set_decider(decide(agent::Decision::kick_to(target, 0.5)));
  const bool debug = std::getenv("SSL_DEBUG_KICK") != nullptr;
  KickTrial r;
  for (int i = 0; i < max_cycles; ++i) {
    robot.cycle();
    r.time_s = 0.02 * (i + 1);
    const auto& w = robot.player().world();
    const auto& reg = robot.player().registry();
    if (debug && i % 25 == 0) {
      const auto t = robot.truth();
      std::printf(
          "  %5.2f s: %s self %.2f %.2f %.2f (truth %.2f %.2f %.2f) ball %.2f %.2f rel %.2f %.2f fall %d\n",
          0.02 * i, std::string(reg.find(reg.current())->name()).c_str(), w.self.pose.position.x(),
          w.self.pose.position.y(), w.self.pose.heading_rad, t.torso_m.x(), t.torso_m.y(), t.heading_rad,
          w.ball.position.x(), w.ball.position.y(), w.ball.relative.x(), w.ball.relative.y(),
          static_cast<int>(w.self.fall));
    }
    if (agent::is_fallen(w.self.fall)) r.fell = true;
    if (!r.placed_truth) {
      const auto* kick = dynamic_cast<const KickTo*>(reg.find(agent::BehaviourId::kKickTo));
      if (kick && kick->kicks_started() > 0) {
        const auto t = robot.truth();
        if (const auto b = robot.ball_truth()) {
          const Eigen::Vector3d rel = t.torso_rotation.transpose() * (*b - t.torso_m);  // x right, y forward
          r.placed_truth = Eigen::Vector2d(rel.y(), -rel.x());
          r.placed_belief = w.ball.relative;
        }
      }
    }
    if (reg.current() == agent::BehaviourId::kKickTo && reg.status() == Status::kDone) {
      r.kicked = true;
      break;
    }
  }
  if (const auto* k =
          dynamic_cast<const KickTo*>(robot.player().registry().find(agent::BehaviourId::kKickTo))) {
    r.phases = k->phase_cycles();
    r.placements_refused = k->placements_refused();
  }
  robot.player().set_decider(decide(agent::Decision::stand()));
  robot.run(150);  // the ball rolls out
  const auto b = robot.ball_truth();
  const Eigen::Vector2d d = Eigen::Vector2d(b->x(), b->y()) - ball0;
  r.distance_m = d.norm();
  r.direction_rad = agent::wrap_angle(std::atan2(d.y(), d.x()) - target_rad);
  return r;
}

// Where a game leaves a player before a kick, drawn from `rng`: 0.6 m to `max_distance_m` from
// the ball at any bearing, facing it to within half a radian, toward a target in any direction.
struct KickStart {
  double distance_m, bearing_rad, heading_offset_rad, target_rad;
};
inline KickStart draw_kick_start(std::mt19937& rng, double max_distance_m) {
  std::uniform_real_distribution<double> dist(0.6, max_distance_m),
      angle(-std::numbers::pi, std::numbers::pi), off(-0.5, 0.5);
  KickStart s{};  // drawn one after another, in this order
  s.distance_m = dist(rng);
  s.bearing_rad = angle(rng);
  s.heading_offset_rad = off(rng);
  s.target_rad = angle(rng);
  return s;
}

// The same kick from `distance_m` away at `bearing_rad` round the ball, facing it but for
// `heading_offset_rad` (where a game leaves a player; bench_kick_approach, tune_kick).
inline KickTrial kick_trial_round_the_ball(int type, double distance_m, double bearing_rad,
                                           double heading_offset_rad, double target_m, double target_rad,
                                           int max_cycles, const SkillParams* params = nullptr) {
  const Eigen::Vector2d start =
      kKickTrialBall + distance_m * Eigen::Vector2d(std::cos(bearing_rad), std::sin(bearing_rad));
  const double facing =
      std::atan2(kKickTrialBall.y() - start.y(), kKickTrialBall.x() - start.x()) + heading_offset_rad;
  return kick_trial(type, start, facing, target_m, target_rad, max_cycles, params);
}

}  // namespace ssl::behaviors::testing
