// A trained Passing policy played by ssl-agent processes, judged as the environment judges it:
// a stand-in of its own (as MatchEnv starts it), three `ssl-agent --policy FILE --team-size 3
// --sync` processes with the scenario's unums 1-3 and its formation (so "move to the
// formation position" goes to the start point, as in the env), the players and the ball placed
// by trainer commands at every episode, and the scenario's TaskJudge on the monitor stream.
// Prints the passes of every episode and their mean ± std, to be set beside
// `ssl-eval policy.pol --greedy` (the env's own evaluation of the same file). With
// `--heuristic` the agents play the heuristic team instead (ssl-agent without --policy), to be
// set beside `ssl-eval EXPERIMENT --baseline heuristic`: the same comparison without a policy.
//
// The match is the scenario's as the env builds it (server, seed, noise, time limit), and the
// agents hold their decisions by the lengths the policy was trained with (read from its
// embedded experiment, passed as ssl-agent --decision-cycles), as the env did, and they are not
// told that they were moved (neither are the env's players by default,
// MatchConfig::notify_moved). An episode starts as a match's play does: between episodes the
// game is in BeforeKickOff, where the agents beam to their kick-off spots and stand (a fallen
// one gets up first), the trainer places them and the ball, a robot that fell is placed again
// (as MatchEnv::place does), and PlayOn starts the episode: a change of play mode is a
// decision point of every agent, so all three decide afresh together, as the env's players do
// after a reset. What still differs from the env, on purpose (it is what deployment means):
// the agents are separate processes that learn of the episode only from the play mode, and
// find themselves again from vision after the trainer moved them.
//
// The judge sees every monitor update, one at a time, however far this process falls behind
// the lock-stepped server: it compares each sample with the one before (a kick is the ball
// leaving the holder fast), so coalesced updates would hide kicks and passes.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "behaviors/team/decision_clock.hpp"
#include "behaviors/team/trained_decision_clock.hpp"
#include "core/logging/log_options.hpp"
#include "envs/api/env_registry.hpp"
#include "learning/policy/policy_file.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "server_bridge/net/trainer_command.hpp"
#include "ssl_gym/match/field_truth.hpp"
#include "ssl_gym/match/match_config.hpp"
#include "ssl_gym/match/match_env.hpp"
#include "ssl_gym/match/task_formation.hpp"
#include "ssl_gym/match/task_judge.hpp"
#include "ssl_gym/pool/server_pool.hpp"
#include "ssl_gym/scenarios/soccer_scenarios.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
namespace tc = ssl::server_bridge::trainer;
using Clock = std::chrono::steady_clock;

// As MatchEnv::place (match_env.cpp) puts them.
constexpr double kTorsoHeight_m = 0.4;
constexpr double kPlacedRobot_m = 0.3;
constexpr double kPlacedBall_m = 0.1;
constexpr double kSettle_s = 0.2;  // MatchConfig::settle_cycles
constexpr double kUpright = 0.9;   // ground-truth uprightness of a standing robot (MatchEnv)
constexpr double kGetUpWait_s = 10;  // a fallen robot has this long to get up before it is placed
constexpr int kPlacementAttempts = 5;
constexpr auto kJoinTimeout = std::chrono::seconds(30);

struct Options {
  std::string policy;
  std::string agent = SSL_AGENT_EXECUTABLE;
  int episodes = 10;
  double time_limit_s = 100;
  std::uint64_t seed = 1;
  bool noise = true;
  bool sample = false;
  bool heuristic = false;       // the agents play without a policy
  std::string decision_cycles;  // MIN:MAX; empty: the policy's own (its embedded experiment)
};

