#pragma once
// Checkpoint and policy files (DESIGN.md, "Files users touch"): one versioned, checksummed
// binary file, written atomically (temporary file, fsync, rename, fsync of the folder), so that
// a crash or a diverged run never leaves a half-written or corrupt file where the last good one
// was. A checkpoint holds everything a single-worker run needs to continue identically (global
// parameters, Adam moments and step, counters); a policy file holds the parameters only. Both
// carry the resolved experiment they came from, which says how to rebuild env and networks.
//
// Layout (little-endian): "3DSSLA3C" magic, u32 format version, u32 kind, u64 payload size,
// payload, u64 FNV-1a hash of the payload.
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

// 2: the communicator starts on a 64-byte boundary of the parameter vector (a3c3_model.hpp).
inline constexpr std::uint32_t kCheckpointVersion = 2;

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

// Writes atomically; throws CheckpointError naming the path and the failing call.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);
// Throws CheckpointError on a missing, truncated, corrupt (checksum) or unknown-version file.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace ssl::learning
