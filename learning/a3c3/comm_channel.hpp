#pragma once
// The message channel options of a3c3.md §1.2, applied by the learner between the env's
// delivery map and the actor's input: Gaussian noise on what a sender emits, independent
// delivery failures per (receiver, sender) pair, and jumbling of received slots.
#include "envs/api/time_step.hpp"
#include "learning/nn/rng.hpp"

namespace ssl::learning {

struct ChannelOptions {
  double noise = 0.0;
  double delivery_failure = 0.0;
  double jumble = 0.0;
};

// One N(0, σ) scalar per sender added to every channel of its message (sent: N × C). The noisy
// message is what is stored as "sent" (quirk 6), on every step (Decision 6).
void add_message_noise(envs::AgentMatrix& sent, double sigma, Rng& rng);

// Each (receiver, sender) pair of `delivery` fails with probability p: its slot becomes
// kNoSender, so it is delivered as zeros and routes no gradient.
void fail_deliveries(envs::DeliveryMap& delivery, double p, Rng& rng);

// received: N × (S·C). For each slot whose first channel is non-zero, with probability p the
// slot is replaced by the channel-wise sum of all the slots that receiver got.
void jumble_messages(envs::AgentMatrix& received, int senders, int comm_size, double p, Rng& rng,
                     Eigen::VectorXf& scratch);

}  // namespace ssl::learning
