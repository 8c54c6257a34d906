#include "learning/a3c3/a3c3_model.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ssl::learning {

namespace {

MlpShape trunk(int input, const A3c3Config& c) {
  return MlpShape(input, {{c.hidden1, c.hidden_activation}, {c.hidden2, c.hidden_activation}});
}

}  // namespace

A3c3Model::A3c3Model(const A3c3EnvSizes& env, const A3c3Config& config)
    : env_(env),
      comm_size_(config.comm_size),
      critic_(config.critic),
      critic_actions_(config.critic_actions),
      critic_messages_(config.critic_messages),
      critic_observation_(config.critic_observation) {
  if (env.observation <= 0 || env.actions <= 0 || env.senders < 0 || config.comm_size < 0) {
    throw std::invalid_argument("A3c3Model: observation " + std::to_string(env.observation) + ", actions " +
                                std::to_string(env.actions) + ", senders " + std::to_string(env.senders) +
                                ", message size " + std::to_string(config.comm_size) + " cannot make a network");
  }
  if (critic_ == CriticKind::kCentral && env.central_observation <= 0) {
    throw std::invalid_argument("A3c3Model: a centralized critic needs a central observation");
  }
  if (critic_has_extra_inputs() && critic_ != CriticKind::kCentral) {
    throw std::invalid_argument("A3c3Model: only the centralized critic takes actions, messages or observations as inputs");
  }
  if (critic_actions_ && env.agents < 2) {
    throw std::invalid_argument("A3c3Model: the critic's action inputs need the team size (2 or more agents), got " +
                                std::to_string(env.agents));
  }
  actor_trunk_ = trunk(actor_input_size(), config);
  policy_head_ = MlpShape(config.hidden2, {{env.actions, Activation::kLinear}});
  value_head_ = MlpShape(config.hidden2, {{1, Activation::kLinear}});
  if (critic_ == CriticKind::kCentral) {
    critic_trunk_ = trunk(critic_input_size(), config);
    critic_size_ = critic_trunk_.parameter_count();
  }
  if (communicates()) {
    // a3c3.md §1.1: the communicator's hidden layer is ReLU whatever the trunks use.
    communicator_ = MlpShape(env.observation, {{config.comm_hidden, Activation::kRelu}, {comm_size_, Activation::kTanh}});
    comm_params_ = communicator_.parameter_count();
  }
}

template <class T>
void A3c3Model::initialize(Rng& rng, std::span<T> params) const {
  if (params.size() != parameter_count()) throw std::invalid_argument("A3c3Model::initialize: wrong size");
  std::fill(params.begin(), params.end(), T(0));
  init_mlp<T>(actor_trunk_, LayerInit::kXavier, rng, params.subspan(actor_trunk_offset(), actor_trunk_.parameter_count()));
  init_mlp<T>(policy_head_, LayerInit::kNormalizedPolicy, rng,
              params.subspan(policy_head_offset(), policy_head_.parameter_count()));
  if (critic_ == CriticKind::kCentral) {
    init_mlp<T>(critic_trunk_, LayerInit::kXavier, rng, params.subspan(critic_trunk_offset(), critic_size_));
  }
  init_mlp<T>(value_head_, LayerInit::kNormalizedValue, rng,
              params.subspan(value_head_offset(), value_head_.parameter_count()));
  if (communicates()) {
    init_mlp<T>(communicator_, LayerInit::kXavier, rng, params.subspan(communicator_offset(), comm_params_));
  }
}

template void A3c3Model::initialize<float>(Rng&, std::span<float>) const;
template void A3c3Model::initialize<double>(Rng&, std::span<double>) const;

}  // namespace ssl::learning
