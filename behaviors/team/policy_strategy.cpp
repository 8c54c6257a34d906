#include "behaviors/team/policy_strategy.hpp"

#include <optional>

#include "agent/decision/observation.hpp"
#include "agent/decision/received_messages.hpp"
#include "behaviors/team/trained_decision_clock.hpp"

namespace ssl::behaviors {

using agent::TeamPlayMode;

namespace {

std::optional<std::string> invalid_options(const PolicyStrategyOptions& options) {
  if (options.team_size < 1 || options.team_size > agent::kTeamSize) {
    return "team size " + std::to_string(options.team_size) + " (1 to 11)";
  }
  if (options.decision_clock) {
    if (auto why = options.decision_clock->invalid()) return "decision cycles: " + *why;
  }
  return std::nullopt;
}

// The options with the decision clock filled in: the one given, or the policy's own.
core::Expected<PolicyStrategyOptions, std::string> resolved(const learning::Policy& policy,
                                                            PolicyStrategyOptions options) {
  if (!options.decision_clock) {
    auto trained = trained_decision_clock(policy.file(), "policy");
    if (!trained) return core::Unexpected(trained.error());
    options.decision_clock = *trained;
  }
  return options;
}

}  // namespace

learning::PolicyExpectations soccer_policy_expectations(int team_size) {
  learning::PolicyExpectations e;
  e.observation_version = static_cast<std::uint32_t>(agent::kObservationVersion);
  e.observation_size = agent::kObservationSize;
  e.actions = agent::actions_for(team_size).size();
  e.senders = team_size - 1;
  e.max_message_size = agent::max_comm_bits() / agent::CommLayout{}.bits_per_value;
  return e;
}

agent::CommLayout policy_comm_layout(int message_size) {
  agent::CommLayout layout;
  layout.values = message_size;
  return layout;
}

PolicyStrategy::PolicyStrategy(learning::Policy policy, const Formation& formation,
                               const PolicyStrategyOptions& options)
    : policy_(std::move(policy)),
      formation_(&formation),
      setup_(formation),
      actions_(agent::actions_for(options.team_size)),
      options_(options),
      clock_(options.decision_clock.value_or(DecisionClock{})),
      rng_(options.seed) {}

core::Expected<PolicyStrategy, std::string> PolicyStrategy::load(const std::filesystem::path& file,
                                                                 const Formation& formation,
                                                                 const PolicyStrategyOptions& options) {
  if (auto why = invalid_options(options)) return core::Unexpected(*why);
  auto p = learning::Policy::load(file, soccer_policy_expectations(options.team_size));
  if (!p) return core::Unexpected(p.error().message);
  auto o = resolved(*p, options);
  if (!o) return core::Unexpected(file.string() + ": " + o.error());
  return PolicyStrategy(std::move(*p), formation, *o);
}

core::Expected<PolicyStrategy, std::string> PolicyStrategy::from_policy(learning::Policy policy,
                                                                        const Formation& formation,
                                                                        const PolicyStrategyOptions& options) {
  if (auto why = invalid_options(options)) return core::Unexpected(*why);
  auto checked = learning::Policy::from_file(policy.file(), soccer_policy_expectations(options.team_size));
  if (!checked) return core::Unexpected(checked.error().message);
  auto o = resolved(policy, options);
  if (!o) return core::Unexpected(o.error());
  return PolicyStrategy(std::move(policy), formation, *o);
}

agent::Decision PolicyStrategy::decide(const agent::WorldState& w, Status status) {
  const auto m = w.game.team_play_mode;
  if (w.game.unum == 0 || m == TeamPlayMode::kGameOver || m == TeamPlayMode::kUnknown ||
      m == TeamPlayMode::kBeforeKickOff || m == TeamPlayMode::kOurGoal || m == TeamPlayMode::kTheirGoal) {
    holding_ = false;
    return setup_.decide(w);
  }
  const agent::Observation obs = agent::build_observation(w);
  const std::vector<float> received = agent::received_messages(w, options_.team_size, policy_.message_size());
  const auto selection = options_.sample ? learning::ActionSelection::kSample : learning::ActionSelection::kGreedy;
  // The network runs on every call for the message: in training every learner's message is
  // refreshed at every step of the team, which comes far more often than its own decisions.
  learning::PolicyStep step = policy_.act(obs.features, received, selection, &rng_);
  bool fresh = false;
  if (!holding_ || m != decided_mode_ || clock_.due(w.cycle - decided_cycle_, status)) {
    fresh = true;
    last_action_ = step.action;
    holding_ = true;
    decided_cycle_ = w.cycle;
    decided_mode_ = m;
    ++decisions_;
  }
  agent::Decision d = agent::decision_for(actions_, last_action_, w, formation_->position(w.game.unum, w.ball.position));
  d.message = std::move(step.message);
  d.fresh = fresh;
  return d;
}

}  // namespace ssl::behaviors
