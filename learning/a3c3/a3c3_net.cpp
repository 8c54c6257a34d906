#include "learning/a3c3/a3c3_net.hpp"

#include <algorithm>
#include <cmath>

#include "learning/nn/softmax.hpp"

namespace ssl::learning {

template <class T>
A3c3Net<T>::A3c3Net(const A3c3Model& model, int max_batch)
    : model_(model),
      actor_ws_(model.actor_trunk(), max_batch),
      policy_ws_(model.policy_head(), max_batch),
      value_head_ws_(model.value_head(), max_batch),
      probs_(Mat<T>::Zero(model.env().actions, max_batch)),
      dpolicy_(Mat<T>::Zero(model.env().actions, max_batch)),
      dfull_(Mat<T>::Zero(model.env().actions, max_batch)),
      returns_(Vec<T>::Zero(max_batch)) {
  if (model.critic() == CriticKind::kCentral) critic_ws_ = MlpWorkspace<T>(model.critic_trunk(), max_batch);
  if (model.communicates()) comm_ws_ = MlpWorkspace<T>(model.communicator(), max_batch);
}

template <class T>
void A3c3Net<T>::forward_actor(std::span<const T> params, int batch) {
  mlp_forward<T>(model_.actor_trunk(), slice(params, model_.actor_trunk_offset(), model_.actor_trunk()), actor_ws_, batch);
  policy_ws_.input().leftCols(batch) = actor_ws_.output().leftCols(batch);
  mlp_forward<T>(model_.policy_head(), slice(params, model_.policy_head_offset(), model_.policy_head()), policy_ws_, batch);
  softmax_forward<T>(policy_ws_.output().leftCols(batch), probs_.leftCols(batch));
}

template <class T>
void A3c3Net<T>::forward_value(std::span<const T> params, int batch) {
  if (model_.critic() == CriticKind::kCentral) {
    mlp_forward<T>(model_.critic_trunk(), slice(params, model_.critic_trunk_offset(), model_.critic_trunk()), critic_ws_,
                   batch);
    value_head_ws_.input().leftCols(batch) = critic_ws_.output().leftCols(batch);
  } else {
    value_head_ws_.input().leftCols(batch) = actor_ws_.output().leftCols(batch);
  }
  mlp_forward<T>(model_.value_head(), slice(params, model_.value_head_offset(), model_.value_head()), value_head_ws_,
                 batch);
}

template <class T>
void A3c3Net<T>::act(std::span<const T> params, ConstMatRef<T> obs, ConstMatRef<T> received, int batch) {
  const int no = model_.env().observation;
  actor_ws_.input().topRows(no).leftCols(batch) = obs.leftCols(batch);
  if (model_.communicates()) {
    actor_ws_.input().bottomRows(model_.received_size()).leftCols(batch) = received.leftCols(batch);
    comm_ws_.input().leftCols(batch) = obs.leftCols(batch);
    mlp_forward<T>(model_.communicator(), slice(params, model_.communicator_offset(), model_.communicator()), comm_ws_,
                   batch);
  }
  forward_actor(params, batch);
}

template <class T>
void A3c3Net<T>::values(std::span<const T> params, ConstMatRef<T> central, int batch) {
  if (model_.critic() == CriticKind::kCentral) critic_ws_.input().leftCols(batch) = central.leftCols(batch);
  forward_value(params, batch);
}

template <class T>
ActorCriticStats A3c3Net<T>::actor_critic_gradient(std::span<const T> params, const Segment<T>& seg, int agent,
                                                   const A3c3Config& config, bool pooled_mean, std::span<T> grad,
                                                   Mat<T>* message_grad) {
  ActorCriticStats stats;
  const int first = first_trained_entry(seg, config);
  const int batch = seg.size - first;
  if (batch <= 0) return stats;
  stats.batch = batch;
  const int c0 = seg.column(agent, first);
  const int no = model_.env().observation;

  // a3c3.md §1.3: R_t = r_t + γ R_{t+1}, from the bootstrap after the last entry; a step
  // longer or shorter than the env's unit discounts by γ^duration (TimeStep::duration).
  const T gamma = static_cast<T>(config.gamma);
  T ret = seg.bootstrap[static_cast<std::size_t>(agent)];
  for (int t = seg.size; t-- > first;) {
    const T d = seg.durations[static_cast<std::size_t>(t)];
    ret = seg.rewards[seg.index(agent, t)] + (d == T(1) ? gamma : std::pow(gamma, d)) * ret;
    returns_[t - first] = ret;
  }

  actor_ws_.input().topRows(no).leftCols(batch) = seg.observations.middleCols(c0, batch);
  if (model_.communicates()) {
    actor_ws_.input().bottomRows(model_.received_size()).leftCols(batch) = seg.received.middleCols(c0, batch);
  }
  forward_actor(params, batch);
  if (model_.critic() == CriticKind::kCentral) {
    critic_ws_.input().leftCols(batch) = seg.central.middleCols(c0, batch);
  }
  forward_value(params, batch);

  const T scale = pooled_mean ? T(1) / static_cast<T>(batch) : T(1);
  const T beta = static_cast<T>(config.entropy_coef);
  const T clip = static_cast<T>(config.policy_clip_min);
  const int na = model_.env().actions;
  auto& dvalue = value_head_ws_.output_grad();
  for (int b = 0; b < batch; ++b) {
    const std::size_t k = seg.index(agent, first + b);
    if (!seg.active[k]) {
      // Not a decision of this agent: no policy, value or entropy term (its reward is already
      // in the returns of the entries before it).
      dpolicy_.col(b).setZero();
      dfull_.col(b).setZero();
      dvalue(0, b) = T(0);
      continue;
    }
    const int a = seg.actions[k];
    const T adv = returns_[b] - seg.values[k];  // the V stored at acting time is the baseline
    const T v = value_head_ws_.output()(0, b);
    T h = 0;
    for (int j = 0; j < na; ++j) {
      const T p = probs_(j, b);
      h -= p * std::log(std::max(p, clip));
    }
    const T pa = probs_(a, b);
    stats.policy_loss -= static_cast<double>(std::log(std::max(pa, clip)) * adv);
    stats.entropy += static_cast<double>(h);
    stats.value_loss += 0.5 * static_cast<double>((returns_[b] - v) * (returns_[b] - v));
    for (int j = 0; j < na; ++j) {
      const T p = probs_(j, b);
      // d(-A log π_a)/dz = A (π - e_a); zero where the clip holds π_a at its floor.
      const T dpol = pa > clip ? scale * adv * (p - (j == a ? T(1) : T(0))) : T(0);
      dpolicy_(j, b) = dpol;
      // d(-β H)/dz_j = β π_j (log π_j + H)
      dfull_(j, b) = dpol + scale * beta * p * (std::log(std::max(p, clip)) + h);
    }
    dvalue(0, b) = scale * static_cast<T>(config.value_coef) * (v - returns_[b]);
  }
  stats.loss = static_cast<double>(scale) *
               (config.value_coef * stats.value_loss + stats.policy_loss - config.entropy_coef * stats.entropy);

  auto trunk_p = slice(params, model_.actor_trunk_offset(), model_.actor_trunk());
  auto head_p = slice(params, model_.policy_head_offset(), model_.policy_head());
  auto vhead_p = slice(params, model_.value_head_offset(), model_.value_head());
  const std::span<T> no_grad;

  // a3c3.md §1.4 / Decision 5: the message gradient comes from the policy loss alone, so it takes
  // its own backward pass before the full one (backward leaves the forward activations intact).
  if (model_.communicates() && message_grad != nullptr) {
    policy_ws_.output_grad().leftCols(batch) = dpolicy_.leftCols(batch);
    mlp_backward<T>(model_.policy_head(), head_p, policy_ws_, batch, no_grad, true);
    actor_ws_.output_grad().leftCols(batch) = policy_ws_.input_grad().leftCols(batch);
    mlp_backward<T>(model_.actor_trunk(), trunk_p, actor_ws_, batch, no_grad, true);
    message_grad->middleCols(first, batch) = actor_ws_.input_grad().bottomRows(model_.received_size()).leftCols(batch);
  }

  policy_ws_.output_grad().leftCols(batch) = dfull_.leftCols(batch);
  mlp_backward<T>(model_.policy_head(), head_p, policy_ws_, batch, slice(grad, model_.policy_head_offset(), model_.policy_head()),
                  true);
  mlp_backward<T>(model_.value_head(), vhead_p, value_head_ws_, batch,
                  slice(grad, model_.value_head_offset(), model_.value_head()), true);
  if (model_.critic() == CriticKind::kCentral) {
    critic_ws_.output_grad().leftCols(batch) = value_head_ws_.input_grad().leftCols(batch);
    mlp_backward<T>(model_.critic_trunk(), slice(params, model_.critic_trunk_offset(), model_.critic_trunk()), critic_ws_,
                    batch, slice(grad, model_.critic_trunk_offset(), model_.critic_trunk()), false);
    actor_ws_.output_grad().leftCols(batch) = policy_ws_.input_grad().leftCols(batch);
  } else {
    // A3C2: the value loss reaches the actor's trunk too.
    actor_ws_.output_grad().leftCols(batch) =
        policy_ws_.input_grad().leftCols(batch) + value_head_ws_.input_grad().leftCols(batch);
  }
  mlp_backward<T>(model_.actor_trunk(), trunk_p, actor_ws_, batch, slice(grad, model_.actor_trunk_offset(), model_.actor_trunk()),
                  false);
  return stats;
}

template <class T>
double A3c3Net<T>::communicator_gradient(std::span<const T> params, const Segment<T>& seg, int agent,
                                         const Mat<T>& credit, std::span<T> grad) {
  const int batch = seg.size - 1;
  if (!model_.communicates() || batch <= 0) return 0.0;
  const int c0 = seg.column(agent, 0);
  const int nc = model_.comm_size();
  comm_ws_.input().leftCols(batch) = seg.observations.middleCols(c0, batch);
  auto comm_p = slice(params, model_.communicator_offset(), model_.communicator());
  mlp_forward<T>(model_.communicator(), comm_p, comm_ws_, batch);
  // loss_m = mean over batch×channels of (target - m)^2, target = sent - credit.
  const T inv = T(1) / static_cast<T>(batch * nc);
  auto& dm = comm_ws_.output_grad();
  double loss = 0;
  for (int b = 0; b < batch; ++b) {
    for (int j = 0; j < nc; ++j) {
      const T diff = seg.sent(j, c0 + b) - credit(j, b) - comm_ws_.output()(j, b);
      loss += static_cast<double>(diff * diff);
      dm(j, b) = T(-2) * inv * diff;
    }
  }
  mlp_backward<T>(model_.communicator(), comm_p, comm_ws_, batch, slice(grad, model_.communicator_offset(), model_.communicator()),
                  false);
  return loss * static_cast<double>(inv);
}

template class A3c3Net<float>;
template class A3c3Net<double>;

}  // namespace ssl::learning
