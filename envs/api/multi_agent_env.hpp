#pragma once
// The multi-agent environment interface the learner programs against, with Gymnasium /
// PettingZoo-parallel semantics: reset(seed) starts an episode, step() moves every agent at
// once. The base class owns what every environment shares (input checks, the step cap, the
// episode's generator, message routing, the reused TimeStep buffers); an environment only
// draws its start state and applies a joint action.
#include <cstdint>
#include <memory>
#include <span>

#include "envs/api/env_spec.hpp"
#include "envs/api/rng.hpp"
#include "envs/api/time_step.hpp"

namespace ssl::envs {

class MultiAgentEnv {
 public:
  virtual ~MultiAgentEnv() = default;
  MultiAgentEnv& operator=(const MultiAgentEnv&) = delete;

  const EnvSpec& spec() const { return spec_; }

  // Starts an episode. The env's generator is re-seeded from `seed`, so an episode played
  // with the same actions is bit-identical. `message_size` (C) only sizes the all-zero
  // received_messages of step 0. The returned reference stays valid until the next call.
  const TimeStep& reset(std::uint64_t seed, int message_size = 0);

  // Moves every agent. actions: N entries in [0, num_actions). messages: the N x C messages
  // sent at this step (any C >= 0, or an empty matrix for none); they come back routed, as
  // TimeStep::received_messages, for the next step. Throws std::invalid_argument on bad
  // input and std::logic_error when no episode is running (before reset, or after done()).
  const TimeStep& step(std::span<const int> actions, const AgentMatrix& messages);
  const TimeStep& step(std::span<const int> actions);

  // The result of the last reset() or step().
  const TimeStep& last() const { return current_; }
  bool episode_running() const { return running_; }

  // An independent copy, state and generator included (a worker thread owns its copies).
  virtual std::unique_ptr<MultiAgentEnv> clone() const = 0;

 protected:
  explicit MultiAgentEnv(EnvSpec spec);
  MultiAgentEnv(const MultiAgentEnv&) = default;

  // Draws the start state from rng() and writes observations, central_observations and
  // delivery (buffers are already sized; active is all 1 and an env may clear entries).
  virtual void on_reset(TimeStep& out) = 0;
  // Applies a checked joint action and writes observations, central_observations, rewards
  // (all N entries, the same value for a team reward), terminated, delivery and metrics, and
  // where the env needs them truncated, aborted and active. rewards and metrics arrive zeroed,
  // terminated, truncated and aborted false, active all 1.
  virtual void on_step(std::span<const int> actions, TimeStep& out) = 0;

  Rng& rng() { return rng_; }
  // For an env that lets a caller place its state mid-episode (hand-worked tests, replays):
  // it rewrites the observations of the running step in place.
  TimeStep& current() { return current_; }

 private:
  void check_actions(std::span<const int> actions) const;
  void begin_step();
  const TimeStep& finish_step(const AgentMatrix* messages);

  EnvSpec spec_;
  Rng rng_;
  TimeStep current_;
  bool running_ = false;
};

}  // namespace ssl::envs
