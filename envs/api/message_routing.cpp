#include "envs/api/message_routing.hpp"

#include <stdexcept>
#include <string>

namespace ssl::envs {

void route_messages(const DeliveryMap& delivery, const AgentMatrix& sent, AgentMatrix& received) {
  const Eigen::Index receivers = delivery.rows();
  const Eigen::Index slots = delivery.cols();
  const Eigen::Index c = sent.cols();
  received.resize(receivers, slots * c);
  if (c == 0) return;
  for (Eigen::Index i = 0; i < receivers; ++i) {
    for (Eigen::Index k = 0; k < slots; ++k) {
      const int sender = delivery(i, k);
      auto slot = received.block(i, k * c, 1, c);
      if (sender == kNoSender) {
        slot.setZero();
      } else if (sender < 0 || sender >= sent.rows()) {
        throw std::out_of_range("route_messages: sender " + std::to_string(sender) +
                                " outside 0.." + std::to_string(sent.rows() - 1));
      } else {
        slot = sent.row(sender);
      }
    }
  }
}

DeliveryMap all_to_all_delivery(int num_agents) {
  const int slots = num_agents > 0 ? num_agents - 1 : 0;
  DeliveryMap map(num_agents, slots);
  for (int i = 0; i < num_agents; ++i) {
    int k = 0;
    for (int j = 0; j < num_agents; ++j) {
      if (j != i) map(i, k++) = j;
    }
  }
  return map;
}

}  // namespace ssl::envs
