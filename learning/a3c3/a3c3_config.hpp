#pragma once
// Every hyperparameter of A3C3 and every switch of the Decisions table (a3c3.md, "Decisions for
// our implementation"), as one value. Defaults are the code values common to all environments
// (a3c3.md §4) and our fixes; each `original_*` flag restores the original's behaviour.
#include <algorithm>
#include <cstdint>

#include "learning/nn/activation.hpp"
#include "learning/optim/adam.hpp"

namespace ssl::learning {

// Centralized critic on the env's central observation (A3C3), or the A3C2 local critic: a value
// head on the actor's second hidden layer, sharing its trunk (a3c3.md §1.1).
enum class CriticKind { kCentral, kLocal };

struct A3c3Config {
  // Networks (a3c3.md §1.1): communicator obs -> H_c -> C (tanh); actor [obs, msgs] -> H1 -> H2
  // -> |A| (softmax); critic central -> H1 -> H2 -> 1. C = 0 is the no-communication ablation.
  int comm_size = 0;
  int comm_hidden = 40;
  int hidden1 = 80;
  int hidden2 = 40;
  Activation hidden_activation = Activation::kRelu;
  CriticKind critic = CriticKind::kCentral;
  // The original's option `critic` (a3c3.md §1.1): the centralized critic also sees the other
  // N-1 agents' one-hot current actions (so V is V(s, a_-i)) and/or the agent's received-message
  // vector. Off by default everywhere.
  bool critic_actions = false;
  bool critic_messages = false;
  // Beyond the original: the critic also sees the agent's own local observation. Where rewards
  // are per agent (Hidden Reward, a3c3.md §1.3 spread_rewards) but every agent gets the same
  // central observation, the critic cannot tell whose return it is predicting without it, and
  // its V is the team's mean, not the agent's.
  bool critic_observation = false;

  // Training (a3c3.md §1.3, §4).
  double gamma = 0.9;
  int n_step = 25;
  double entropy_coef = 0.01;
  // Beyond the original: the entropy weight goes linearly from entropy_coef to
  // entropy_coef_final over the run's first entropy_anneal_steps env steps (0: constant), for
  // an exploring start that commits later, in one run (docs/results/poc.md measures it).
  double entropy_coef_final = 0.0;
  std::int64_t entropy_anneal_steps = 0;
  double value_coef = 0.5;  // on value_loss = 0.5 Σ (R - V)^2, so 0.25 on the squared TD errors
  double clip_norm = 40.0;
  double policy_clip_min = 1e-20;  // π is clipped to [1e-20, 1] inside the log
  AdamConfig adam;

  // Channel (a3c3.md §1.2; all 0 by default).
  double comm_noise = 0.0;        // σ of one N(0, σ) draw added to all channels of a message
  double delivery_failure = 0.0;  // per (receiver, sender) pair and step
  double jumble = 0.0;            // per received non-zero slot and step

  // Decisions 1-4: false = our fix (default), true = the original's behaviour.
  bool original_credit_map = false;     // 1: route credit through the map one step late
  bool original_carry_training = false; // 2: train the carried-over entry twice
  bool original_timeout_terminal = false;  // 3: a time-out bootstraps with 0
  // 4: false = sums and one Adam step per agent from the same stale weights (replicated);
  //    true = mean losses and one summed step per segment (the option beside it).
  bool pooled_update = false;
};

// The entropy weight after `env_steps` steps of the run (all workers).
inline double entropy_coef_at(const A3c3Config& c, std::int64_t env_steps) {
  if (c.entropy_anneal_steps <= 0) return c.entropy_coef;
  const double f =
      std::min(1.0, static_cast<double>(env_steps) / static_cast<double>(c.entropy_anneal_steps));
  return c.entropy_coef + f * (c.entropy_coef_final - c.entropy_coef);
}

}  // namespace ssl::learning
