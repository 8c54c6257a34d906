#pragma once
// The `ssl-eval CHECKPOINT|EXPERIMENT.xml --episodes N --seed S [--greedy] [--baseline
// heuristic|random]...` command: scores a policy or checkpoint file over N test episodes of the
// environment it was trained on, and each baseline on the same episodes: the environment's
// heuristic (a controller, or the env's players deciding for themselves,
// EnvRegistry::heuristic_params) or uniformly random actions. Given an experiment file, it
// scores only the baselines. --heuristic is --baseline heuristic. Each line gives the mean ±
// std of the return, the steps and the env's counters per episode.
#include "envs/api/env_registry.hpp"

namespace ssl::learning {

int eval_command(int argc, char** argv, const envs::EnvRegistry& registry);

}  // namespace ssl::learning
