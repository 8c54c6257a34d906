#pragma once
// The learned team: a trained policy (learning/policy) chooses among the soccer actions
// (agent/decision/soccer_actions.hpp) at every decision point, from the player's own
// Observation and the communicator messages it last heard from each teammate; its own
// communicator output goes into the Decision, to be said in the player's turns. The kick-off
// set-up (beam in BeforeKickOff and after goals) stays the heuristic's, as the action set has
// no beam; everything else is the policy's.
#include <cstdint>
#include <filesystem>
#include <string>

#include "agent/comm/team_message.hpp"
#include "agent/decision/decision.hpp"
#include "agent/decision/soccer_actions.hpp"
#include "agent/world/world_state.hpp"
#include "behaviors/team/formation.hpp"
#include "behaviors/team/heuristic_strategy.hpp"
#include "core/expected.hpp"
#include "learning/nn/rng.hpp"
#include "learning/policy/policy.hpp"

namespace ssl::behaviors {

struct PolicyStrategyOptions {
  int team_size = agent::kTeamSize;  // N: the action layout and the message slots depend on it
  bool sample = false;               // draw from the softmax instead of the most likely action
  std::uint64_t seed = 1;            // of the draws when sampling
};

// What a policy file must declare to play in this agent (every field is checked).
learning::PolicyExpectations soccer_policy_expectations(int team_size);
// The say layout for a policy's messages (6 bits per value, within one say).
agent::CommLayout policy_comm_layout(int message_size);

class PolicyStrategy {
 public:
  // The error names the file and what does not match (observation layout version, sizes,
  // action count for the team size, a message that does not fit a say).
  static core::Expected<PolicyStrategy, std::string> load(const std::filesystem::path& file, const Formation& formation,
                                                          const PolicyStrategyOptions& options = {});
  static core::Expected<PolicyStrategy, std::string> from_policy(learning::Policy policy, const Formation& formation,
                                                                 const PolicyStrategyOptions& options = {});

  agent::Decision decide(const agent::WorldState& w);

  agent::CommLayout comm_layout() const { return policy_comm_layout(policy_.message_size()); }
  const agent::SoccerActionSet& actions() const { return actions_; }
  int last_action() const { return last_action_; }  // -1 before the policy's first decision
  const learning::Policy& policy() const { return policy_; }

 private:
  PolicyStrategy(learning::Policy policy, const Formation& formation, const PolicyStrategyOptions& options);

  learning::Policy policy_;
  const Formation* formation_;
  HeuristicStrategy setup_;
  agent::SoccerActionSet actions_;
  PolicyStrategyOptions options_;
  learning::Rng rng_;
  int last_action_ = -1;
};

}  // namespace ssl::behaviors
