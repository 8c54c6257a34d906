#pragma once
// Training checkpoints (DESIGN.md, "Files users touch"), in the versioned, checksummed envelope
// of policy/binary_file.hpp, written atomically, so that a crash or a diverged run never leaves
// a half-written or corrupt file where the last good one was. A checkpoint holds everything a
// single-worker run needs to continue identically (global parameters, Adam moments and step,
// counters) and the resolved experiment it came from, which says how to rebuild env and
// networks. Policy files have their own payload (policy/policy_file.hpp); the parameters-only
// policy files of format 2 are still read here, as kind kPolicy.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/optim/shared_parameters.hpp"

namespace ssl::learning {

class CheckpointError : public std::runtime_error {
 public:
  explicit CheckpointError(const std::string& message) : std::runtime_error(message) {}
};

enum class CheckpointKind : std::uint32_t { kTraining = 1, kPolicy = 2 };

struct Checkpoint {
  CheckpointKind kind = CheckpointKind::kTraining;
  std::string experiment_xml;      // the resolved experiment of the run
  std::string observation_layout;  // env name and sizes the networks were built for
  std::int64_t episodes = 0;       // over all workers (Decision 8)
  std::int64_t env_steps = 0;
  std::vector<std::int64_t> worker_episodes;  // episodes played by each worker
  std::vector<double> recent_returns;         // the progress window (last 100 returns)
  AdamSnapshot optimizer;                     // params always; m, v, step only in kTraining
};

// Writes a kTraining checkpoint atomically; throws CheckpointError naming the path and the
// failing call (and for a kPolicy value: policy files are written by write_policy_file).
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);
// Throws CheckpointError on a missing, truncated, corrupt (checksum) or unknown-version file,
// and on a policy file of the current format (read_policy_file reads those).
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace ssl::learning
