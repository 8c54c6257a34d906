#pragma once
// A training run of an experiment (DESIGN.md, "Data that flows through training"): worker
// threads, each with its own env instance and local networks, applying their gradients to the
// shared global parameters (Hogwild or locked, see shared_parameters.hpp); a metrics CSV written
// as episodes finish; checkpoints written atomically every `checkpoint_every` episodes and at the
// end; a live progress line. With one worker the run is bit-reproducible from the experiment's
// seed, and resuming from a checkpoint continues it identically.
//
// Files in the output folder: experiment.xml (resolved), metrics.csv, checkpoint.ckpt (training
// state), policy.pol (actor and communicator only, policy/policy_file.hpp, for ssl-eval and agents).
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>

#include "envs/api/env_registry.hpp"
#include "learning/a3c3/a3c3_model.hpp"
#include "learning/experiment/experiment.hpp"

namespace ssl::learning {

struct TrainingReport {
  std::int64_t episodes = 0;   // over all workers, resumed ones included
  std::int64_t env_steps = 0;
  double seconds = 0.0;        // wall time of this invocation
  double mean_return_100 = 0.0;
};

struct TrainerOptions {
  std::ostream* progress = nullptr;  // where the live progress line goes (nullptr: nowhere)
  double progress_interval_s = 1.0;
  bool progress_overwrites = true;  // '\r' on a terminal; one line per interval otherwise
  std::optional<std::filesystem::path> resume_from;  // a checkpoint.ckpt
};

// The sizes the networks are built for, from the env's spec.
A3c3EnvSizes env_sizes(const envs::EnvSpec& spec);
// "name obs=.. central=.. actions=.. senders=.." — what a policy file must match.
std::string observation_layout(const envs::EnvSpec& spec);
envs::EnvParams env_params(const Experiment& experiment);

// Runs the experiment to its budget. Throws core::ConfigError / envs::EnvError for a bad setup,
// CheckpointError for an unusable resume file, TrainingDiverged when a loss turns non-finite
// (the last checkpoint written stays the last good one).
TrainingReport train(const Experiment& experiment, const envs::EnvRegistry& registry, const TrainerOptions& options);

}  // namespace ssl::learning
