#pragma once
// The shapes of the A3C3 sub-networks and their places in one flat parameter vector:
// [actor trunk | policy head | critic trunk | value head | communicator]. The actor-critic
// update touches the first contiguous range, the communicator update the last (a3c3.md §1.4:
// only the communicator gets the regression gradient), so both are one ParamRange of the shared
// Adam. The agent index is not an input: all agents share these parameters (a3c3.md §1.1).
#include <cstddef>
#include <optional>
#include <span>

#include "learning/a3c3/a3c3_config.hpp"
#include "learning/nn/init.hpp"
#include "learning/nn/mlp.hpp"
#include "learning/optim/adam.hpp"

namespace ssl::learning {

// What the environment fixes: per-agent sizes (envs/api EnvSpec).
struct A3c3EnvSizes {
  int observation = 0;
  int central_observation = 0;
  int actions = 0;
  int senders = 0;  // S slots of C values in the received-message input
  int agents = 0;   // N; needed only when the critic sees the other agents' actions

  friend bool operator==(const A3c3EnvSizes&, const A3c3EnvSizes&) = default;
};

class A3c3Model {
 public:
  // Throws std::invalid_argument on impossible sizes.
  A3c3Model(const A3c3EnvSizes& env, const A3c3Config& config);

  const A3c3EnvSizes& env() const { return env_; }
  int comm_size() const { return comm_size_; }
  bool communicates() const { return comm_size_ > 0; }
  CriticKind critic() const { return critic_; }
  int received_size() const { return env_.senders * comm_size_; }  // S·C
  int actor_input_size() const { return env_.observation + received_size(); }
  // The centralized critic's input column: [central observation | one-hot actions of the other
  // N-1 agents in agent order | received messages | own observation], the last three only when
  // configured.
  int critic_action_inputs() const { return critic_actions_ ? (env_.agents - 1) * env_.actions : 0; }
  int critic_message_inputs() const { return critic_messages_ ? received_size() : 0; }
  int critic_observation_inputs() const { return critic_observation_ ? env_.observation : 0; }
  int critic_input_size() const {
    return env_.central_observation + critic_action_inputs() + critic_message_inputs() + critic_observation_inputs();
  }
  bool critic_has_extra_inputs() const { return critic_actions_ || critic_messages_ || critic_observation_; }

  const MlpShape& actor_trunk() const { return actor_trunk_; }
  const MlpShape& policy_head() const { return policy_head_; }
  const MlpShape& critic_trunk() const { return critic_trunk_; }  // meaningful for kCentral only
  const MlpShape& value_head() const { return value_head_; }
  const MlpShape& communicator() const { return communicator_; }  // meaningful when communicates()

  std::size_t actor_trunk_offset() const { return 0; }
  std::size_t policy_head_offset() const { return actor_trunk_.parameter_count(); }
  std::size_t critic_trunk_offset() const { return policy_head_offset() + policy_head_.parameter_count(); }
  std::size_t value_head_offset() const { return critic_trunk_offset() + critic_size_; }
  // The communicator starts on a 16-float (64-byte) boundary, so that both Adam ranges start
  // aligned and the optimizer runs in place (see adam.hpp); the gap is never updated.
  std::size_t communicator_offset() const { return (actor_critic_end() + 15) / 16 * 16; }
  std::size_t parameter_count() const { return communicator_offset() + comm_params_; }

  ParamRange actor_critic_range() const { return {0, actor_critic_end()}; }
  ParamRange communicator_range() const { return {communicator_offset(), comm_params_}; }

  // Decision 11 / a3c3.md §1.1: Xavier weights and biases, 0.01-norm policy head, value head of
  // norm 1 (so the value bias starts at ±1).
  template <class T>
  void initialize(Rng& rng, std::span<T> params) const;

 private:
  std::size_t actor_critic_end() const { return value_head_offset() + value_head_.parameter_count(); }

  A3c3EnvSizes env_;
  int comm_size_;
  CriticKind critic_;
  bool critic_actions_;
  bool critic_messages_;
  bool critic_observation_;
  MlpShape actor_trunk_;
  MlpShape policy_head_;
  MlpShape critic_trunk_;
  MlpShape value_head_;
  MlpShape communicator_;
  std::size_t critic_size_ = 0;
  std::size_t comm_params_ = 0;
};

}  // namespace ssl::learning
