// How far each player's self localization is from the ground truth after a training reset of
// soccer/passing, when the reset tells the players where they were put
// (MatchConfig::notify_moved: localization restarted at the spot) and when it does not, as an
// ssl-agent process is not told. Each episode plays random actions first, so that the players
// believe themselves somewhere else when the trainer moves them (and some of them lie on the
// ground then); the error is taken at the reset's end, what the first observation is built
// from, and after each of a few standing steps (one shortest decision each). Players standing
// and lying when they were moved are counted apart: the trainer puts both upright, and only
// the fall detector of the second still believes otherwise.
// Usage: bench_relocation [episodes (20)] [random steps before each reset (30)] [seed (1)]
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "envs/api/env_registry.hpp"
#include "ssl_gym/match/match_env.hpp"
#include "ssl_gym/scenarios/soccer_scenarios.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kStandSteps = 3;
constexpr double kOff_m = 0.5;
constexpr double kUpright = 0.9;  // as MatchEnv judges a standing robot

struct Errors {
  std::vector<double> position_m;
  std::vector<double> heading_deg;
};

// Standing or lying when moved, then at the reset's end and after each standing step.
struct Figures {
  std::array<std::vector<Errors>, 2> by_start{std::vector<Errors>(kStandSteps + 1), std::vector<Errors>(kStandSteps + 1)};
  std::vector<double> after_s = std::vector<double>(kStandSteps + 1, 0.0);
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// Learner i's error against the monitor's ground truth (the learners play left, so their team
// frame is the field frame).
void measure(ssl::gym::MatchEnv& env, int i, Errors& e) {
  auto* session = env.session();
  if (!session) return;
  const auto& self = session->player(i).world().self;
  for (const auto& r : session->monitor().truth().robots) {
    if (r.side != session->side(i) || r.unum != session->unum(i)) continue;
    e.position_m.push_back((self.pose.position - r.torso_m.head<2>()).norm());
    const double d = self.pose.heading_rad - r.heading_rad;
    e.heading_deg.push_back(std::abs(std::atan2(std::sin(d), std::cos(d))) * 180.0 / std::numbers::pi);
  }
}

void print(const std::string& what, const Errors& e) {
  if (e.position_m.empty()) return;
  const auto off = std::count_if(e.position_m.begin(), e.position_m.end(), [](double m) { return m > kOff_m; });
  std::printf("    %-30s position median %.2f p90 %5.2f max %5.2f m  heading median %4.1f p90 %5.1f max %5.1f deg  "
              ">%.1f m: %ld/%zu\n",
              what.c_str(), quantile(e.position_m, 0.5), quantile(e.position_m, 0.9), quantile(e.position_m, 1.0),
              quantile(e.heading_deg, 0.5), quantile(e.heading_deg, 0.9), quantile(e.heading_deg, 1.0), kOff_m,
              static_cast<long>(off), e.position_m.size());
}

void run(bool notify, int episodes, int random_steps, unsigned seed) {
  ssl::envs::EnvRegistry registry;
  ssl::gym::register_soccer_envs(registry);
  auto made = registry.make("soccer/passing",
                            ssl::envs::EnvParams().set("seed", static_cast<int>(seed)).set("notify_moved", notify));
  auto& env = dynamic_cast<ssl::gym::MatchEnv&>(*made);
  const int n = env.spec().num_agents;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, env.spec().num_actions - 1);
  std::vector<int> actions(static_cast<std::size_t>(n), 0);
  const std::vector<int> stand(actions.size(), 0);
  Figures f;
  int lying_after = 0;
  const auto t0 = Clock::now();
  env.reset(seed);
  for (int k = 0; k < episodes; ++k) {
    for (int s = 0; s < random_steps && !env.last().done(); ++s) {
      for (auto& a : actions) a = pick(rng);
      env.step(actions);
    }
    const std::vector<double> upright_before = env.truth().uprightness;
    env.reset(seed + static_cast<unsigned>(k) + 1);
    for (double u : env.truth().uprightness) lying_after += u < kUpright ? 1 : 0;
    const double t_reset = env.sim_time_s();
    for (int s = 0; s <= kStandSteps; ++s) {
      if (s > 0) {
        if (env.last().done()) break;
        env.step(stand);
      }
      f.after_s[static_cast<std::size_t>(s)] += env.sim_time_s() - t_reset;
      for (int i = 0; i < n; ++i) {
        const bool lying = upright_before[static_cast<std::size_t>(i)] < kUpright;
        measure(env, i, f.by_start[lying ? 1 : 0][static_cast<std::size_t>(s)]);
      }
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("notify_moved=%s: %d resets, %d players lying after them, %d restarts, %.0f s wall\n",
              notify ? "true" : "false", episodes, lying_after, env.restarts(), wall);
  for (int lying = 0; lying < 2; ++lying) {
    std::printf("  players %s when moved:\n", lying ? "lying" : "standing");
    for (int s = 0; s <= kStandSteps; ++s) {
      char when[64];
      std::snprintf(when, sizeof when, "%s (+%.2f s)", s == 0 ? "at the reset's end" : "after a standing step",
                    f.after_s[static_cast<std::size_t>(s)] / episodes);
      print(when, f.by_start[static_cast<std::size_t>(lying)][static_cast<std::size_t>(s)]);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 20;
  const int random_steps = argc > 2 ? std::atoi(argv[2]) : 30;
  const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1;
  if (episodes < 1 || random_steps < 0) {
    std::fprintf(stderr, "usage: bench_relocation [episodes >= 1] [random steps >= 0] [seed]\n");
    return 2;
  }
  std::printf("soccer/passing on ssl-standin (noise on), %d random steps before each reset\n", random_steps);
  run(true, episodes, random_steps, seed);
  run(false, episodes, random_steps, seed);
  return 0;
}
