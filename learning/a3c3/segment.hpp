#pragma once
// One n-step segment of the whole team (a3c3.md §1.3): for every agent and entry t, what the
// agent saw, received, did and sent, its reward, the value at acting time, and the delivery map
// that brought it the messages it received at t. Columns are agent-major (agent·capacity + t),
// so one agent's segment is one contiguous block, the batch of its update.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "learning/a3c3/a3c3_model.hpp"
#include "learning/nn/matrix.hpp"

namespace ssl::learning {

template <class T>
struct Segment {
  Segment() = default;
  // capacity = n_step (entries of a full segment, the carried-over one included).
  Segment(const A3c3Model& model, int num_agents, int capacity_entries)
      : agents(num_agents),
        capacity(capacity_entries),
        senders(model.env().senders),
        comm(model.comm_size()),
        observations(Mat<T>::Zero(model.env().observation, num_agents * capacity_entries)),
        central(Mat<T>::Zero(std::max(model.critic_input_size(), 1), num_agents * capacity_entries)),
        received(Mat<T>::Zero(model.received_size(), num_agents * capacity_entries)),
        sent(Mat<T>::Zero(model.comm_size(), num_agents * capacity_entries)),
        actions(static_cast<std::size_t>(num_agents * capacity_entries), 0),
        rewards(static_cast<std::size_t>(num_agents * capacity_entries), T(0)),
        values(static_cast<std::size_t>(num_agents * capacity_entries), T(0)),
        active(static_cast<std::size_t>(num_agents * capacity_entries), 1),
        durations(static_cast<std::size_t>(capacity_entries), T(1)),
        delivery(static_cast<std::size_t>(capacity_entries * num_agents * model.env().senders), -1),
        next_delivery(static_cast<std::size_t>(num_agents * model.env().senders), -1),
        bootstrap(static_cast<std::size_t>(num_agents), T(0)) {}

  int column(int agent, int t) const { return agent * capacity + t; }
  std::size_t index(int agent, int t) const { return static_cast<std::size_t>(column(agent, t)); }
  // Sender of receiver j's slot k at entry t (-1: none), and in the map after the last entry.
  int sender(int t, int receiver, int slot) const {
    return delivery[static_cast<std::size_t>((t * agents + receiver) * senders + slot)];
  }
  int next_sender(int receiver, int slot) const {
    return next_delivery[static_cast<std::size_t>(receiver * senders + slot)];
  }
  std::span<int> delivery_at(int t) {
    return std::span<int>(delivery).subspan(static_cast<std::size_t>(t * agents * senders),
                                            static_cast<std::size_t>(agents * senders));
  }

  bool full() const { return size == capacity; }
  void clear() {
    size = 0;
    has_carry = false;
  }
  // a3c3.md §1.3 "buffer carry-over": after a mid-episode update the last entry stays, as entry 0
  // of the next segment, so that its sent message gets its credit there.
  void carry_last() {
    const int last = size - 1;
    for (int i = 0; i < agents; ++i) {
      const int from = column(i, last), to = column(i, 0);
      observations.col(to) = observations.col(from);
      central.col(to) = central.col(from);
      received.col(to) = received.col(from);
      sent.col(to) = sent.col(from);
      actions[index(i, 0)] = actions[index(i, last)];
      rewards[index(i, 0)] = rewards[index(i, last)];
      values[index(i, 0)] = values[index(i, last)];
      active[index(i, 0)] = active[index(i, last)];
    }
    durations[0] = durations[static_cast<std::size_t>(last)];
    auto src = delivery_at(last);
    std::copy(src.begin(), src.end(), delivery_at(0).begin());
    size = 1;
    has_carry = true;
  }

  int agents = 0;
  int capacity = 0;
  int senders = 0;
  int comm = 0;
  int size = 0;            // entries in use
  bool has_carry = false;  // entry 0 is the last entry of the previous segment of this episode
  Mat<T> observations;     // obs × (agents·capacity)
  Mat<T> central;          // critic input (central obs and any extras) × (agents·capacity)
  Mat<T> received;         // S·C × (agents·capacity): the actor's message input at t
  Mat<T> sent;             // C × (agents·capacity): the message sent at t, noise included
  std::vector<int> actions;
  std::vector<T> rewards;
  std::vector<T> values;            // V at acting time (the advantage baseline, a3c3.md §1.3)
  // 0 where the agent was not deciding (TimeStep::active): the entry carries its reward into the
  // return of its last decision (R_t = r_t + γ R_{t+1} runs through it, Decision 24) but trains
  // nothing itself.
  std::vector<std::uint8_t> active;
  // Per entry: the length of the step it starts (TimeStep::duration); γ^duration discounts
  // the return after it.
  std::vector<T> durations;
  std::vector<int> delivery;        // per entry, agents × S: the map that delivered `received` at t
  std::vector<int> next_delivery;   // agents × S: the map that delivers the messages of the last entry
  std::vector<T> bootstrap;         // per agent: V of the state after the last entry, or 0
};

}  // namespace ssl::learning
