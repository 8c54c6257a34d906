#include "learning/a3c3/comm_channel.hpp"

namespace ssl::learning {

void add_message_noise(envs::AgentMatrix& sent, double sigma, Rng& rng) {
  if (sigma <= 0.0) return;
  for (Eigen::Index i = 0; i < sent.rows(); ++i) sent.row(i).array() += static_cast<float>(sigma * rng.normal());
}

void fail_deliveries(envs::DeliveryMap& delivery, double p, Rng& rng) {
  if (p <= 0.0) return;
  for (Eigen::Index i = 0; i < delivery.size(); ++i) {
    if (delivery.data()[i] != envs::kNoSender && rng.bernoulli(p)) delivery.data()[i] = envs::kNoSender;
  }
}

void jumble_messages(envs::AgentMatrix& received, int senders, int comm_size, double p, Rng& rng,
                     Eigen::VectorXf& scratch) {
  if (p <= 0.0 || comm_size == 0) return;
  scratch.resize(comm_size);
  for (Eigen::Index j = 0; j < received.rows(); ++j) {
    scratch.setZero();
    for (int k = 0; k < senders; ++k) scratch += received.block(j, k * comm_size, 1, comm_size).transpose();
    for (int k = 0; k < senders; ++k) {
      if (received(j, k * comm_size) != 0.0f && rng.bernoulli(p)) {
        received.block(j, k * comm_size, 1, comm_size) = scratch.transpose();
      }
    }
  }
}

}  // namespace ssl::learning
