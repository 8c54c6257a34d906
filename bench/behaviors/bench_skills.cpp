// Measured figures of the skills on the in-process stand-in (ground truth from the trainer
// port): walk speeds per type, falls per minute while walking, get-up times, kick distance and
// direction error, localization error while walking, and think time per cycle. Prints a table;
// takes a minute or two.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <span>
#include <string_view>
#include <vector>

#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/player/think_time.hpp"
#include "fall_helpers.hpp"
#include "solo_robot.hpp"

namespace {

using namespace ssl;
using behaviors::testing::SoloRobot;
using agent::Decision;

behaviors::Decider constant(Decision d) {
  return [d](const agent::WorldState&) { return d; };
}

std::unique_ptr<SoloRobot> standing_robot(int type, double x = -8, double y = 0) {
  auto robot = std::make_unique<SoloRobot>(type, constant(Decision::stand()));
  robot->trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot->place(x, y, 0);
  robot->run(25);
  return robot;
}

// Drives the walk engine directly with a fixed command; returns ground-truth displacement in
// the start frame (forward, left) and the heading change, and counts falls.
struct WalkRun {
  double forward_m = 0, left_m = 0, turn_rad = 0;
  int falls = 0;
  double first_fall_s = -1;  // into the run, -1 when it did not fall
};

// Self-localization error (world model against ground truth) sampled while walking. The robot
// is placed by the trainer without telling the player, so each run starts with a kidnap; the
// first second (the recovery) is left out, and so are samples while the robot is down.
struct LocalizationErrors {
  std::vector<double> position_m, heading_rad;
};

// The q-quantile of the samples (1: the largest), -1 when there are none.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

WalkRun walk(int type, const behaviors::WalkCommand& cmd, double seconds, LocalizationErrors* loc = nullptr) {
  auto owner = standing_robot(type);
  SoloRobot& robot = *owner;
  const agent::ForwardKinematics fk(robot.player().model());
  behaviors::WalkEngine engine(fk, SoloRobot::params_for(type));
  const auto& params = SoloRobot::params_for(type);
  const auto start = robot.truth();
  WalkRun r;
  bool down = false;
  double heading = start.heading_rad, turned = 0;
  const int cycles = static_cast<int>(seconds / 0.02);
  behaviors::ControlHistory control;
  for (int i = 0; i < cycles; ++i) {
    // The action is made after the player has perceived the cycle, as the skills make it, with
    // the walk's controller, as the player uses it for the walk.
    robot.cycle_tracked([&] { return engine.step(cmd, 0.02, robot.player().world().self.tilt); },
                        params.walk_control, control);
    if (i % 10 == 0) {
      const auto& w = robot.player().world();
      const auto t = robot.truth();
      turned += agent::wrap_angle(t.heading_rad - heading);
      heading = t.heading_rad;
      const bool now_down = t.uprightness < 0.5;
      if (loc && i >= 50 && !now_down && !down) {
        loc->position_m.push_back((w.self.pose.position - t.torso_m.head<2>()).norm());
        loc->heading_rad.push_back(std::abs(agent::wrap_angle(w.self.pose.heading_rad - t.heading_rad)));
      }
      if (now_down && !down) {
        if (r.falls++ == 0) r.first_fall_s = 0.02 * i;
        // Stand it up again where it lies, so the run goes on.
        robot.trainer(server_bridge::trainer::agent_move(1, server_bridge::Side::kLeft,
                                                         {t.torso_m.x(), t.torso_m.y(), 0.4}, t.heading_rad));
        engine.reset();
        // It lands in whatever pose it fell in: a second of standing first, outside the walk's
        // time, so that the next fall counted is the gait's and not the landing's.
        for (int k = 0; k < 50; ++k)
          robot.cycle_tracked([&] { return engine.stand_pose(robot.player().world().self.tilt); },
                              params.control, control);
      }
      down = now_down;
    }
  }
  const auto end = robot.truth();
  const Eigen::Vector2d d(end.torso_m.x() - start.torso_m.x(), end.torso_m.y() - start.torso_m.y());
  const double c = std::cos(start.heading_rad), s = std::sin(start.heading_rad);
  r.forward_m = c * d.x() + s * d.y();
  r.left_m = -s * d.x() + c * d.y();
  r.turn_rad = turned + agent::wrap_angle(end.heading_rad - heading);
  return r;
}

// Get-up from the front and the back after each of the pushes of fall_helpers.hpp (each leaves
// the robot lying otherwise), timed from lying to the end of the get-up (the robot stands and
// may walk): the median and the slowest, and how many needed more than one attempt or were not
// up within 10 s.
struct GetUpFigures {
  double median_s = -1, worst_s = -1;
  double lying_s = -1, motion_s = -1, settle_s = -1;  // medians of the get-ups' phases
  int retried = 0, failed = 0;
  int not_lying = 0;  // pushes that did not leave the robot lying that way
};

GetUpFigures get_up_figures(int type, behaviors::testing::Lying from,
                            std::span<const behaviors::testing::Push> pushes) {
  std::vector<double> times, lying, motion, settle;
  GetUpFigures f;
  for (const auto& push : pushes) {
    const auto g = behaviors::testing::get_up_trial(type, from, push);
    if (!g.lay_down) {
      ++f.not_lying;
      continue;
    }
    if (!g.up) {
      ++f.failed;
      continue;
    }
    if (g.attempts > 1) ++f.retried;
    times.push_back(g.seconds);
    lying.push_back(g.phases.lying_s);
    motion.push_back(g.phases.motion_s);
    settle.push_back(g.phases.settle_s);
  }
  f.median_s = quantile(times, 0.5);
  f.lying_s = quantile(lying, 0.5);
  f.motion_s = quantile(motion, 0.5);
  f.settle_s = quantile(settle, 0.5);
  f.worst_s = quantile(times, 1.0);
  return f;
}

struct KickRun {
  double distance_m = 0, direction_error_rad = 0, seconds = 0;  // seconds: decision to the kick's end
  bool fell = false;
  bool kicked = false;
};

KickRun kick(int type, double target_distance_m, behaviors::ThinkTime& think) {
  const Eigen::Vector2d ball0(-3.0, 0.0);
  auto owner = standing_robot(type, -3.6, 0.1);
  SoloRobot& robot = *owner;
  robot.trainer(server_bridge::trainer::ball_position({ball0.x(), ball0.y(), 0.042}));
  robot.run(100);
  robot.player().set_decider(constant(Decision::kick_to(ball0 + Eigen::Vector2d(target_distance_m, 0), 0.5)));
  KickRun r;
  for (int i = 0; i < 1500; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    robot.cycle();
    think.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (agent::is_fallen(robot.player().world().self.fall)) r.fell = true;
    const auto& reg = robot.player().registry();
    if (reg.current() == agent::BehaviourId::kKickTo && reg.status() == behaviors::Status::kDone) {
      r.kicked = true;
      r.seconds = 0.02 * (i + 1);
      break;
    }
  }
  robot.player().set_decider(constant(Decision::stand()));
  robot.run(150);
  const auto b = robot.ball_truth();
  const Eigen::Vector2d d = Eigen::Vector2d(b->x(), b->y()) - ball0;
  r.distance_m = d.norm();
  r.direction_error_rad = std::atan2(d.y(), d.x());
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  // "walk", "curve" or "get_up": that table only (for tuning with SSL_SKILLS_DIR, see solo_robot.hpp);
  // "get_up other": the get-up table after the twelve pushes the tuner never uses; "get_up
  // side": after the five pushes turned sideways, onto the left and the right side.
  const std::string_view only = argc > 1 ? std::string_view(argv[1]) : std::string_view();
  const bool walk_only = only == "walk", get_up_only = only == "get_up", curve_only = only == "curve";
  const bool other_pushes = get_up_only && argc > 2 && std::string_view(argv[2]) == "other";
  const bool sideways = get_up_only && argc > 2 && std::string_view(argv[2]) == "side";
  const std::span<const behaviors::testing::Push> pushes =
      other_pushes ? std::span<const behaviors::testing::Push>(behaviors::testing::kOtherPushes)
                   : std::span<const behaviors::testing::Push>(behaviors::testing::kPushes);
  constexpr double kDeg = 180 / std::numbers::pi;
  std::printf("bench_skills: on the in-process stand-in, ground truth from the trainer port\n\n");
  if (!get_up_only && !curve_only) {
    std::printf("%-5s %10s %10s %10s %12s %8s %8s %8s %8s\n", "type", "fwd m/s", "side m/s", "turn deg/s",
                "falls/min", "loc p50", "loc p90", "hdg p50", "hdg p90");
    for (int type = 0; type < 5; ++type) {
      const behaviors::WalkEngine engine(agent::ForwardKinematics(server_bridge::nao_model(type)),
                                         SoloRobot::params_for(type));
      const auto max = engine.max_speed();
      LocalizationErrors loc;
      const WalkRun fwd = walk(type, {max.forward_m_s, 0, 0}, 10, &loc);
      const WalkRun side = walk(type, {0, max.left_m_s, 0}, 10, &loc);
      const WalkRun turn = walk(type, {0, 0, max.turn_rad_s}, 10, &loc);
      // Falls per minute over a minute of mixed commands: forward, curve, sideways, back.
      const WalkRun curve = walk(type, {max.forward_m_s, 0, 0.5 * engine.walking_turn_rad_s()}, 20, &loc);
      const WalkRun oblique = walk(type, {0.5 * max.forward_m_s, -max.left_m_s, 0}, 20, &loc);
      const WalkRun back_turn = walk(type, {-0.1, 0, -max.turn_rad_s}, 20, &loc);
      const std::pair<const char*, const WalkRun*> runs[] = {
          {"forward", &fwd}, {"sideways", &side},   {"turn", &turn},
          {"curve", &curve}, {"oblique", &oblique}, {"back+turn", &back_turn}};
      int falls = 0;
      for (const auto& [name, run] : runs) falls += run->falls;
      if (falls > 0) {
        // When the first fall came says whether the gait or the start from the stand fell.
        std::fprintf(stderr, "type %d falls by run (first at):", type);
        for (const auto& [name, run] : runs)
          if (run->falls > 0) std::fprintf(stderr, " %s %d (%.2f s)", name, run->falls, run->first_fall_s);
        std::fprintf(stderr, "\n");
      }
      std::printf("%-5d %10.3f %10.3f %10.1f %12.2f", type, fwd.forward_m / 10, side.left_m / 10,
                  turn.turn_rad / 10 * kDeg, falls / 1.5);
      std::printf(" %8.3f %8.3f %8.1f %8.1f\n", quantile(loc.position_m, 0.5), quantile(loc.position_m, 0.9),
                  quantile(loc.heading_rad, 0.5) * kDeg, quantile(loc.heading_rad, 0.9) * kDeg);
    }
    std::printf(
        "(loc: self-localization error while walking, every 0.2 s of the walk runs after their first "
        "second:\n"
        " position median and p90 in m, heading median and p90 in degrees)\n");
  }
  if (walk_only) return 0;
  if (curve_only) {
    // Turning while walking in the slow gait, as a kick's alignment and the last stretch to
    // the ball ask for it: the heading the walk really turns against the command.
    std::printf(
        "\nslow walk while turning, 8 s each from standstill: forward m/s, turn deg/s (asked for: forward, "
        "turn)\n");
    std::printf("%-5s", "type");
    const std::pair<double, double> asks[] = {{0.05, 0.3}, {0.1, 0.3}, {0.1, 0.5}, {0.18, 0.3}, {0.18, 0.5}};
    for (const auto& [f, t] : asks) std::printf("  %5.2f,%4.0f:  fwd  turn", f, t * kDeg);
    std::printf("\n");
    for (int type = 0; type < 5; ++type) {
      std::printf("%-5d", type);
      int falls = 0;
      for (const auto& [f, t] : asks) {
        const WalkRun r = walk(type, {f, 0, t}, 8);
        falls += r.falls;
        std::printf("  %12s %4.3f %5.1f", "", r.forward_m / 8, r.turn_rad / 8 * kDeg);
      }
      std::printf("  falls %d\n", falls);
    }
    return 0;
  }
  std::printf(
      "\nget-up after %zu pushes each, from lying to standing (s): median, slowest; pushes that needed a\n"
      "second attempt, and that were not up within 10 s; the medians of the get-up's phases (s): lying\n"
      "straight and still first, the motion, holding the stand until the torso is still; pushes that\n"
      "did not leave the robot lying that way\n",
      pushes.size());
  std::printf("%-5s %-6s %8s %8s %8s %8s %8s %8s %8s %10s\n", "type", "from", "median", "slowest", "retried",
              "failed", "lying", "motion", "settle", "not lying");
  using behaviors::testing::Lying;
  const std::pair<Lying, const char*> front_back[] = {{Lying::kFront, "front"}, {Lying::kBack, "back"}};
  const std::pair<Lying, const char*> left_right[] = {{Lying::kLeft, "left"}, {Lying::kRight, "right"}};
  for (int type = 0; type < 5; ++type)
    for (const auto& [from, name] : sideways ? left_right : front_back) {
      const GetUpFigures g = get_up_figures(type, from, pushes);
      std::printf("%-5d %-6s %8.2f %8.2f %8d %8d %8.2f %8.2f %8.2f %10d\n", type, name, g.median_s, g.worst_s,
                  g.retried, g.failed, g.lying_s, g.motion_s, g.settle_s, g.not_lying);
    }
  if (get_up_only) return 0;
  std::printf("\n%-5s %-6s %10s %10s %12s %6s %8s\n", "type", "kick", "target m", "dist m", "dir err deg",
              "fell", "time s");
  behaviors::ThinkTime think;
  for (int type = 0; type < 5; ++type)
    for (double target : {3.0, 12.0}) {
      const KickRun k = kick(type, target, think);
      std::printf("%-5d %-6s %10.1f %10.2f %12.1f %6s %8.1f%s\n", type, target < 5 ? "short" : "long", target,
                  k.distance_m, k.direction_error_rad * kDeg, k.fell ? "yes" : "no", k.seconds,
                  k.kicked ? "" : "  (kick not finished in 30 s)");
    }
  std::printf("\nthink time per cycle (world model + decision + skills + the in-process server round trip, %zu cycles): p50 %.3f ms, p99 %.3f ms\n",
              think.count(), 1e3 * think.quantile(0.5), 1e3 * think.quantile(0.99));
  return 0;
}
