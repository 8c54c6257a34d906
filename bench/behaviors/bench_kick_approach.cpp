// How long a kick takes from where a game leaves a player: N trials on the in-process stand-in,
// each from a random start around the ball (0.6-2.5 m away, any bearing, roughly facing it) toward
// a random target TARGET metres from the ball in any direction. Prints every trial and a summary:
// the share of good kicks (kicked, not fallen, the ball > 2/3 of the target distance within 0.3 rad
// of its direction), the time from the decision to the kick motion's end, and where that time
// went (walking, aligning close to the ball, stopped, the motion), and how far the ball really
// lay from where the robot believed it when each kick started.
//
//   bench_kick_approach [--type T] [--trials N] [--seed K] [--target D] [--seconds S]
//
// A trial that has not kicked within S seconds (20 by default) is not kicked.
// It reads $SSL_SKILLS_DIR/skills_typeN.xml when that is set (solo_robot.hpp). SSL_KICK_TRIAL=K
// runs trial K alone (the same start as in the full run); SSL_DEBUG_KICK=1 prints the robot's
// belief and the truth every half second (kick_trial.hpp).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string_view>
#include <vector>

#include "kick_trial.hpp"

namespace {

using namespace ssl;

struct Trial {
  behaviors::testing::KickTrial kick;
  bool good = false;
};

Trial kick_from(int type, double distance_m, double bearing_rad, double heading_offset_rad, double target_rad,
                double target_m, double seconds) {
  Trial r{
      behaviors::testing::kick_trial_round_the_ball(type, distance_m, bearing_rad, heading_offset_rad,
                                                    target_m, target_rad, static_cast<int>(seconds / 0.02)),
      false};
  const auto& k = r.kick;
  r.good = k.kicked && !k.fell && k.distance_m > target_m * 2.0 / 3.0 && std::abs(k.direction_rad) < 0.3;
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int type = 0, trials = 20;
  unsigned seed = 1;
  double target_m = 3.0, seconds = 20.0;
  if (argc % 2 == 0) {
    std::fprintf(
        stderr, "usage: bench_kick_approach [--type T] [--trials N] [--seed K] [--target D] [--seconds S]\n");
    return 2;
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view a = argv[i];
    if (a == "--type")
      type = std::atoi(argv[i + 1]);
    else if (a == "--trials")
      trials = std::atoi(argv[i + 1]);
    else if (a == "--seed")
      seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (a == "--target")
      target_m = std::atof(argv[i + 1]);
    else if (a == "--seconds")
      seconds = std::atof(argv[i + 1]);
    else {
      std::fprintf(
          stderr,
          "usage: bench_kick_approach [--type T] [--trials N] [--seed K] [--target D] [--seconds S]\n");
      return 2;
    }
  }
  if (type < 0 || type > 4 || trials < 1 || !(target_m > 0 && target_m < 20) ||
      !(seconds > 0 && seconds <= 120)) {
    std::fprintf(stderr, "bench_kick_approach: TYPE must be 0-4, N >= 1, 0 < D < 20, 0 < S <= 120\n");
    return 2;
  }
  std::mt19937 rng(seed);
  std::vector<double> times;
  int good = 0, fell = 0, kicked = 0, refused = 0;
  behaviors::KickTo::PhaseCycles sum;
  std::vector<Eigen::Vector2d> belief_error;  // truth - belief of the ball's place at each kick
  std::printf("%-5s %7s %8s %8s %7s %8s %8s  %s\n", "trial", "start m", "bearing", "target", "time s",
              "ball m", "dir deg", "walk(turn)/align/stop/kick s");
  const int only = std::getenv("SSL_KICK_TRIAL") ? std::atoi(std::getenv("SSL_KICK_TRIAL")) : -1;
  for (int t = 0; t < trials; ++t) {
    const behaviors::testing::KickStart s = behaviors::testing::draw_kick_start(rng, 2.5);
    if (only >= 0 && t != only) continue;
    const Trial trial =
        kick_from(type, s.distance_m, s.bearing_rad, s.heading_offset_rad, s.target_rad, target_m, seconds);
    const auto& r = trial.kick;
    constexpr double kDeg = 180 / std::numbers::pi;
    char placed[96] = "";
    if (r.placed_truth && r.placed_belief) {
      const Eigen::Vector2d e = *r.placed_truth - *r.placed_belief;
      std::snprintf(placed, sizeof placed, "  placed %+.3f %+.3f (belief off %+.3f %+.3f)",
                    r.placed_truth->x(), r.placed_truth->y(), e.x(), e.y());
      belief_error.push_back(e);
    }
    char refusals[32] = "";
    if (r.placements_refused > 0)
      std::snprintf(refusals, sizeof refusals, "  refused %d", r.placements_refused);
    std::printf("%-5d %7.2f %8.0f %8.0f %7.2f %8.2f %8.1f  %.2f(%.2f)/%.2f/%.2f/%.2f%s%s%s%s%s\n", t,
                s.distance_m, s.bearing_rad * kDeg, s.target_rad * kDeg, r.time_s, r.distance_m,
                r.direction_rad * kDeg, 0.02 * r.phases.walk, 0.02 * r.phases.turn, 0.02 * r.phases.align,
                0.02 * r.phases.stop, 0.02 * r.phases.kick, placed, refusals, r.kicked ? "" : "  not kicked",
                r.fell ? "  fell" : "", trial.good ? "" : "  <- not good");
    refused += r.placements_refused;
    good += trial.good;
    fell += r.fell;
    if (r.kicked) {
      ++kicked;
      times.push_back(r.time_s);
      sum.walk += r.phases.walk;
      sum.turn += r.phases.turn;
      sum.align += r.phases.align;
      sum.stop += r.phases.stop;
      sum.kick += r.phases.kick;
    }
  }
  double mean = 0;
  for (double x : times) mean += x / static_cast<double>(times.size());
  const double n = std::max(kicked, 1);
  std::printf(
      "\ntype %d, %d trials, target %.1f m: good %d (%.0f %%), kicked %d, fell %d; time to the kick's end "
      "(kicked trials) median %.2f s, mean %.2f s; mean walk %.2f (turning on the spot %.2f), align %.2f, "
      "stop "
      "%.2f, kick %.2f s; %d placements refused\n",
      type, trials, target_m, good, 100.0 * good / trials, kicked, fell, median(times), mean,
      0.02 * sum.walk / n, 0.02 * sum.turn / n, 0.02 * sum.align / n, 0.02 * sum.stop / n,
      0.02 * sum.kick / n, refused);
  if (!belief_error.empty()) {
    // How far the ball really lay from where the robot judged its placement: what the kick's
    // tuner (which places the ball by ground truth) must allow for.
    Eigen::Vector2d mean_e = Eigen::Vector2d::Zero();
    for (const auto& e : belief_error) mean_e += e / static_cast<double>(belief_error.size());
    Eigen::Vector2d sd = Eigen::Vector2d::Zero();
    for (const auto& e : belief_error)
      sd += (e - mean_e).cwiseAbs2() / static_cast<double>(belief_error.size());
    sd = sd.cwiseSqrt();
    std::printf(
        "ball at the kick's start, truth - belief (forward, left): mean %+.3f %+.3f m, sd %.3f %.3f m (%zu "
        "kicks)\n",
        mean_e.x(), mean_e.y(), sd.x(), sd.y(), belief_error.size());
  }
}
