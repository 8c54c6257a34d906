#include "learning/apps/eval_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include "core/logging/log_options.hpp"
#include "envs/api/episode_rollout.hpp"
#include "learning/a3c3/evaluation.hpp"
#include "learning/a3c3/trainer.hpp"
#include "learning/io/checkpoint.hpp"
#include "learning/io/policy_export.hpp"

namespace ssl::learning {

namespace {

void print(const char* who, const EvaluationResult& r, std::uint64_t seed, const char* mode) {
  std::cout << who << ": mean return " << r.mean << " ± " << r.stddev << " (std) over " << r.returns.size()
            << " episodes from seed " << seed << ", " << mode << "\n";
}

}  // namespace

int eval_command(int argc, char** argv, const envs::EnvRegistry& registry) {
  CLI::App app{"Scores a trained policy over test episodes."};
  std::string checkpoint_file;
  int episodes = 100;
  std::uint64_t seed = 1;
  bool greedy = false;
  bool heuristic = false;
  std::string csv;
  core::LogSettings log_settings;
  app.add_option("checkpoint", checkpoint_file, "a policy.pol or checkpoint.ckpt written by ssl-train")
      ->required()
      ->type_name("CHECKPOINT");
  app.add_option("--episodes", episodes, "test episodes (default 100)")->check(CLI::Range(1, 10'000'000));
  app.add_option("--seed", seed, "seed of the first episode; episode k uses seed + k (default 1)");
  app.add_flag("--greedy", greedy, "take the most likely action instead of sampling");
  app.add_flag("--heuristic", heuristic, "also score the environment's heuristic on the same episodes");
  app.add_option("--csv", csv, "write every episode's return to this file")->type_name("FILE");
  core::add_log_options(app, log_settings);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    core::configure_logging(log_settings);
    // A policy file (either format), else a training checkpoint.
    std::string experiment_xml;
    std::int64_t trained_episodes = 0;
    std::int64_t trained_steps = 0;
    std::optional<PolicyFile> policy_file;
    std::optional<Checkpoint> checkpoint;
    if (auto p = policy_from_any_file(checkpoint_file)) {
      policy_file = std::move(*p);
      experiment_xml = policy_file->experiment_xml;
      trained_episodes = policy_file->episodes;
      trained_steps = policy_file->env_steps;
    } else if (p.error().kind == PolicyErrorKind::kWrongKind) {
      checkpoint = read_checkpoint(checkpoint_file);
      experiment_xml = checkpoint->experiment_xml;
      trained_episodes = checkpoint->episodes;
      trained_steps = checkpoint->env_steps;
    } else {
      throw CheckpointError(p.error().message);
    }
    const Experiment e = parse_experiment(experiment_xml, checkpoint_file + " (embedded experiment)");
    const auto params = env_params(e);
    auto env = registry.make(e.env_name, params);
    const A3c3Model model(env_sizes(env->spec()), e.a3c3);
    std::vector<float> flat;
    if (policy_file) {
      if (policy_file->env_name != env->spec().name || policy_file->observation_size != env->spec().observation_size ||
          policy_file->actions != env->spec().num_actions) {
        throw CheckpointError(checkpoint_file + ": made for " + policy_file->env_name + " (observation " +
                              std::to_string(policy_file->observation_size) + ", " +
                              std::to_string(policy_file->actions) + " actions), the registry now builds '" +
                              observation_layout(env->spec()) + "'");
      }
      const auto version = static_cast<std::uint32_t>(env->spec().observation_version);
      if (policy_file->observation_version != kUnknownObservationVersion && policy_file->observation_version != version) {
        throw CheckpointError(checkpoint_file + ": observation layout version " +
                              std::to_string(policy_file->observation_version) + ", the environment now has " +
                              std::to_string(version));
      }
      flat = model_parameters(model, *policy_file, checkpoint_file);
    } else {
      if (observation_layout(env->spec()) != checkpoint->observation_layout) {
        throw CheckpointError(checkpoint_file + ": trained for '" + checkpoint->observation_layout +
                              "', the registry now builds '" + observation_layout(env->spec()) + "'");
      }
      if (checkpoint->optimizer.params.size() != model.parameter_count()) {
        throw CheckpointError(checkpoint_file + ": holds " + std::to_string(checkpoint->optimizer.params.size()) +
                              " parameters, the networks of its experiment need " +
                              std::to_string(model.parameter_count()));
      }
      flat = checkpoint->optimizer.params;
    }
    const EvaluationResult policy = evaluate_policy(model, e.a3c3, flat, *env, episodes, seed, greedy);
    std::cout << e.name << " (" << e.env_name << ", trained " << trained_episodes << " episodes, " << trained_steps
              << " env steps)\n";
    print("policy", policy, seed, greedy ? "greedy" : "sampled");
    EvaluationResult baseline;
    if (heuristic) {
      auto controller = registry.make_heuristic(e.env_name, params);
      for (int k = 0; k < episodes; ++k) {
        baseline.returns.push_back(envs::run_episode(*env, *controller, seed + static_cast<std::uint64_t>(k)).episode_return);
      }
      summarize(baseline);
      print("heuristic", baseline, seed, "its own rule");
    }
    if (!csv.empty()) {
      std::ofstream out(csv);
      out << "episode,seed,policy_return" << (heuristic ? ",heuristic_return" : "") << "\n";
      for (int k = 0; k < episodes; ++k) {
        out << k << ',' << seed + static_cast<std::uint64_t>(k) << ',' << policy.returns[static_cast<std::size_t>(k)];
        if (heuristic) out << ',' << baseline.returns[static_cast<std::size_t>(k)];
        out << '\n';
      }
      if (!out) throw std::runtime_error(csv + ": cannot write");
    }
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "ssl-eval: error: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace ssl::learning
