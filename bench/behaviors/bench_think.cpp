// Think time over a recorded match: two heuristic teams of three play on the in-process
// stand-in in sync mode while every agent records the percepts it receives; then each
// recording is replayed through a fresh Player of the same type, team and unum, alone on the
// machine, timing the whole cycle (decode + world model + decision + skills + encoding) in wall
// and thread CPU time. The replay is open-loop (the recorded percepts do not answer the
// replayed actions), which leaves the figures unchanged: the same messages are parsed, the
// same filters run and the same behaviours step, without the server competing for the cores.
// The decode alone over the same bytes is the baseline in the same run.
// Run: build/<preset>/bench/behaviors/bench_think [game seconds, default 60]
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "behaviors/team/heuristic_strategy.hpp"
#include "core/logging/logging.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"
#include "solo_robot.hpp"

namespace {

using namespace ssl;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

struct Seat {
  std::string team;
  int unum;
  int type;
};

struct Recording {
  Seat seat;
  std::vector<std::string> percepts;
  bool joined = false;
};

// One agent's network loop, as ssl-agent runs it, keeping every percept payload.
void play_and_record(std::uint16_t port, const behaviors::Formation& formation, Recording& rec,
                     const std::atomic<bool>& stop) {
  server_bridge::AgentOptions ao;
  ao.connect.port = port;
  ao.sync_mode = true;
  auto conn = server_bridge::AgentConnection::open(ao);
  if (!conn) return;
  server_bridge::PerceptDecoder decoder;
  auto hs = server_bridge::handshake(*conn, {rec.seat.type, rec.seat.unum, rec.seat.team}, decoder);
  if (!hs) return;
  rec.joined = true;
  const behaviors::HeuristicStrategy strategy(formation);
  behaviors::Player player(rec.seat.type, rec.seat.team, behaviors::default_skill_params(rec.seat.type),
                           [&strategy](const agent::WorldState& w) { return strategy.decide(w); });
  server_bridge::Percept percept = hs->percept;
  std::string message;
  while (!stop) {
    message.clear();
    const server_bridge::Action action = player.think(percept);
    if (!server_bridge::encode_action(action, player.model(), true, message)) message = "(syn)";
    if (!conn->send(message)) break;
    auto cycle = conn->receive_cycle();
    if (!cycle) break;
    rec.percepts.emplace_back(cycle->payload);
    if (decoder.decode(cycle->payload, percept)) break;
  }
}

struct Quantiles {
  std::vector<double> v;
  double q(double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
  }
  double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / static_cast<double>(v.size());
  }
};

}  // namespace

