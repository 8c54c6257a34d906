#pragma once
// The A3C3 computations on one copy of the parameters: the acting forward pass for a batch of
// agents, the actor-critic loss and gradient of one agent's segment with the gradient of its
// policy loss with respect to its received messages (a3c3.md §1.3-1.4), and the communicator's
// regression step. Buffers are allocated once, for the larger of the team size and the segment
// length, so that acting and updating do not allocate. Scalar-generic so that the tests can
// check every gradient in double precision against finite differences; training uses float.
#include <span>

#include "learning/a3c3/a3c3_model.hpp"
#include "learning/a3c3/segment.hpp"
#include "learning/nn/mlp.hpp"

namespace ssl::learning {

struct ActorCriticStats {
  double loss = 0;  // the total that was differentiated
  double policy_loss = 0;
  double value_loss = 0;  // 0.5 Σ (R - V)^2
  double entropy = 0;
  int batch = 0;
};

template <class T>
class A3c3Net {
 public:
  A3c3Net(const A3c3Model& model, int max_batch);

  const A3c3Model& model() const { return model_; }

  // Acting for `batch` agents: obs (obs × batch) and received (S·C × batch, ignored without
  // communication) give probabilities() (|A| × batch) and messages() (C × batch).
  void act(std::span<const T> params, ConstMatRef<T> obs, ConstMatRef<T> received, int batch);
  const Mat<T>& probabilities() const { return probs_; }
  const Mat<T>& messages() const { return comm_ws_.output(); }
  // V for `batch` agents: from `central` (the critic input, critic_input_size rows) with the
  // centralized critic; with the local critic
  // from the actor trunk of the last act() on the same batch (central is then ignored).
  void values(std::span<const T> params, ConstMatRef<T> central, int batch);
  const Mat<T>& value_output() const { return value_head_ws_.output(); }

  // Gradient of agent `agent`'s actor-critic loss on `segment` (a3c3.md §1.3) accumulated into
  // grad (the whole parameter vector; only the actor-critic range is touched). When the model
  // communicates and message_grad is given (S·C × capacity), its columns for the trained
  // entries receive ∂(policy loss)/∂(received messages) (a3c3.md §1.4, Decision 5).
  // `scale` multiplies the loss (1 for sums, 1/batch for the pooled mean of Decision 4).
  ActorCriticStats actor_critic_gradient(std::span<const T> params, const Segment<T>& segment, int agent,
                                         const A3c3Config& config, bool pooled_mean, std::span<T> grad,
                                         Mat<T>* message_grad);

  // The communicator regression of sender `agent` (a3c3.md §1.4): target = sent - credit over
  // entries 0..size-2, loss = mean (target - comm(o))^2; gradient accumulated into grad (only
  // the communicator range). credit is C × capacity. Returns the loss (0 when nothing to fit).
  double communicator_gradient(std::span<const T> params, const Segment<T>& segment, int agent,
                               const Mat<T>& credit, std::span<T> grad);

  // The entries of a segment the actor-critic loss trains (Decision 2).
  static int first_trained_entry(const Segment<T>& segment, const A3c3Config& config) {
    return segment.has_carry && !config.original_carry_training ? 1 : 0;
  }

 private:
  std::span<const T> slice(std::span<const T> p, std::size_t offset, const MlpShape& s) const {
    return p.subspan(offset, s.parameter_count());
  }
  std::span<T> slice(std::span<T> p, std::size_t offset, const MlpShape& s) const {
    return p.subspan(offset, s.parameter_count());
  }
  void forward_actor(std::span<const T> params, int batch);
  void forward_value(std::span<const T> params, int batch);

  A3c3Model model_;
  MlpWorkspace<T> actor_ws_;
  MlpWorkspace<T> policy_ws_;
  MlpWorkspace<T> critic_ws_;
  MlpWorkspace<T> value_head_ws_;
  MlpWorkspace<T> comm_ws_;
  Mat<T> probs_;
  Mat<T> dpolicy_;  // the policy-loss part of dL/dlogits
  Mat<T> dfull_;    // all of dL/dlogits
  Vec<T> returns_;
};

}  // namespace ssl::learning
