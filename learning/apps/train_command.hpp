#pragma once
// The `ssl-train EXPERIMENT.xml [--set key=value ...] [--resume CHECKPOINT]` command, written
// against any environment registry so that it stays in the learning layer; the binary that
// fills the registry with concrete environments sits above it (apps/ssl_train.cpp).
#include "envs/api/env_registry.hpp"

namespace ssl::learning {

// Returns the process exit code: 0 done, 1 a failed run (bad experiment, divergence, I/O),
// 2 bad command line.
int train_command(int argc, char** argv, const envs::EnvRegistry& registry);

}  // namespace ssl::learning
