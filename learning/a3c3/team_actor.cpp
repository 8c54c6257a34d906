#include "learning/a3c3/team_actor.hpp"

#include <algorithm>
#include <stdexcept>

#include "envs/api/message_routing.hpp"
#include "learning/a3c3/critic_input.hpp"

namespace ssl::learning {

namespace {

// An N × k row-major agent matrix is a k × N column-major block: one agent per column.
ConstMatMap<float> columns(const envs::AgentMatrix& m) {
  return ConstMatMap<float>(m.data(), m.cols(), m.rows());
}

}  // namespace

TeamActor::TeamActor(const A3c3Model& model, int num_agents, ChannelOptions channel)
    : model_(model),
      agents_(num_agents),
      channel_(channel),
      net_(model, num_agents),
      actions_(static_cast<std::size_t>(num_agents), 0),
      sent_(envs::AgentMatrix::Zero(num_agents, model.comm_size())),
      received_(envs::AgentMatrix::Zero(num_agents, model.received_size())),
      delivery_(envs::DeliveryMap::Constant(num_agents, model.env().senders, envs::kNoSender)),
      delivery_flat_(static_cast<std::size_t>(num_agents * model.env().senders), envs::kNoSender),
      one_hot_(Mat<float>::Zero(model.env().actions, num_agents)),
      critic_in_(Mat<float>::Zero(model.critic_input_size(), num_agents)) {}

void TeamActor::begin_episode() {
  received_.setZero();
  std::fill(delivery_flat_.begin(), delivery_flat_.end(), envs::kNoSender);
}

void TeamActor::act(std::span<const float> params, const envs::TimeStep& ts, Rng& rng, bool greedy, bool with_values) {
  const ConstMatMap<float> recv(received_.data(), model_.received_size(), agents_);
  net_.act(params, columns(ts.observations), recv, agents_);
  const auto& p = net_.probabilities();
  for (int i = 0; i < agents_; ++i) {
    if (greedy) {
      Eigen::Index best = 0;
      p.col(i).maxCoeff(&best);
      actions_[static_cast<std::size_t>(i)] = static_cast<int>(best);
    } else {
      actions_[static_cast<std::size_t>(i)] = rng.categorical(p.col(i), model_.env().actions);
    }
  }
  if (model_.communicates()) {
    sent_ = net_.messages().leftCols(agents_).transpose();
    add_message_noise(sent_, channel_.noise, rng);
  }
  if (!with_values) return;
  if (model_.critic_has_extra_inputs()) {
    one_hot_actions(actions_, model_.env().actions, one_hot_);
    fill_critic_inputs(model_, ts.central_observations, ts.observations, one_hot_, received_, critic_in_);
    net_.values(params, critic_in_, agents_);
  } else {
    net_.values(params, columns(ts.central_observations), agents_);
  }
}

void TeamActor::deliver(const envs::TimeStep& ts, Rng& rng) {
  if (!model_.communicates()) return;
  delivery_ = ts.delivery;
  fail_deliveries(delivery_, channel_.delivery_failure, rng);
  envs::route_messages(delivery_, sent_, received_);
  jumble_messages(received_, model_.env().senders, model_.comm_size(), channel_.jumble, rng, scratch_);
  std::copy(delivery_.data(), delivery_.data() + delivery_.size(), delivery_flat_.begin());
}

void TeamActor::values_of(std::span<const float> params, const envs::TimeStep& ts) {
  if (model_.critic() == CriticKind::kLocal) {
    const ConstMatMap<float> recv(received_.data(), model_.received_size(), agents_);
    net_.act(params, columns(ts.observations), recv, agents_);
  }
  if (model_.critic_action_inputs() > 0) {
    throw std::logic_error("TeamActor::values_of: a critic that sees actions bootstraps through act()");
  }
  if (model_.critic_has_extra_inputs()) {
    fill_critic_inputs(model_, ts.central_observations, ts.observations, one_hot_, received_, critic_in_);
    net_.values(params, critic_in_, agents_);
    return;
  }
  net_.values(params, columns(ts.central_observations), agents_);
}

}  // namespace ssl::learning
