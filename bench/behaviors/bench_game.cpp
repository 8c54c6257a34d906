// Falls per minute in games: two heuristic teams play on the in-process stand-in in sync mode,
// every agent on its own thread running ssl-agent's loop, and the monitor's ground truth counts
// each robot's falls (its torso's up axis below 0.4 of vertical; the next one counts only once
// it has stood again for half a second, so failed get-up attempts and wobbles are part of the
// fall), which of them ended face up, and the time it spends down. The anchors fall about
// 1.1-1.2 times a minute per agent in games; the target is 0.3. Besides the falls it prints the
// agents' own counts (get-ups started, kicks started), the score, how far the ball went, and how
// often two robots of one team, or one of each, were at the ball at the same time.
// Run: build/<preset>/bench/behaviors/bench_game [3|11 players per team, default 3]
//        [game seconds, default 120]
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "behaviors/player/agent_loop.hpp"
#include "core/logging/logging.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"
#include "solo_robot.hpp"

namespace {

using namespace ssl;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using server_bridge::PlayMode;
using server_bridge::Side;

constexpr double kFallenBelow = 0.4;
// Up again once it has stood half a second with the torso high: a get-up attempt that sits up
// and falls back is part of the same fall, not another one.
constexpr double kStandingAbove_m = 0.28;
constexpr double kStoodFor_s = 0.5;
constexpr double kCrowd_m = 1.0;  // a robot this close to the ball (torso to ball, on the ground) is at it

struct Seat {
  std::string team;
  int unum = 0;
  int type = 0;
};

struct FallCount {
  bool down = false;      // fallen and not standing again yet
  double standing_s = 0;  // how long it has stood (upright and high) without a break
  int falls = 0;
  int on_back = 0;  // of the falls, those that ended face up (the harder get-up)
  double down_s = 0;
  double last_t = -1;
};

int usage() {
  std::fprintf(
      stderr,
      "usage: bench_game [3|11 players per team] [game seconds > 0] [tree|ode: the stand-in's solver]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  core::configure_logging({spdlog::level::warn, ""});
  const int per_team = argc > 1 ? std::atoi(argv[1]) : 3;
  const double game_s = argc > 2 ? std::atof(argv[2]) : 120.0;
  const std::string solver = argc > 3 ? argv[3] : "tree";
  if ((per_team != 3 && per_team != 11) || !(game_s > 0) || (solver != "tree" && solver != "ode"))
    return usage();

  const behaviors::Formation formation =
      per_team == 3 ? behaviors::load_formation(SSL_BEHAVIORS_TEST_DATA "/formation_3v3.xml")
                    : behaviors::default_formation();
  const std::vector<std::vector<int>> types =
      per_team == 3 ? behaviors::testing::ci_game_types() : behaviors::testing::full_team_types();
  std::vector<Seat> seats;
  for (int t = 0; t < 2; ++t)
    for (int i = 0; i < per_team; ++i)
      seats.push_back({t == 0 ? "Alpha" : "Beta", i + 1,
                       types[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)]});

  standin::SimulationOptions simulation;
  simulation.tree_solver = solver == "tree";
  behaviors::testing::InProcessServer server{simulation};
  // The monitor first: it sees the agents join, and a failure needs no agent stopped.
  server_bridge::MonitorOptions mo;
  mo.connect.port = server.monitor_port();
  auto monitor = server_bridge::MonitorClient::open(mo);
  if (!monitor) {
    std::fprintf(stderr, "monitor: %s\n", monitor.error().message.c_str());
    return 1;
  }
  std::atomic<bool> stop{false};
  std::vector<behaviors::AgentLoopResult> results(seats.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seats.size(); ++i) {
    behaviors::AgentLoopOptions o;
    o.port = server.agent_port();
    o.team = seats[i].team;
    o.unum = seats[i].unum;
    o.type = seats[i].type;
    o.sync = true;
    o.formation = &formation;
    threads.emplace_back([o, i, &results, &stop] { results[i] = behaviors::run_agent(o, stop); });
    // The real server jams when robots spawn on top of each other; so may ours. The monitor
    // is read meanwhile: the agents already in play the game on, in sync mode as fast as they
    // answer, and a monitor that stops reading is dropped once megabytes of updates wait for it.
    for (int k = 0; k < 5; ++k) {
      std::this_thread::sleep_for(10ms);
      if (!monitor->poll()) {
        std::fprintf(stderr, "monitor lost while the agents joined\n");
        stop = true;
        for (auto& t : threads) t.join();
        return 1;
      }
    }
  }

  std::map<std::pair<int, int>, FallCount> counts;  // (side, unum)
  std::map<PlayMode, int> mode_changes;
  PlayMode last_mode = PlayMode::kBeforeKickOff;
  bool kicked_off = false;
  double played_s = 0, kickoff_s = 0;
  double min_ball_x = 0, max_ball_x = 0;
  int updates = 0, teammates_at_ball = 0, both_teams_at_ball = 0;
  long last_update = -1;  // the monitor's update count at the last look: a state is judged once
  const auto wall0 = Clock::now();
  // Enough wall time for 22 moving robots, which the stand-in runs at about real time.
  const auto wall_budget = std::chrono::duration<double>(60 + 4 * game_s);
  while (Clock::now() - wall0 < wall_budget) {
    std::this_thread::sleep_for(10ms);
    if (!monitor->poll()) break;
    const auto& st = monitor->state();
    if (!kicked_off && st.truth().robots.size() == seats.size() &&
        st.game().play_mode == PlayMode::kBeforeKickOff) {
      std::this_thread::sleep_for(300ms);  // let everyone beam
      if (!monitor->send(server_bridge::trainer::kick_off(Side::kLeft))) break;
      kicked_off = true;
      kickoff_s = st.game().time_s;
      continue;
    }
    if (!kicked_off) continue;
    const double t = st.game().time_s;
    played_s = t;
    if (st.game().play_mode != last_mode) ++mode_changes[last_mode = st.game().play_mode];
    for (const auto& r : st.truth().robots) {
      auto& c = counts[{static_cast<int>(r.side), r.unum}];
      if (c.down && c.last_t >= 0) c.down_s += t - c.last_t;
      const bool standing = r.uprightness > 0.9 && r.torso_m.z() > kStandingAbove_m;
      c.standing_s = standing && c.last_t >= 0 ? c.standing_s + (t - c.last_t) : 0;
      if (!c.down && r.uprightness < kFallenBelow) {
        c.down = true;
        ++c.falls;
        // The robot frame's +y is forward: pointing up, the robot lies on its back.
        const bool on_back = r.torso_rotation.col(1).z() > 0.5;
        if (on_back) ++c.on_back;
        // Whether it ran into someone: the nearest other robot and the ball at the moment.
        double nearest = 1e9;
        for (const auto& o : st.truth().robots)
          if (&o != &r) nearest = std::min(nearest, (o.torso_m - r.torso_m).head<2>().norm());
        const double ball = st.truth().ball_m ? (*st.truth().ball_m - r.torso_m).head<2>().norm() : -1;
        std::printf("fall at %.1f s: %s %d, %s, nearest robot %.2f m, ball %.2f m\n", t - kickoff_s,
                    r.side == Side::kLeft ? "Alpha" : "Beta", r.unum,
                    on_back ? "on its back" : "not on its back", nearest, ball);
      } else if (c.down && c.standing_s >= kStoodFor_s) {
        c.down = false;
      }
      c.last_t = t;
    }
    const bool fresh_update = st.updates() != last_update;
    last_update = st.updates();
    if (const auto& b = st.truth().ball_m; b && fresh_update) {
      min_ball_x = std::min(min_ball_x, b->x());
      max_ball_x = std::max(max_ball_x, b->x());
      // Crowding at the ball: two of one team there is the strategy's fault, one of each a contest.
      std::array<int, 2> near{};
      for (const auto& r : st.truth().robots)
        if ((*b - r.torso_m).head<2>().norm() < kCrowd_m) ++near[r.side == Side::kLeft ? 0 : 1];
      ++updates;
      if (near[0] >= 2 || near[1] >= 2) ++teammates_at_ball;
      if (near[0] >= 1 && near[1] >= 1) ++both_teams_at_ball;
    }
    if (t - kickoff_s >= game_s || st.game().play_mode == PlayMode::kGameOver) break;
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  const auto& game = monitor->state().game();
  const int score_left = game.score_left, score_right = game.score_right;
  stop = true;
  for (auto& t : threads) t.join();

  const double minutes = (played_s - kickoff_s) / 60.0;
  std::printf(
      "bench_game: %d v %d heuristic match on the in-process stand-in (sync mode), %.1f s of game after the "
      "kick-off in %.1f s wall\n",
      per_team, per_team, played_s - kickoff_s, wall_s);
  std::printf("score %d:%d, ball x range [%.2f, %.2f] m; play mode changes:", score_left, score_right,
              min_ball_x, max_ball_x);
  for (const auto& [mode, n] : mode_changes)
    std::printf(" %s x%d", std::string(server_bridge::play_mode_name(mode)).c_str(), n);
  std::printf(
      "\nlooks at the monitor after the kick-off with two robots of one team within %.1f m of the ball: %.1f%%, "
      "with one of each team: %.1f%% (of %d)",
      kCrowd_m, 100.0 * teammates_at_ball / std::max(updates, 1),
      100.0 * both_teams_at_ball / std::max(updates, 1), updates);
  std::printf("\n\n%-6s %4s %4s %6s %7s %9s %8s %8s %6s %7s\n", "team", "unum", "type", "falls", "on back",
              "falls/min", "down s", "get-ups", "kicks", "failed");
  std::map<int, std::pair<int, int>> by_type;  // type -> (falls, agents)
  int all_falls = 0, all_on_back = 0, all_get_ups = 0, all_kicks = 0, played = 0;
  for (std::size_t i = 0; i < seats.size(); ++i) {
    const auto& s = seats[i];
    const auto& r = results[i];
    const auto it = counts.find({static_cast<int>(s.team == "Alpha" ? Side::kLeft : Side::kRight), s.unum});
    const FallCount c = it == counts.end() ? FallCount{} : it->second;
    std::printf("%-6s %4d %4d %6d %7d %9.2f %8.1f %8d %6d %7llu%s\n", s.team.c_str(), s.unum, s.type, c.falls,
                c.on_back, minutes > 0 ? c.falls / minutes : 0.0, c.down_s, r.get_ups, r.kicks,
                static_cast<unsigned long long>(r.failed_cycles), r.joined ? "" : "  (did not join)");
    if (!r.joined) continue;
    ++played;
    all_falls += c.falls;
    all_on_back += c.on_back;
    all_get_ups += r.get_ups;
    all_kicks += r.kicks;
    by_type[s.type].first += c.falls;
    ++by_type[s.type].second;
  }
  // The falls as each agent saw them: what it was doing and what its walk was asked for.
  for (std::size_t i = 0; i < seats.size(); ++i)
    for (const auto& f : results[i].falls)
      std::printf(
          "agent fall at %.1f s: %s %d (type %d) %s, doing %s, walk command %.2f m/s forward %.2f m/s left "
          "%.2f rad/s turn, fast gait %.2f\n",
          f.game_time_s - kickoff_s, seats[i].team.c_str(), seats[i].unum, seats[i].type,
          std::string(agent::fall_state_name(f.fall)).c_str(),
          std::string(agent::behaviour_name(f.doing)).c_str(), f.command.forward_m_s, f.command.left_m_s,
          f.command.turn_rad_s, f.fast_blend);
  // Where the game's time went, over all agents: a team that kicks rarely shows it here.
  std::array<std::uint64_t, agent::kBehaviourCount> in{};
  std::uint64_t cycles = 0;
  for (const auto& r : results)
    for (std::size_t b = 0; b < in.size(); ++b) {
      in[b] += r.cycles_in[b];
      cycles += r.cycles_in[b];
    }
  std::printf("\ntime in each behaviour, all agents:");
  for (std::size_t b = 0; b < in.size(); ++b)
    if (in[b] > 0)
      std::printf(
          " %s %.1f%%", std::string(agent::behaviour_name(static_cast<agent::BehaviourId>(b))).c_str(),
          100.0 * static_cast<double>(in[b]) / static_cast<double>(std::max<std::uint64_t>(cycles, 1)));
  behaviors::KickTo::PhaseCycles k;
  int refused = 0;
  for (const auto& r : results) {
    refused += r.kick_placements_refused;
    k.walk += r.kick_phases.walk;
    k.align += r.kick_phases.align;
    k.stop += r.kick_phases.stop;
    k.kick += r.kick_phases.kick;
  }
  auto s_of = [](std::uint64_t n) { return 0.02 * static_cast<double>(n); };
  std::printf(
      "\nkick_to, all agents: %.1f s walking to the spot, %.1f s aligning, %.1f s stopped, %.1f s kicking; "
      "%d placements refused",
      s_of(k.walk), s_of(k.align), s_of(k.stop), s_of(k.kick), refused);
  std::printf("\nper type:");
  for (const auto& [type, fa] : by_type)
    std::printf("  type %d %.2f/min (%d agents)", type, minutes > 0 ? fa.first / (minutes * fa.second) : 0.0,
                fa.second);
  std::printf(
      "\nall agents: %.2f falls per minute per agent (%d falls, %d on the back, %d agents, %.2f min); %d "
      "get-ups, %d kicks\n",
      minutes > 0 && played > 0 ? all_falls / (minutes * played) : 0.0, all_falls, all_on_back, played,
      minutes, all_get_ups, all_kicks);
  return played == static_cast<int>(seats.size()) ? 0 : 1;
}
