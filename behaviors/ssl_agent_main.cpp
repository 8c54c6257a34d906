// ssl-agent: one NAO player of the 3dSSL team for rcssserver3d 0.7.3 (or ssl-standin).
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>

#include "behaviors/player/agent_loop.hpp"
#include "behaviors/team/decision_clock.hpp"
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
  ssl::behaviors::PolicyStrategyOptions policy_options;
  std::string decision_cycles;  // empty: the policy's own
  app.add_option("--host", options.host, "server address")->capture_default_str();
  app.add_option("--port", options.port, "agent port")->capture_default_str();
  app.add_option("--team", options.team, "team name")->capture_default_str();
  app.add_option("--unum", options.unum, "uniform number 1-11 (0: the server picks)")
      ->check(CLI::Range(0, 11))
      ->capture_default_str();
  app.add_option("--type", options.type, "NAO hetero type 0-4")->check(CLI::Range(0, 4))->capture_default_str();
  app.add_option("--policy", policy, "trained policy file (actor + communicator); default: the heuristic team");
  app.add_option("--team-size", policy_options.team_size,
                 "players of the policy's team: its action layout and message slots (with --policy)")
      ->check(CLI::Range(1, 11))
      ->capture_default_str();
  app.add_flag("--sample-actions", policy_options.sample,
               "with --policy: draw actions from the policy's probabilities instead of the most likely one");
  app.add_option(
         "--decision-cycles", decision_cycles,
         "with --policy: MIN:MAX, the shortest and longest decision in 20 ms cycles; a new decision in "
         "between when the running behaviour is done (as the training environment decides); default: the "
         "lengths the policy was trained with (its embedded experiment)")
      ->check([](const std::string& text) {
        const auto clock = ssl::behaviors::parse_decision_cycles(text);
        return clock ? std::string() : clock.error();
      })
      ->type_name("MIN:MAX");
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
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);
  try {
    std::optional<ssl::behaviors::Formation> formation;
    if (!formation_file.empty()) {
      formation = ssl::behaviors::load_formation(formation_file);
      options.formation = &*formation;
    }
    if (!policy.empty()) {
      // A policy that does not fit this agent's observation, actions or say channel is refused
      // before joining, rather than playing nonsense.
      policy_options.seed = static_cast<std::uint64_t>(options.unum) + 1;
      if (!decision_cycles.empty()) {
        policy_options.decision_clock =
            *ssl::behaviors::parse_decision_cycles(decision_cycles);  // checked by CLI
      }
      auto p = ssl::behaviors::PolicyStrategy::load(policy, formation ? *formation : ssl::behaviors::default_formation(),
                                                    policy_options);
      if (!p) {
        log->critical("--policy: {}", p.error());
        return 2;
      }
      options.policy = std::make_shared<ssl::behaviors::PolicyStrategy>(std::move(*p));
      log->info("policy {}: {} actions for a team of {}, messages of {} values, decisions of {} to {} cycles",
                policy, options.policy->actions().size(), policy_options.team_size,
                options.policy->policy().message_size(), options.policy->clock().min_cycles,
                options.policy->clock().max_cycles);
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
