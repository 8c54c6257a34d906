#pragma once
// The learned team: a trained policy (learning/policy) chooses among the soccer actions
// (agent/decision/soccer_actions.hpp) from the player's own Observation and the communicator
// messages it last heard from each teammate; its own communicator output goes into the
// Decision, to be said in the player's turns. The kick-off set-up (beam in BeforeKickOff and
// after goals) stays the heuristic's, as the action set has no beam; everything else is the
// policy's.
//
// A chosen action is held as the match environment holds it in training (decision_clock.hpp):
// the player's behaviours reach many more decision points than the policy was asked at, and
// a policy asked on every one of them plays situations it never learned from. While held, the
// action is turned into a Decision again from the current world, as the environment does, so
// that a kick follows the teammate as the kicker sees it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "agent/comm/team_message.hpp"
#include "agent/decision/decision.hpp"
#include "agent/decision/soccer_actions.hpp"
#include "agent/world/world_state.hpp"
#include "behaviors/skills/behaviour.hpp"
#include "behaviors/team/decision_clock.hpp"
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
  // Empty: the decision lengths the policy was trained with (trained_decision_clock.hpp).
  std::optional<DecisionClock> decision_clock;
};

// What a policy file must declare to play in this agent (every field is checked).
learning::PolicyExpectations soccer_policy_expectations(int team_size);
// The say layout for a policy's messages (6 bits per value, within one say).
agent::CommLayout policy_comm_layout(int message_size);

class PolicyStrategy {
 public:
  // The error names the file and what does not match (observation layout version, sizes,
  // action count for the team size, a message that does not fit a say), or the decision
  // lengths that do not make sense (given, or read from the policy's embedded experiment).
  static core::Expected<PolicyStrategy, std::string> load(const std::filesystem::path& file, const Formation& formation,
                                                          const PolicyStrategyOptions& options = {});
  static core::Expected<PolicyStrategy, std::string> from_policy(learning::Policy policy, const Formation& formation,
                                                                 const PolicyStrategyOptions& options = {});

  // Called at the player's decision points; `status` is what its running behaviour reported
  // on the last cycle. The policy chooses a new action when none is held (the first cycle, or
  // a play mode other than the held action's) or when the clock says it is due.
  agent::Decision decide(const agent::WorldState& w, Status status);

  agent::CommLayout comm_layout() const { return policy_comm_layout(policy_.message_size()); }
  const agent::SoccerActionSet& actions() const { return actions_; }
  int last_action() const { return last_action_; }  // -1 before the policy's first decision
  int decisions() const { return decisions_; }      // actions chosen so far
  const DecisionClock& clock() const { return clock_; }
  const learning::Policy& policy() const { return policy_; }

 private:
  PolicyStrategy(learning::Policy policy, const Formation& formation, const PolicyStrategyOptions& options);

  learning::Policy policy_;
  const Formation* formation_;
  HeuristicStrategy setup_;
  agent::SoccerActionSet actions_;
  PolicyStrategyOptions options_;
  DecisionClock clock_;
  learning::Rng rng_;
  int last_action_ = -1;
  int decisions_ = 0;
  bool holding_ = false;  // last_action_ is in force
  int decided_cycle_ = 0;
  agent::TeamPlayMode decided_mode_ = agent::TeamPlayMode::kUnknown;
};

}  // namespace ssl::behaviors