// The scenario's match configuration for the bench's options, built as ssl-train builds it.
ssl::gym::MatchConfig passing_config(const Options& o) {
  ssl::envs::EnvRegistry registry;
  ssl::gym::register_soccer_envs(registry);
  ssl::envs::EnvParams params;
  params.set("seed", static_cast<int>(o.seed)).set("noise", o.noise).set("time_limit_s", o.time_limit_s);
  if (!o.decision_cycles.empty()) {
    const auto clock = ssl::behaviors::parse_decision_cycles(o.decision_cycles);
    if (!clock) throw std::runtime_error("--decision-cycles " + clock.error());
    params.set("min_decision_cycles", clock->min_cycles).set("max_decision_cycles", clock->max_cycles);
  } else if (!o.heuristic) {
    const auto file = ssl::learning::read_policy_file(o.policy);
    if (!file) throw std::runtime_error(file.error().message);
    const auto clock = ssl::behaviors::trained_decision_clock(*file, o.policy);
    if (!clock) throw std::runtime_error(clock.error());
    params.set("min_decision_cycles", clock->min_cycles).set("max_decision_cycles", clock->max_cycles);
  }
  const auto env = registry.make("soccer/passing", params);  // starts no server before a reset
  return dynamic_cast<const ssl::gym::MatchEnv&>(*env).config();
}

class Agents {
 public:
  Agents() = default;
  Agents(const Agents&) = delete;
  Agents& operator=(const Agents&) = delete;
  ~Agents() { stop(); }

  void spawn(const std::string& exe, std::vector<std::string> args, const std::string& log) {
    std::vector<char*> argv;
    args.insert(args.begin(), exe);
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error(exe + ": cannot start: " + std::strerror(rc));
    pids_.push_back(pid);
  }
  // The first agent that has exited, or -1.
  int exited() {
    for (std::size_t i = 0; i < pids_.size(); ++i) {
      int status = 0;
      if (pids_[i] > 0 && ::waitpid(pids_[i], &status, WNOHANG) == pids_[i]) {
        pids_[i] = -1;
        return static_cast<int>(i);
      }
    }
    return -1;
  }
  void stop() {
    for (pid_t p : pids_)
      if (p > 0) ::kill(p, SIGTERM);
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    for (pid_t& p : pids_) {
      while (p > 0 && Clock::now() < deadline) {
        int status = 0;
        if (::waitpid(p, &status, WNOHANG) == p)
          p = -1;
        else
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (p > 0) {
        ::kill(p, SIGKILL);
        ::waitpid(p, nullptr, 0);
        p = -1;
      }
    }
  }

 private:
  std::vector<pid_t> pids_;
};

struct Harness {
  ssl::server_bridge::MonitorClient& monitor;
  ssl::gym::ServerPool& pool;
  Agents& agents;
  std::vector<ssl::gym::RobotKey> keys;

  ssl::gym::FieldTruth truth() const { return ssl::gym::field_truth(monitor.state().truth(), keys); }
  // The monitor steps' clock, as MatchEnv judges by: the game time would stand still whenever
  // the game is stopped, and a wait for it to pass would never end.
  double time_s() const { return monitor.state().sim_time_estimate_s(); }

  // At least one monitor update; a dead agent or server is an error (the measurement would be
  // wrong).
  void next() {
    if (auto u = monitor.update_one(); !u) throw std::runtime_error("monitor: " + u.error().message);
    if (const int a = agents.exited(); a >= 0)
      throw std::runtime_error("ssl-agent " + std::to_string(a + 1) + " exited");
    if (const auto& st = pool.check(0); st.health != ssl::gym::ServerHealth::kHealthy)
      throw std::runtime_error("server: " + st.reason);
  }
  void wait_s(double dt) {
    const double until = time_s() + dt;
    while (time_s() < until) next();
  }
};

void send(Harness& h, const std::string& text) {
  if (auto s = h.monitor.send(text); !s) throw std::runtime_error("trainer: " + s.error().message);
}

bool all_upright(const ssl::gym::FieldTruth& t, std::size_t players) {
  for (std::size_t r = 0; r < players; ++r)
    if (!t.robots[r] || t.uprightness[r] < kUpright) return false;
  return true;
}

// Returns the number of placements it took.
int place(Harness& h, const ssl::gym::SoccerTask& task) {
  const std::size_t players = task.learners.size();
  send(h, tc::play_mode(ssl::server_bridge::PlayMode::kBeforeKickOff));
  h.wait_s(kSettle_s);  // the agents see the mode and beam
  const double give_up = h.time_s() + kGetUpWait_s;
  while (!all_upright(h.truth(), players) && h.time_s() < give_up) h.next();
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    std::string text;
    for (std::size_t r = 0; r < players; ++r) {
      const auto& p = task.learners[r];
      text += tc::agent_move(h.keys[r].unum, h.keys[r].side, {p.position.x(), p.position.y(), kTorsoHeight_m},
                             p.heading_rad);
    }
    text += tc::ball_state({task.ball.x(), task.ball.y(), 0.042}, Eigen::Vector3d::Zero());
    send(h, text);
    h.wait_s(kSettle_s);
    const auto t = h.truth();
    bool placed = t.complete() && (*t.ball - task.ball).norm() < kPlacedBall_m;
    for (std::size_t r = 0; placed && r < players; ++r)
      placed = (*t.robots[r] - task.learners[r].position).norm() < kPlacedRobot_m;
    // As in the env, a robot still lying after the last attempt starts so (get-up is an action).
    if (placed && (all_upright(t, players) || attempt + 1 == kPlacementAttempts)) {
      send(h, tc::play_mode(ssl::server_bridge::PlayMode::kPlayOn));
      return attempt + 1;
    }
  }
  throw std::runtime_error("the players or the ball are not where the trainer put them after " +
                           std::to_string(kPlacementAttempts) + " attempts");
}

