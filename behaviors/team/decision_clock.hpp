#pragma once
// When a learned player decides again. The match environment (ssl_gym/match) trains a policy
// with this rule and `ssl-agent --policy` plays it with the same one, so that the policy is
// asked in the situations it learned from: a decision lasts at least `min_cycles` and at most
// `max_cycles`, and in between it ends when the running behaviour reports done (a kick made, a
// walk arrived, a get-up finished). A behaviour that is merely abortable is no reason to ask:
// a walk is abortable on every cycle, and asking there would re-decide every cycle.
//
// The longest decision, 20 s, outlasts a kick from anywhere round the ball (a median of about
// 16.5 s on the stand-in) and a walk across a third of the field. With 2 s, a kick is
// re-decided several times before it is made, so a policy only kicks by choosing "kick" again
// and again: uniformly random actions completed 0.15 Passing passes per episode that way,
// against 1.4 with 20 s (20 episodes each), and the learner never saw a reward to learn from.
#include <optional>
#include <string>
#include <string_view>

#include "behaviors/skills/behaviour.hpp"
#include "core/expected.hpp"

namespace ssl::behaviors {

struct DecisionClock {
  int min_cycles = 10;
  int max_cycles = 1000;

  // What is wrong with the bounds (1 <= min <= max), or nothing.
  std::optional<std::string> invalid() const;
  // The longest decision is over, whatever the behaviour does.
  bool expired(int elapsed_cycles) const { return elapsed_cycles >= max_cycles; }
  // `elapsed_cycles`: cycles played since the decision was made; `status`: what the running
  // behaviour reported on the last of them.
  bool due(int elapsed_cycles, Status status) const {
    if (expired(elapsed_cycles)) return true;
    return elapsed_cycles >= min_cycles && status == Status::kDone;
  }
};

// "MIN:MAX" (ssl-agent --decision-cycles); the error says what does not parse or fit.
core::Expected<DecisionClock, std::string> parse_decision_cycles(std::string_view text);

}  // namespace ssl::behaviors
