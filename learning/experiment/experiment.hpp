#pragma once
// An experiment file (DESIGN.md, "Files users touch"): one XML document, validated against
// learning/schemas/experiment.xsd, that holds every setting of a training run. Overrides from
// the command line (`--set key=value`, key = element.attribute or env.param.NAME) are applied to
// the validated document's values and the result is validated again, so an override is held to
// the same schema as the file. The resolved experiment is written into the run's output folder
// and into every checkpoint, so a run can be repeated or evaluated from what it left behind.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/config/xml_schema.hpp"
#include "learning/a3c3/a3c3_config.hpp"
#include "learning/optim/shared_parameters.hpp"

namespace ssl::learning {

struct Experiment {
  std::string name;
  std::uint64_t seed = 0;
  std::string env_name;
  std::vector<std::pair<std::string, std::string>> env_params;  // as written, checked by the registry
  A3c3Config a3c3;
  int workers = 1;
  SharingMode sharing = SharingMode::kStriped;
  std::int64_t budget_env_steps = 0;  // 0: no bound; totals over all workers (Decision 8)
  std::int64_t budget_episodes = 0;
  std::filesystem::path output_dir;
  std::int64_t checkpoint_every = 500;  // episodes over all workers; 0: only at the end
  std::string source;                   // where it was read from, for messages
};

const core::XmlSchema& experiment_schema();

// Throws core::ConfigError naming the file and line (or the override) of every problem.
Experiment load_experiment(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
Experiment parse_experiment(std::string_view text, const std::string& source_name,
                            const std::vector<std::string>& overrides = {});

// The value of algorithm.critic_inputs that gives `config`'s critic its inputs (the sum of the
// flags 1 actions, 2 messages, 4 own observation).
int critic_inputs_code(const A3c3Config& config);

// The experiment as a complete XML document (every value spelled out) that parses back to it.
std::string experiment_to_xml(const Experiment& experiment);

}  // namespace ssl::learning