struct Episode {
  int passes = 0;
  double length_s = 0;
  const char* end = "time limit";
  int placements = 0;
};

Episode play(Harness& h, const ssl::gym::SoccerTask& task, ssl::gym::TaskJudge& judge, double time_limit_s) {
  const int placements = place(h, task);
  judge.reset();
  Episode e;
  e.placements = placements;
  const double t0 = h.time_s();
  while (true) {
    h.next();
    const double t = h.time_s();
    const ssl::gym::CycleOutcome o = judge.judge(t, h.truth());
    e.passes += o.passes;
    e.length_s = t - t0;
    if (o.end != ssl::gym::TaskEnd::kNone) {
      e.end = o.end == ssl::gym::TaskEnd::kBallOut ? "ball out" : "taker at the ball";
      return e;
    }
    if (e.length_s >= time_limit_s) return e;
  }
}

int run(const Options& o) {
  if (!o.heuristic && !fs::is_regular_file(o.policy)) {
    std::cerr << "bench_policy_match: " << o.policy << ": no such policy file\n";
    return 2;
  }
  if (::access(o.agent.c_str(), X_OK) != 0) {
    std::cerr << "bench_policy_match: " << o.agent << ": not an executable ssl-agent\n";
    return 2;
  }
  const ssl::gym::MatchConfig mc = passing_config(o);
  const ssl::gym::SoccerTask& task = mc.task;
  ssl::gym::PoolConfig pc;
  pc.command = mc.server;
  auto pool = ssl::gym::ServerPool::start(pc);
  if (!pool) {
    std::cerr << "bench_policy_match: server: " << pool.error().message << "\n";
    return 1;
  }
  const ssl::gym::PortPair ports = pool->ports(0);
  ssl::server_bridge::MonitorOptions mo;
  mo.connect.port = ports.monitor;
  auto monitor = ssl::server_bridge::MonitorClient::open(mo);
  if (!monitor) {
    std::cerr << "bench_policy_match: monitor: " << monitor.error().message << "\n";
    return 1;
  }
  char dir_template[] = "/tmp/bench_policy_match.XXXXXX";
  const char* dir = ::mkdtemp(dir_template);
  if (dir == nullptr) throw std::runtime_error("mkdtemp failed");
  const fs::path work(dir);
  std::vector<Eigen::Vector2d> homes;
  for (const auto& p : task.learners) homes.push_back(p.position);
  std::ofstream(work / "formation.xml") << ssl::gym::formation_xml(homes);

  Agents agents;
  std::vector<ssl::gym::RobotKey> keys;
  for (int unum = 1; unum <= task.team_size(); ++unum) {
    std::vector<std::string> args{"--host",
                                  "127.0.0.1",
                                  "--port",
                                  std::to_string(ports.agent),
                                  "--team",
                                  "3dSSL",
                                  "--unum",
                                  std::to_string(unum),
                                  "--type",
                                  std::to_string(mc.robot_type),
                                  "--sync",
                                  "--formation",
                                  (work / "formation.xml").string(),
                                  "--log-level",
                                  "warn"};
    if (!o.heuristic) {
      args.insert(args.end(),
                  {"--policy", o.policy, "--team-size", std::to_string(task.team_size()), "--decision-cycles",
                   std::to_string(mc.min_decision_cycles) + ":" + std::to_string(mc.max_decision_cycles)});
    }
    if (o.sample) args.emplace_back("--sample-actions");
    agents.spawn(o.agent, args, (work / ("agent" + std::to_string(unum) + ".log")).string());
    keys.push_back({ssl::server_bridge::Side::kLeft, unum});
  }
  Harness h{*monitor, *pool, agents, keys};
  // The agents join on their own; the server steps once they all answer.
  const auto join_deadline = Clock::now() + kJoinTimeout;
  while (!h.truth().complete()) {
    if (Clock::now() > join_deadline) throw std::runtime_error("the agents did not all join within 30 s");
    h.next();
  }
  pool->set_step_driven(0, true);

  ssl::gym::TaskJudge judge(task);
  std::vector<double> passes;
  const auto t_start = Clock::now();
  double game_s = 0;
  for (int k = 0; k < o.episodes; ++k) {
    const Episode e = play(h, task, judge, task.time_limit_s);
    passes.push_back(e.passes);
    game_s += e.length_s;
    std::printf("episode %d: %d passes, %.1f s of game time, %s, placed in %d attempt%s\n", k, e.passes,
                e.length_s, e.end, e.placements, e.placements == 1 ? "" : "s");
    std::fflush(stdout);
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  double mean = 0, sq = 0;
  for (double p : passes) mean += p;
  mean /= static_cast<double>(passes.size());
  for (double p : passes) sq += (p - mean) * (p - mean);
  std::printf(
      "passes per episode %.3f ± %.3f (std) over %zu episodes, %s actions; %.0f s of game time in %.0f s "
      "wall\n",
      mean, std::sqrt(sq / static_cast<double>(passes.size())), passes.size(),
      o.heuristic ? "the heuristic team's"
      : o.sample  ? "sampled"
                  : "greedy",
      game_s, wall_s);
  agents.stop();
  pool->stop();
  fs::remove_all(work);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Scores a Passing policy played by ssl-agent processes on the stand-in, with the scenario's judge."};
  Options o;
  ssl::core::LogSettings log_settings;
  log_settings.level = spdlog::level::warn;
  auto* policy =
      app.add_option("--policy", o.policy, "policy.pol trained on soccer/passing")->type_name("FILE");
  auto* heuristic =
      app.add_flag("--heuristic", o.heuristic,
                   "the agents play the heuristic team (no policy), as ssl-eval --baseline heuristic");
  policy->excludes(heuristic);
  heuristic->excludes(policy);
  app.add_option("--agent", o.agent, "the ssl-agent executable")->capture_default_str();
  app.add_option("--episodes", o.episodes, "episodes (default 10)")->check(CLI::Range(1, 100000));
  app.add_option("--time-limit", o.time_limit_s, "game seconds per episode (default 100)")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--seed", o.seed, "the stand-in's seed (default 1)")->check(CLI::Range(0, 2147483647));
  app.add_option("--decision-cycles", o.decision_cycles,
                 "the policy's shortest and longest decision in cycles (default: those it was trained with)")
      ->type_name("MIN:MAX")
      ->check([](const std::string& text) {
        const auto clock = ssl::behaviors::parse_decision_cycles(text);
        return clock ? std::string() : clock.error();
      });
  app.add_option("--noise", o.noise, "vision noise on the stand-in (default true)");
  app.add_flag("--sample-actions", o.sample,
               "draw actions from the policy's softmax (default: the most likely)");
  ssl::core::add_log_options(app, log_settings);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!o.heuristic && o.policy.empty()) {
    std::cerr << "bench_policy_match: --policy FILE or --heuristic is required\n";
    return 2;
  }
  try {
    ssl::core::configure_logging(log_settings);
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "bench_policy_match: error: " << e.what() << "\n";
    return 1;
  }
}
