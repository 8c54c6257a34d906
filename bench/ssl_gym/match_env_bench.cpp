// Throughput of soccer match environments on the stand-in: decisions per second and simulated
// seconds per wall second for 1 and 2 matches running side by side (one thread each, as
// training workers do), and the reset time (robots and ball placed by trainer commands, then
// settle cycles). Actions are uniform at random. Usage: bench_match_env [seconds per run]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

#include "ssl_gym/match/match_env.hpp"
#include "ssl_gym/scenarios/soccer_scenarios.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct RunFigures {
  long decisions = 0;
  double sim_s = 0;
  std::vector<double> resets_s;
  int restarts = 0;
};

RunFigures play(double seconds, unsigned seed) {
  ssl::gym::MatchConfig config;
  config.task = ssl::gym::keepaway_task();
  config.task.time_limit_s = 30.0;
  ssl::gym::MatchEnv env(config);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, env.spec().num_actions - 1);
  RunFigures f;
  std::vector<int> actions(3, 0);
  env.reset(seed);  // the first reset also starts the server and joins the robots: not counted
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  std::uint64_t episode = 1;
  while (Clock::now() < end) {
    const ssl::envs::TimeStep* ts = &env.last();
    while (!ts->done() && Clock::now() < end) {
      for (auto& a : actions) a = pick(rng);
      ts = &env.step(actions);
      for (auto a : ts->active) f.decisions += a;
    }
    f.sim_s += env.sim_time_s();
    if (Clock::now() >= end) break;
    env.reset(seed + episode++);
    f.resets_s.push_back(env.last_reset_s());
  }
  f.restarts = env.restarts();
  return f;
}

void report(int matches, double seconds) {
  std::vector<RunFigures> figures(static_cast<std::size_t>(matches));
  std::vector<std::thread> threads;
  const auto t0 = Clock::now();
  for (int m = 0; m < matches; ++m) {
    threads.emplace_back([&, m] { figures[static_cast<std::size_t>(m)] = play(seconds, 11 + static_cast<unsigned>(m)); });
  }
  for (auto& t : threads) t.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  RunFigures total;
  for (const auto& f : figures) {
    total.decisions += f.decisions;
    total.sim_s += f.sim_s;
    total.restarts += f.restarts;
    total.resets_s.insert(total.resets_s.end(), f.resets_s.begin(), f.resets_s.end());
  }
  std::sort(total.resets_s.begin(), total.resets_s.end());
  const double median = total.resets_s.empty() ? 0.0 : total.resets_s[total.resets_s.size() / 2];
  const double worst = total.resets_s.empty() ? 0.0 : total.resets_s.back();
  std::printf("%d match%s  %7.1f decisions/s  %6.2f sim s/wall s  reset median %.3f s max %.3f s (%zu)  restarts %d\n",
              matches, matches == 1 ? "  " : "es", static_cast<double>(total.decisions) / wall, total.sim_s / wall,
              median, worst, total.resets_s.size(), total.restarts);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  std::printf("Keep-Away on ssl-standin (sync), random actions, %.0f s per run, %u hardware threads\n", seconds,
              std::thread::hardware_concurrency());
  report(1, seconds);
  report(2, seconds);
  return 0;
}
