#pragma once
// The `ssl-eval CHECKPOINT --episodes N --seed S [--greedy] [--heuristic]` command: scores a
// policy or checkpoint file over N test episodes of the environment it was trained on, and with
// --heuristic the environment's hand-written controller on the same episodes.
#include "envs/api/env_registry.hpp"

namespace ssl::learning {

int eval_command(int argc, char** argv, const envs::EnvRegistry& registry);

}  // namespace ssl::learning
