#include "learning/apps/eval_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/logging/log_options.hpp"
#include "envs/api/env_error.hpp"
#include "envs/api/episode_rollout.hpp"
#include "envs/api/random_policy.hpp"
#include "learning/a3c3/evaluation.hpp"
#include "learning/a3c3/trainer.hpp"
#include "learning/io/checkpoint.hpp"
#include "learning/io/policy_export.hpp"

namespace ssl::learning {

namespace {

void print(const char* who, const EvaluationResult& r, std::uint64_t seed, const char* mode,
           const std::vector<std::string>& metric_names) {
  std::cout << who << ": mean return " << r.mean << " ± " << r.stddev << " (std) over " << r.returns.size()
            << " episodes from seed " << seed << ", " << mode << "\n";
  // An env's counters say what the return is made of (a soccer match's passes and game time).
  std::vector<double> column(r.steps.begin(), r.steps.end());
  MeanStd m = mean_std(column);
  std::cout << "  steps " << m.mean << " ± " << m.stddev;
  for (std::size_t k = 0; k < metric_names.size() && !r.metrics.empty(); ++k) {
    column.clear();
    for (const auto& episode : r.metrics) column.push_back(episode[k]);
    m = mean_std(column);
    std::cout << ", " << metric_names[k] << " " << m.mean << " ± " << m.stddev;
  }
  std::cout << "\n";
}

EvaluationResult run_baseline(envs::MultiAgentEnv& env, envs::JointPolicy& controller, int episodes,
                              std::uint64_t seed) {
  EvaluationResult r;
  for (int k = 0; k < episodes; ++k) {
    const envs::EpisodeResult e = envs::run_episode(env, controller, seed + static_cast<std::uint64_t>(k));
    r.returns.push_back(e.episode_return);
    r.steps.push_back(e.steps);
    r.metrics.push_back(e.metrics);
  }
  summarize(r);
  return r;
}

bool is_experiment_file(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".xml") == 0;
}

}  // namespace

int eval_command(int argc, char** argv, const envs::EnvRegistry& registry) {
  CLI::App app{"Scores a trained policy over test episodes."};
  std::string checkpoint_file;
  int episodes = 100;
  std::uint64_t seed = 1;
  bool greedy = false;
  bool heuristic = false;
  std::vector<std::string> baselines;
  std::string csv;
  core::LogSettings log_settings;
  app.add_option("checkpoint", checkpoint_file,
                 "a policy.pol or checkpoint.ckpt written by ssl-train, or an experiment .xml to score baselines only")
      ->required()
      ->type_name("CHECKPOINT");
  app.add_option("--episodes", episodes, "test episodes (default 100)")->check(CLI::Range(1, 10'000'000));
  app.add_option("--seed", seed, "seed of the first episode; episode k uses seed + k (default 1)");
  app.add_flag("--greedy", greedy, "take the most likely action instead of sampling");
  app.add_flag("--heuristic", heuristic, "also score the environment's heuristic on the same episodes");
  app.add_option("--baseline", baselines,
                 "also score a baseline on the same episodes: heuristic (the env's own) or random (uniform actions); "
                 "may be given more than once")
      ->check(CLI::IsMember({"heuristic", "random"}))
      ->type_name("heuristic|random");
  app.add_option("--csv", csv, "write every episode's return to this file")->type_name("FILE");
  std::vector<std::string> env_overrides;
  app.add_option("--set", env_overrides,
                 "score on a changed environment: env.param.NAME=value (e.g. a baseline's option); may be repeated")
      ->type_name("env.param.NAME=value");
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
    if (heuristic && std::find(baselines.begin(), baselines.end(), "heuristic") == baselines.end())
      baselines.insert(baselines.begin(), "heuristic");
    // An experiment file with no baseline to score is taken for a damaged policy file, and
    // the error says it is not one.
    const bool baselines_only = is_experiment_file(checkpoint_file) && !baselines.empty();
    if (baselines_only) {
      // Nothing to read but the experiment itself, below.
    } else if (auto p = policy_from_any_file(checkpoint_file)) {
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
    // Only the environment may change: the networks must stay those the weights were made for.
    for (const auto& o : env_overrides) {
      if (o.rfind("env.param.", 0) != 0) {
        throw core::ConfigError(checkpoint_file, 0, "--set '" + o + "': ssl-eval changes env.param.NAME values only");
      }
    }
    const Experiment e = baselines_only ? load_experiment(checkpoint_file, env_overrides)
                                        : parse_experiment(experiment_xml, checkpoint_file + " (embedded experiment)",
                                                           env_overrides);
    const auto params = env_params(e);
    auto env = registry.make(e.env_name, params);
    const A3c3Model model(env_sizes(env->spec()), e.a3c3);
    std::vector<float> flat;
    if (baselines_only) {
      // Nothing to load: only baselines are scored.
    } else if (policy_file) {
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
    const auto& metric_names = env->spec().metric_names;
    std::cout << e.name << " (" << e.env_name;
    if (!baselines_only) std::cout << ", trained " << trained_episodes << " episodes, " << trained_steps << " env steps";
    std::cout << ")\n";
    std::vector<std::pair<std::string, EvaluationResult>> scored;
    if (!baselines_only) {
      scored.emplace_back("policy", evaluate_policy(model, e.a3c3, flat, *env, episodes, seed, greedy));
      print("policy", scored.back().second, seed, greedy ? "greedy" : "sampled", metric_names);
    }
    for (const std::string& b : baselines) {
      EvaluationResult r;
      if (b == "random") {
        envs::RandomPolicy controller(env->spec().num_actions);
        r = run_baseline(*env, controller, episodes, seed);
      } else if (registry.entry(e.env_name).make_heuristic) {
        auto controller = registry.make_heuristic(e.env_name, params);
        r = run_baseline(*env, *controller, episodes, seed);
      } else if (const envs::EnvParams* own = registry.heuristic_params(e.env_name)) {
        // The env's players run the heuristic themselves; the actions given are ignored.
        envs::EnvParams with = params;
        for (const auto& [name, value] : own->values()) with.set(name, value);
        auto heuristic_env = registry.make(e.env_name, with);
        envs::RandomPolicy ignored(heuristic_env->spec().num_actions);
        r = run_baseline(*heuristic_env, ignored, episodes, seed);
      } else {
        throw envs::EnvError("environment '" + e.env_name + "' has no heuristic");
      }
      print(b.c_str(), r, seed, b == "random" ? "uniform actions" : "its own rule", metric_names);
      scored.emplace_back(b, std::move(r));
    }
    if (!csv.empty()) {
      std::ofstream out(csv);
      out << "episode,seed";
      for (const auto& [who, r] : scored) out << ',' << who << "_return";
      out << "\n";
      for (int k = 0; k < episodes; ++k) {
        out << k << ',' << seed + static_cast<std::uint64_t>(k);
        for (const auto& [who, r] : scored) out << ',' << r.returns[static_cast<std::size_t>(k)];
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
