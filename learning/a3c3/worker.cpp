#include "learning/a3c3/worker.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "learning/a3c3/message_credit.hpp"
#include "learning/a3c3/training_error.hpp"
#include "learning/nn/grad_clip.hpp"

namespace ssl::learning {

namespace {

constexpr std::uint64_t kEnvStream = 1;
constexpr std::uint64_t kActStream = 2;

}  // namespace

std::uint64_t episode_env_seed(std::uint64_t seed, int worker, std::int64_t episode) {
  return Rng::derive(seed, kEnvStream + 16 * static_cast<std::uint64_t>(worker), static_cast<std::uint64_t>(episode)).bits();
}

Rng episode_rng(std::uint64_t seed, int worker, std::int64_t episode) {
  return Rng::derive(seed, kActStream + 16 * static_cast<std::uint64_t>(worker), static_cast<std::uint64_t>(episode));
}

A3c3Worker::A3c3Worker(const A3c3Model& model, const A3c3Config& config,
                       std::unique_ptr<envs::MultiAgentEnv> env, SharedParameters& global, int worker_id,
                       std::uint64_t seed)
    : model_(model),
      schedule_(config),
      config_(config),
      env_(std::move(env)),
      global_(global),
      id_(worker_id),
      seed_(seed),
      agents_(env_->spec().num_agents),
      local_(model.parameter_count(), 0.0f),
      grad_(model.parameter_count(), 0.0f),
      pooled_(model.parameter_count(), 0.0f),
      actor_(model, agents_, {config.comm_noise, config.delivery_failure, config.jumble}),
      learner_(model, config.n_step),
      segment_(model, agents_, config.n_step),
      message_grads_(static_cast<std::size_t>(agents_),
                     Mat<float>::Zero(model.received_size(), config.n_step)) {
  if (env_->spec().metric_names.size() > kMaxEnvMetrics)
    throw std::invalid_argument("environment " + env_->spec().name + " names " +
                                std::to_string(env_->spec().metric_names.size()) + " metrics; at most " +
                                std::to_string(kMaxEnvMetrics) + " are recorded");
}

void A3c3Worker::record(int t, const envs::TimeStep& ts) {
  const auto& values = actor_.net().value_output();
  for (int i = 0; i < agents_; ++i) {
    const int col = segment_.column(i, t);
    const std::size_t k = segment_.index(i, t);
    segment_.observations.col(col) = ts.observations.row(i).transpose();
    if (model_.critic_has_extra_inputs()) {
      segment_.central.col(col) = actor_.critic_inputs().col(i);
    } else {
      segment_.central.col(col).head(ts.central_observations.cols()) = ts.central_observations.row(i).transpose();
    }
    if (model_.communicates()) {
      segment_.received.col(col) = actor_.received().row(i).transpose();
      segment_.sent.col(col) = actor_.sent().row(i).transpose();
    }
    segment_.actions[k] = actor_.actions()[static_cast<std::size_t>(i)];
    segment_.active[k] = ts.active.empty() ? 1 : ts.active[static_cast<std::size_t>(i)];
    segment_.values[k] = values(0, i);
  }
  const auto d = actor_.delivery();
  std::copy(d.begin(), d.end(), segment_.delivery_at(t).begin());
}

EpisodeSummary A3c3Worker::run_episode(std::int64_t episode, std::int64_t run_env_steps) {
  config_.entropy_coef = entropy_coef_at(schedule_, run_env_steps);
  EpisodeSummary summary;
  global_.copy_to(local_);
  Rng rng = episode_rng(seed_, id_, episode);
  const envs::TimeStep* ts = &env_->reset(episode_env_seed(seed_, id_, episode), model_.comm_size());
  actor_.begin_episode();
  segment_.clear();
  double value_sum = 0.0;
  summary.env_metrics.reset(env_->spec().metric_names.size());
  bool acted = false;  // the actions of *ts were drawn already, for a bootstrap
  while (true) {
    if (!acted) actor_.act(local_, *ts, rng, false, true);
    acted = false;
    value_sum += static_cast<double>(actor_.net().value_output().leftCols(agents_).sum());
    const int t = segment_.size;
    record(t, *ts);
    segment_.size = t + 1;
    ts = &env_->step(actor_.actions());
    // A step that never completed (the simulator failed) is no transition: it is dropped and
    // the segment so far bootstraps from the observations it was chosen from, which the env
    // hands back unchanged.
    if (ts->aborted) segment_.size = t;
    for (int i = 0; i < agents_ && !ts->aborted; ++i) segment_.rewards[segment_.index(i, t)] = ts->rewards(i);
    segment_.durations[static_cast<std::size_t>(t)] = ts->duration;
    summary.episode_return += static_cast<double>(ts->team_reward);
    for (std::size_t m = 0; m < summary.env_metrics.size(); ++m) {
      summary.env_metrics[m] += static_cast<double>(ts->metrics(static_cast<Eigen::Index>(m)));
    }
    ++summary.steps;
    actor_.deliver(*ts, rng);
    const bool done = ts->done();
    if (done || segment_.full()) {
      const auto d = actor_.delivery();
      std::copy(d.begin(), d.end(), segment_.next_delivery.begin());
      // a3c3.md §1.3: bootstrap 0 at a terminal; Decision 3: a time-out bootstraps from V unless
      // the original's behaviour is asked for; mid-episode from V of the next state, local net.
      // A fault (aborted) is no time-out: it always bootstraps.
      const bool zero = ts->terminated || (ts->truncated && !ts->aborted && config_.original_timeout_terminal);
      if (zero) {
        std::fill(segment_.bootstrap.begin(), segment_.bootstrap.end(), 0.0f);
      } else {
        if (model_.critic_action_inputs() > 0) {
          // V(s', a'_-i) needs the next actions: they are drawn now, with the weights of this
          // segment, and taken at the next step after the update (as the original does).
          actor_.act(local_, *ts, rng, false, true);
          acted = !done;
        } else {
          actor_.values_of(local_, *ts);
        }
        for (int i = 0; i < agents_; ++i) segment_.bootstrap[static_cast<std::size_t>(i)] = actor_.net().value_output()(0, i);
      }
      if (segment_.size > (segment_.has_carry ? 1 : 0)) update(summary, episode, summary.steps);
      if (!done) segment_.carry_last();
    }
    if (done) break;
  }
  summary.terminated = ts->terminated;
  summary.truncated = ts->truncated;
  summary.mean_value = value_sum / (static_cast<double>(summary.steps) * agents_);
  return summary;
}

void A3c3Worker::apply(std::span<float> grad, ParamRange range, const char* what, int agent, std::int64_t episode,
                       int step) {
  const double norm = clip_by_global_norm<float>(grad, config_.clip_norm);
  if (!std::isfinite(norm)) {
    std::ostringstream msg;
    msg << "training diverged: worker " << id_ << ", episode " << episode << ", step " << step << ": the " << what
        << " gradient" << (agent >= 0 ? " of agent " + std::to_string(agent) : std::string()) << " has norm " << norm
        << "; the global parameters were not updated";
    throw TrainingDiverged(msg.str());
  }
  global_.apply(grad, range);
}

void A3c3Worker::update(EpisodeSummary& summary, std::int64_t episode, int step) {
  const ParamRange ac = model_.actor_critic_range();
  const auto ac_grad = std::span<float>(grad_).subspan(ac.offset, ac.size);
  const bool pooled = config_.pooled_update;
  if (pooled) std::fill(pooled_.begin(), pooled_.end(), 0.0f);
  // a3c3.md §1.3 / Decision 4: one update per agent, each computed on the same stale local copy
  // and applied on its own (or, pooled, summed into one step).
  for (int i = 0; i < agents_; ++i) {
    std::fill(ac_grad.begin(), ac_grad.end(), 0.0f);
    const auto stats = learner_.actor_critic_gradient(local_, segment_, i, config_, pooled, grad_,
                                                      model_.communicates() ? &message_grads_[static_cast<std::size_t>(i)] : nullptr);
    if (!std::isfinite(stats.loss)) {
      std::ostringstream msg;
      msg << "training diverged: worker " << id_ << ", episode " << episode << ", step " << step
          << ": the actor-critic loss of agent " << i << " is " << stats.loss << " (policy " << stats.policy_loss
          << ", value " << stats.value_loss << ", entropy " << stats.entropy
          << "); the global parameters were not updated";
      throw TrainingDiverged(msg.str());
    }
    summary.policy_loss += stats.policy_loss;
    summary.value_loss += stats.value_loss;
    summary.entropy += stats.entropy;
    if (pooled) {
      for (std::size_t k = 0; k < ac.size; ++k) pooled_[ac.offset + k] += grad_[ac.offset + k];
    } else {
      apply(ac_grad, ac, "actor-critic", i, episode, step);
    }
  }
  if (pooled) apply(std::span<float>(pooled_).subspan(ac.offset, ac.size), ac, "actor-critic", -1, episode, step);

  if (model_.communicates() && segment_.size > 1) {
    // a3c3.md §1.4: after all actor-critic steps, each sender's communicator regression, on the
    // same pre-update local weights.
    route_message_credit<float>(segment_, message_grads_, config_.original_credit_map, credit_, credit_counts_);
    const ParamRange cr = model_.communicator_range();
    const auto c_grad = std::span<float>(grad_).subspan(cr.offset, cr.size);
    for (int s = 0; s < agents_; ++s) {
      std::fill(c_grad.begin(), c_grad.end(), 0.0f);
      const double loss = learner_.communicator_gradient(local_, segment_, s, credit_[static_cast<std::size_t>(s)], grad_);
      if (!std::isfinite(loss)) {
        std::ostringstream msg;
        msg << "training diverged: worker " << id_ << ", episode " << episode << ", step " << step
            << ": the communicator loss of agent " << s << " is " << loss << "; the global parameters were not updated";
        throw TrainingDiverged(msg.str());
      }
      summary.comm_loss += loss;
      if (pooled) {
        for (std::size_t k = 0; k < cr.size; ++k) pooled_[cr.offset + k] += grad_[cr.offset + k];
      } else {
        apply(c_grad, cr, "communicator", s, episode, step);
      }
    }
    if (pooled) apply(std::span<float>(pooled_).subspan(cr.offset, cr.size), cr, "communicator", -1, episode, step);
  }
  ++summary.updates;
  global_.copy_to(local_);
}

}  // namespace ssl::learning