int main(int argc, char** argv) {
  core::configure_logging({spdlog::level::warn, ""});
  const double game_s = argc > 1 ? std::atof(argv[1]) : 60.0;
  if (!(game_s > 0)) {
    std::fprintf(stderr, "usage: bench_think [game seconds > 0]\n");
    return 2;
  }
  const behaviors::Formation formation = behaviors::load_formation(SSL_BEHAVIORS_TEST_DATA "/formation_3v3.xml");
  std::vector<Recording> recs;
  const int types[2][3] = {{0, 1, 2}, {3, 4, 0}};
  for (int t = 0; t < 2; ++t)
    for (int i = 0; i < 3; ++i) recs.push_back({{t == 0 ? "Alpha" : "Beta", i + 1, types[t][i]}, {}, false});

  // Phase 1: the match, recorded.
  double played_s = 0;
  {
    behaviors::testing::InProcessServer server{standin::SimulationOptions{}};
    std::atomic<bool> stop{false};
    std::vector<std::thread> threads;
    for (auto& r : recs) {
      threads.emplace_back([&server, &formation, &r, &stop] { play_and_record(server.agent_port(), formation, r, stop); });
      std::this_thread::sleep_for(50ms);
    }
    server_bridge::MonitorOptions mo;
    mo.connect.port = server.monitor_port();
    auto monitor = server_bridge::MonitorClient::open(mo);
    if (!monitor) {
      std::fprintf(stderr, "monitor: %s\n", monitor.error().message.c_str());
      stop = true;
      for (auto& t : threads) t.join();
      return 1;
    }
    bool kicked_off = false;
    const auto wall0 = Clock::now();
    while (Clock::now() - wall0 < 600s) {
      std::this_thread::sleep_for(20ms);
      if (!monitor->poll()) break;
      const auto& st = monitor->state();
      if (!kicked_off && st.truth().robots.size() == recs.size() &&
          st.game().play_mode == server_bridge::PlayMode::kBeforeKickOff) {
        std::this_thread::sleep_for(300ms);
        if (!monitor->send(server_bridge::trainer::kick_off(server_bridge::Side::kLeft))) break;
        kicked_off = true;
      }
      // Game time is what was played; it stands still once the game is over.
      played_s = st.game().time_s;
      if (kicked_off && (played_s >= game_s || st.game().play_mode == server_bridge::PlayMode::kGameOver))
        break;
    }
    stop = true;
    for (auto& t : threads) t.join();
  }

  // Phase 2: each recording replayed alone.
  std::printf("bench_think: 3 v 3 heuristic match on the in-process stand-in, %.1f s of game time recorded,\n"
              "replayed per agent (decode + world model + decision + skills + encoding)\n\n",
              played_s);
  std::printf("%-8s %4s %7s %10s %10s %10s %10s %10s %10s\n", "team", "unum", "cycles", "decode p50", "think p50",
              "think p99", "think max", "cpu p99", "cpu mean");
  Quantiles all_wall, all_cpu, all_decode;
  for (const auto& r : recs) {
    if (!r.joined || r.percepts.size() < 100) {
      std::printf("%-8s %4d did not play (%zu cycles)\n", r.seat.team.c_str(), r.seat.unum, r.percepts.size());
      continue;
    }
    Quantiles decode, wall, cpu;
    {
      server_bridge::PerceptDecoder decoder;
      server_bridge::Percept percept;
      for (const auto& p : r.percepts) {
        const auto t0 = Clock::now();
        (void)decoder.decode(p, percept);
        decode.v.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      }
    }
    const behaviors::HeuristicStrategy strategy(formation);
    behaviors::Player player(r.seat.type, r.seat.team, behaviors::default_skill_params(r.seat.type),
                             [&strategy](const agent::WorldState& w) { return strategy.decide(w); });
    server_bridge::PerceptDecoder decoder;
    server_bridge::Percept percept;
    std::string message;
    for (const auto& p : r.percepts) {
      const double c0 = thread_cpu_us();
      const auto t0 = Clock::now();
      (void)decoder.decode(p, percept);
      const server_bridge::Action action = player.think(percept);
      message.clear();
      (void)server_bridge::encode_action(action, player.model(), true, message);
      wall.v.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      cpu.v.push_back(thread_cpu_us() - c0);
    }
    std::printf("%-8s %4d %7zu %8.0f us %8.0f us %8.0f us %8.0f us %8.0f us %8.0f us\n", r.seat.team.c_str(),
                r.seat.unum, r.percepts.size(), decode.q(0.5), wall.q(0.5), wall.q(0.99), wall.q(1.0), cpu.q(0.99),
                cpu.mean());
    all_wall.v.insert(all_wall.v.end(), wall.v.begin(), wall.v.end());
    all_cpu.v.insert(all_cpu.v.end(), cpu.v.begin(), cpu.v.end());
    all_decode.v.insert(all_decode.v.end(), decode.v.begin(), decode.v.end());
  }
  const double mean_cpu_us = all_cpu.mean();
  std::printf("\nall agents: think p50 %.0f us, p99 %.0f us, max %.0f us (wall); CPU p99 %.0f us; decode alone p50 %.0f us\n",
              all_wall.q(0.5), all_wall.q(0.99), all_wall.q(1.0), all_cpu.q(0.99), all_decode.q(0.5));
  std::printf("a team of 11 at real time (50 cycles/s) needs %.3f cores of this machine (mean CPU %.0f us per cycle)\n",
              11 * 50 * mean_cpu_us * 1e-6, mean_cpu_us);
  return 0;
}
