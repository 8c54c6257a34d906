#pragma once
// Between the trainer's A3C3 model and the inference-only policy file (policy/policy_file.hpp):
// the actor (trunk and policy head, which sit next to each other in the flat parameter vector)
// and the communicator are cut out of the parameters; the critic stays behind, since acting
// never needs it (a3c3.md §1.1).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/expected.hpp"
#include "learning/a3c3/a3c3_model.hpp"
#include "learning/io/checkpoint.hpp"
#include "learning/policy/policy_file.hpp"

namespace ssl::learning {

struct PolicyProvenance {
  std::string env_name;
  std::uint32_t observation_version = kUnknownObservationVersion;
  std::string experiment_xml;
  std::int64_t episodes = 0;
  std::int64_t env_steps = 0;
};

PolicyFile export_policy(const A3c3Model& model, std::span<const float> params, const PolicyProvenance& provenance);

// The inverse, for evaluating a policy file with the trainer's code: the model's flat vector
// with the actor and the communicator in place and zeros elsewhere. Throws CheckpointError when
// the file's networks are not the model's.
std::vector<float> model_parameters(const A3c3Model& model, const PolicyFile& file, const std::string& source);

// A policy file of the current format, or a format-2 one (the whole parameter vector and the
// experiment), rebuilt through its experiment with kUnknownObservationVersion.
core::Expected<PolicyFile, PolicyError> policy_from_any_file(const std::filesystem::path& path);

}  // namespace ssl::learning
