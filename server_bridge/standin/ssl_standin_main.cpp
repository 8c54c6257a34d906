// ssl-standin: a stand-in for rcssserver3d 0.7.3 that speaks its agent and monitor protocols.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "core/logging/log_options.hpp"
#include "core/logging/logging.hpp"
#include "server_bridge/standin/server/standin_server.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("ssl-standin: an ODE stand-in for rcssserver3d 0.7.3 (agent port 3100, monitor port 3200)");
  ssl::standin::ServerOptions server;
  ssl::standin::SimulationOptions sim;
  ssl::core::LogSettings log_settings;
  std::string noise = "on";
  std::string referee = "full";
  std::string quit_at = "never";
  std::string solver = "tree";
  std::optional<bool> real_time;
  app.add_option("--agent-port", server.agent_port, "agent port (0: any free port)")->capture_default_str();
  app.add_option("--server-port", server.monitor_port, "monitor/trainer port (0: any free port)")->capture_default_str();
  app.add_option("--bind", server.bind_address, "address to listen on")->capture_default_str();
  app.add_flag("--sync", server.sync, "wait for every agent's (syn) before each step");
  app.add_option("--real-time", real_time, "pace cycles to the wall clock (default: on, off with --sync)");
  app.add_option("--seed", sim.seed, "random seed for noise")->capture_default_str();
  app.add_option("--noise", noise, "vision and beam noise")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  app.add_flag("--ground-truth", sim.ground_truth, "send mypos/myorien/ballpos in See");
  app.add_option("--referee", referee, "full: the referee rules; off: hold the trainer's play mode")
      ->check(CLI::IsMember({"full", "off"}))
      ->capture_default_str();
  app.add_option("--quit-at", quit_at, "quit when the game is over")
      ->check(CLI::IsMember({"GameOver", "never"}))
      ->capture_default_str();
  app.add_option("--solver", solver,
                 "tree: robots touching only the field are solved over their joint trees; ode: ODE's dense "
                 "solver steps everything (the same equations, several times slower)")
      ->check(CLI::IsMember({"tree", "ode"}))
      ->capture_default_str();
  ssl::core::add_log_options(app, log_settings);
  CLI11_PARSE(app, argc, argv);

  try {
    ssl::core::configure_logging(log_settings);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ssl-standin: %s\n", e.what());
    return 2;
  }
  sim.noise = noise == "on";
  sim.referee = referee == "full";
  sim.tree_solver = solver == "tree";
  server.real_time = real_time.value_or(!server.sync);
  server.quit_at_game_over = quit_at == "GameOver";
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);

  auto log = ssl::core::logger("standin");
  try {
    ssl::standin::StandinServer s(server, sim);
    log->info("listening on {}: agents {}, monitors {}{}{}", server.bind_address, s.agent_port(), s.monitor_port(),
              server.sync ? ", sync mode" : "", server.real_time ? ", real time" : "");
    s.run(g_stop);
    const auto& game = s.simulation();
    log->info("stopped after {} cycles: {} at {:.2f} s of game time, score {}:{}", s.cycles(),
              ssl::server_bridge::play_mode_name(game.play_mode()), game.game_time_s(), game.score_left(),
              game.score_right());
  } catch (const std::exception& e) {
    log->critical("{}", e.what());
    return 1;
  }
  return 0;
}
