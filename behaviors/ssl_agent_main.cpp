// ssl-agent: one NAO player of the 3dSSL team for rcssserver3d 0.7.3 (or ssl-standin).
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <optional>

#include "behaviors/player/agent_loop.hpp"
#include "core/logging/log_options.hpp"
#include "core/logging/logging.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("ssl-agent: a 3dSSL NAO player (heuristic strategy, or a trained policy with --policy)");
  ssl::behaviors::AgentLoopOptions options;
  ssl::core::LogSettings log_settings;
  std::string policy;
  std::string formation_file;
  app.add_option("--host", options.host, "server address")->capture_default_str();
  app.add_option("--port", options.port, "agent port")->capture_default_str();
  app.add_option("--team", options.team, "team name")->capture_default_str();
  app.add_option("--unum", options.unum, "uniform number 1-11 (0: the server picks)")
      ->check(CLI::Range(0, 11))
      ->capture_default_str();
  app.add_option("--type", options.type, "NAO hetero type 0-4")->check(CLI::Range(0, 4))->capture_default_str();
  app.add_option("--policy", policy, "trained policy file (actor + communicator)");
  app.add_option("--formation", formation_file, "formation XML file (default: the shipped 11-player formation)");
  app.add_flag("--sync", options.sync, "sync mode: send (syn) every cycle");
  ssl::core::add_log_options(app, log_settings);
  CLI11_PARSE(app, argc, argv);

  try {
    ssl::core::configure_logging(log_settings);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ssl-agent: %s\n", e.what());
    return 2;
  }
  auto log = ssl::core::logger("behaviors");
  if (!policy.empty()) {
    // learning/ has no inference-only policy file loader yet (only training checkpoints).
    log->critical("--policy {}: policy files are not supported yet; run without --policy for the heuristic team",
                  policy);
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);
  try {
    std::optional<ssl::behaviors::Formation> formation;
    if (!formation_file.empty()) {
      formation = ssl::behaviors::load_formation(formation_file);
      options.formation = &*formation;
    }
    const auto r = ssl::behaviors::run_agent(options, g_stop);
    if (!r.joined) {
      log->critical("{}", r.end_reason);
      return 1;
    }
    log->info("unum {} type {}: {} cycles, {} failed, {} skipped messages, {} kicks, {} get-ups; think time p50 {:.3f} ms "
              "p99 {:.3f} ms; ended: {}",
              r.unum, options.type, r.cycles, r.failed_cycles, r.skipped_messages, r.kicks, r.get_ups,
              1e3 * r.think.quantile(0.5), 1e3 * r.think.quantile(0.99), r.end_reason);
  } catch (const std::exception& e) {
    log->critical("{}", e.what());
    return 1;
  }
  return 0;
}
