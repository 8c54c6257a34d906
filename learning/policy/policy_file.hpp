#pragma once
// A policy file (DESIGN.md, "Files users touch"): what a deployment needs to act, and nothing of
// the trainer: the actor and communicator networks (layout and weights), the sizes of their
// inputs, and the metadata a deployment checks before it trusts the file: the environment's
// name and the version of its observation layout (a number the environment declares; this
// layer does not know what it means), with an optional per-feature normalisation of the
// observation. In the envelope of binary_file.hpp (format 3, kind kPolicy), written atomically.
//
// Format-2 policy files held the whole A3C3 parameter vector and the experiment only; their
// layout can be rebuilt by the trainer's side (learning/io/policy_export.hpp), which gives them
// kUnknownObservationVersion. This reader refuses them with PolicyErrorKind::kOldFormat.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/expected.hpp"
#include "learning/nn/mlp.hpp"

namespace ssl::learning {

// The observation version of a file written before files carried one: a caller that needs a
// particular layout rejects it.
inline constexpr std::uint32_t kUnknownObservationVersion = 0;

enum class PolicyErrorKind {
  kIo,                  // missing or unreadable file
  kBadMagic,            // not a 3dSSL file
  kTruncated,           // shorter than it declares
  kChecksum,            // the payload does not match its hash
  kUnsupportedVersion,  // a format this build does not read
  kOldFormat,           // format 2: no network layout in the file (see policy_export.hpp)
  kWrongKind,           // a training checkpoint
  kCorrupt,             // checksum fine but the content is inconsistent
  kEnvironment,         // made for another environment
  kObservationVersion,  // made for another observation layout
  kSize,                // observation, action or message sizes differ from what the caller has
};

struct PolicyError {
  PolicyErrorKind kind = PolicyErrorKind::kIo;
  std::string message;  // starts with the path
};

// One dense network: its shape and its flat parameters (linear.hpp's layout).
struct PolicyNetwork {
  MlpShape shape;
  std::vector<float> params;
};

struct PolicyFile {
  std::string env_name;
  std::uint32_t observation_version = kUnknownObservationVersion;
  int observation_size = 0;
  int senders = 0;       // S message slots in the actor's input
  int message_size = 0;  // C values per message; 0 without communication
  int actions = 0;
  // [observation, S·C received] -> ... -> |A| logits (the softmax is the policy's).
  PolicyNetwork actor;
  // observation -> ... -> C values in [-1, 1]; absent when message_size is 0.
  std::optional<PolicyNetwork> communicator;
  // Both empty (identity) or observation_size long; x' = (x - mean) / std before both networks.
  std::vector<float> observation_mean;
  std::vector<float> observation_std;
  // Where it came from (for people and ssl-eval): the resolved experiment and the training
  // counters at export.
  std::string experiment_xml;
  std::int64_t episodes = 0;
  std::int64_t env_steps = 0;
};

// The sizes and values agree with each other (the checks read_policy_file applies).
core::Expected<core::Ok, PolicyError> validate_policy_file(const PolicyFile& file, const std::string& source);

core::Expected<core::Ok, PolicyError> write_policy_file(const std::filesystem::path& path, const PolicyFile& file);
core::Expected<PolicyFile, PolicyError> read_policy_file(const std::filesystem::path& path);

}  // namespace ssl::learning
