#pragma once
// The POC suite in the registry (envs.md 3.1-3.4): "poc/hidden_reward", "poc/navigation",
// "poc/pursuit" and "poc/traffic", each with its typed parameters (defaults as the original
// launchers pass them) and its centralized heuristic controller.
#include "envs/api/env_registry.hpp"

namespace ssl::envs::poc {

void register_poc_envs(EnvRegistry& registry);

// A registry holding only the POC suite.
EnvRegistry poc_registry();

}  // namespace ssl::envs::poc
