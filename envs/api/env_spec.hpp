#pragma once
// What does not change while an environment runs: its sizes and reward semantics (the "model"
// half of CONVENTIONS.md's model/data split). Every agent of an environment has the same
// spaces, because all agents of a team share one network (a3c3.md 1.1).
#include <string>
#include <vector>

namespace ssl::envs {

// How the env's rewards are meant (a3c3.md 1.3, spread_rewards): per-agent rewards are
// trained per agent and logged as their sum; a team reward is one scalar copied to every
// agent and logged once.
enum class RewardKind { kPerAgent, kTeam };

struct EnvSpec {
  std::string name;                  // the registry name, e.g. "poc/pursuit"
  int num_agents = 0;                // N
  int observation_size = 0;          // per agent, what the actor sees
  int num_actions = 0;               // discrete actions 0..num_actions-1
  int central_observation_size = 0;  // per agent, what the centralized critic sees
  int num_senders = 0;               // S: message slots per receiver in the delivery map
  RewardKind reward_kind = RewardKind::kTeam;
  // The worker's cap on episode length (a3c3.md 4); reaching it truncates. 0 means no cap.
  int max_episode_steps = 0;
  // Names of the per-step counters in TimeStep::metrics (e.g. Pursuit's "time_chasing").
  std::vector<std::string> metric_names;
  // The version of the observation's layout (order, scaling, meaning of each value), stored in
  // policy files so that a deployment can refuse a policy trained on another layout. An env
  // bumps it when its observation changes; 0 means undeclared.
  int observation_version = 0;

  friend bool operator==(const EnvSpec&, const EnvSpec&) = default;
};

}  // namespace ssl::envs
