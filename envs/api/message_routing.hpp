#pragma once
// Delivery of messages along a delivery map (a3c3.md 1.2): the env only routes; the message
// size C is the learner's choice. Exposed on its own so that a learner that perturbs a map
// (delivery failures, a3c3.md 1.2 noise options) can route with the perturbed one.
#include "envs/api/time_step.hpp"

namespace ssl::envs {

// sent: N x C, one message per sender (spread_messages is off in every run, a3c3.md 1.2).
// received becomes N x (S*C); it is resized only when its shape changes.
void route_messages(const DeliveryMap& delivery, const AgentMatrix& sent, AgentMatrix& received);

// The all-to-all map of N agents: receiver i gets the other N-1 in index order, skipping
// itself (S = N-1, a3c3.md 1.1).
DeliveryMap all_to_all_delivery(int num_agents);

}  // namespace ssl::envs
