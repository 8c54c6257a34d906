#pragma once
// Acting for a whole team with one parameter copy (a3c3.md §1.2): one forward pass of actor and
// communicator for all agents on o_t and the messages received at t, an action per agent drawn
// from its softmax (or its argmax, for evaluation), the messages sent at t, and — after the env
// step — their delivery at t+1 along the env's delivery map, through the channel options.
// Shared by the training worker and the evaluator.
#include <span>
#include <vector>

#include "envs/api/time_step.hpp"
#include "learning/a3c3/a3c3_net.hpp"
#include "learning/a3c3/comm_channel.hpp"

namespace ssl::learning {

class TeamActor {
 public:
  TeamActor(const A3c3Model& model, int num_agents, ChannelOptions channel);

  // Clears the received messages (none at t = 0, a3c3.md §1.2 step 5).
  void begin_episode();
  // Chooses actions and messages for the state in `ts`; with `with_values`, also V of every
  // agent (value_output() of net()).
  void act(std::span<const float> params, const envs::TimeStep& ts, Rng& rng, bool greedy, bool with_values);
  // Delivers the messages of the last act() along ts.delivery (the map of the step just taken),
  // with delivery failures, noise already in sent(), and jumbling.
  void deliver(const envs::TimeStep& ts, Rng& rng);
  // V of the state in `ts` with the messages delivered into it (the bootstrap of a segment).
  // Not for a critic that sees the other agents' actions: those must be drawn first, by act(),
  // as the original does (the bootstrap's actions are then the next step's).
  void values_of(std::span<const float> params, const envs::TimeStep& ts);
  // The critic's input columns of the last act() with values (critic_input_size × N), when the
  // model's critic has extra inputs; otherwise they are the central observations themselves.
  const Mat<float>& critic_inputs() const { return critic_in_; }

  A3c3Net<float>& net() { return net_; }
  std::span<const int> actions() const { return actions_; }
  const envs::AgentMatrix& sent() const { return sent_; }          // N × C, noise included
  const envs::AgentMatrix& received() const { return received_; }  // N × S·C, the input at t
  // Flat receiver-major N × S: who sent each slot of received(), kNoSender for none.
  std::span<const int> delivery() const { return delivery_flat_; }

 private:
  A3c3Model model_;
  int agents_;
  ChannelOptions channel_;
  A3c3Net<float> net_;
  std::vector<int> actions_;
  envs::AgentMatrix sent_;
  envs::AgentMatrix received_;
  envs::DeliveryMap delivery_;
  std::vector<int> delivery_flat_;
  Eigen::VectorXf scratch_;
  Mat<float> one_hot_;
  Mat<float> critic_in_;
};

}  // namespace ssl::learning
