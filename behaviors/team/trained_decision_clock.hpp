#pragma once
// The decision lengths a policy was trained with, so that `ssl-agent --policy` and the bench
// that plays a policy in agent processes ask it as its training environment did without being
// told: a policy trained on 2 s decisions and played on 20 s ones (or the other way round)
// plays another game than the one it learned.
#include <string>
#include <string_view>

#include "behaviors/team/decision_clock.hpp"
#include "core/expected.hpp"
#include "learning/policy/policy_file.hpp"

namespace ssl::behaviors {

// The env parameters `min_decision_cycles` and `max_decision_cycles` of an experiment file's
// text (learning/experiment's format); a parameter it does not set has the match
// environment's default (DecisionClock{}), as in training. The error names `source` and what
// does not parse or fit.
core::Expected<DecisionClock, std::string> decision_clock_of_experiment(std::string_view experiment_xml,
                                                                        const std::string& source);
// The same for the experiment embedded in a policy file; a file without one gets the defaults.
core::Expected<DecisionClock, std::string> trained_decision_clock(const learning::PolicyFile& file,
                                                                  const std::string& source);

}  // namespace ssl::behaviors
