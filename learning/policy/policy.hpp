#pragma once
// A trained policy for acting only (DESIGN.md: the agent uses the inference part of learning/,
// a policy file and an Eigen MLP, never the trainer): the A3C3 actor and communicator of one
// agent (a3c3.md §1.1), loaded from a policy file and checked against what the caller will
// feed it. The forward passes are learning/nn's, so the probabilities are the trainer's.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/expected.hpp"
#include "learning/nn/mlp.hpp"
#include "learning/nn/rng.hpp"
#include "learning/policy/policy_file.hpp"

namespace ssl::learning {

// What the caller has; each given field must match the file or loading fails. A caller that
// sets observation_version rejects files of kUnknownObservationVersion too.
struct PolicyExpectations {
  std::optional<std::string> env_name;
  std::optional<std::uint32_t> observation_version;
  std::optional<int> observation_size;
  std::optional<int> actions;
  std::optional<int> senders;
  std::optional<int> max_message_size;  // what the caller's channel can carry
};

enum class ActionSelection { kGreedy, kSample };

struct PolicyStep {
  int action = 0;
  std::vector<float> message;  // message_size values in [-1, 1]; empty without communication
};

class Policy {
 public:
  static core::Expected<Policy, PolicyError> load(const std::filesystem::path& path,
                                                  const PolicyExpectations& expect = {});
  static core::Expected<Policy, PolicyError> from_file(PolicyFile file, const PolicyExpectations& expect = {},
                                                       const std::string& source = "policy");

  const PolicyFile& file() const { return file_; }
  int observation_size() const { return file_.observation_size; }
  int actions() const { return file_.actions; }
  int message_size() const { return file_.message_size; }
  int senders() const { return file_.senders; }
  int received_size() const { return file_.message_size > 0 ? file_.senders * file_.message_size : 0; }

  // One agent: its observation (observation_size values) and the messages it received
  // (received_size values, S slots of C; zeros for a missing sender, a3c3.md §1.2). Greedy
  // takes the most likely action (the first of equals); kSample draws from the softmax with
  // `rng` (required then). Throws std::invalid_argument on wrong sizes or a missing rng.
  PolicyStep act(std::span<const float> observation, std::span<const float> received, ActionSelection selection,
                 Rng* rng = nullptr);
  // The action probabilities of the last act() (actions() values).
  std::span<const float> probabilities() const { return {probs_.data(), probs_.size()}; }

 private:
  explicit Policy(PolicyFile file);
  PolicyFile file_;
  MlpWorkspace<float> actor_ws_;
  MlpWorkspace<float> comm_ws_;
  std::vector<float> probs_;
};

}  // namespace ssl::learning
