#include "learning/io/checkpoint.hpp"

#include "learning/policy/binary_file.hpp"

namespace ssl::learning {

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  if (c.kind != CheckpointKind::kTraining) {
    throw CheckpointError(path.string() + ": policy files are written by write_policy_file, not as checkpoints");
  }
  ByteWriter payload;
  payload.put_string(c.experiment_xml);
  payload.put_string(c.observation_layout);
  payload.put<std::int64_t>(c.episodes);
  payload.put<std::int64_t>(c.env_steps);
  payload.put_vector(c.worker_episodes);
  payload.put_vector(c.recent_returns);
  payload.put_vector(c.optimizer.params);
  payload.put_vector(c.optimizer.m);
  payload.put_vector(c.optimizer.v);
  payload.put<std::int64_t>(c.optimizer.step);
  if (auto r = write_envelope(path, FileKind::kTraining, payload.bytes()); !r) throw CheckpointError(r.error());
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  const std::string name = path.string();
  auto envelope = read_envelope(path);
  if (!envelope) throw CheckpointError(envelope.error().message);
  const Envelope& e = *envelope;
  if (e.version < kOldestFileFormatVersion || e.version > kFileFormatVersion) {
    throw CheckpointError(name + ": checkpoint format version " + std::to_string(e.version) + ", this build reads " +
                          std::to_string(kOldestFileFormatVersion) + " to " + std::to_string(kFileFormatVersion));
  }
  if (e.kind != 1 && e.kind != 2) throw CheckpointError(name + ": unknown checkpoint kind " + std::to_string(e.kind));
  if (e.kind == 2 && e.version >= 3) {
    throw CheckpointError(name + ": a policy file of format " + std::to_string(e.version) +
                          ", not a training checkpoint (read it with read_policy_file)");
  }
  // Formats 2 and 3 share the training payload; a format-2 policy file has it too, without
  // the optimizer moments.
  try {
    ByteReader r = e.payload_reader(name);
    Checkpoint c;
    c.kind = static_cast<CheckpointKind>(e.kind);
    c.experiment_xml = r.get_string();
    c.observation_layout = r.get_string();
    c.episodes = r.get<std::int64_t>();
    c.env_steps = r.get<std::int64_t>();
    c.worker_episodes = r.get_vector<std::int64_t>();
    c.recent_returns = r.get_vector<double>();
    c.optimizer.params = r.get_vector<float>();
    c.optimizer.m = r.get_vector<float>();
    c.optimizer.v = r.get_vector<float>();
    c.optimizer.step = r.get<std::int64_t>();
    if (!r.at_end()) r.fail("trailing bytes");
    if (c.kind == CheckpointKind::kTraining &&
        (c.optimizer.m.size() != c.optimizer.params.size() || c.optimizer.v.size() != c.optimizer.params.size())) {
      r.fail("optimizer moments do not match the parameters");
    }
    return c;
  } catch (const FileFormatError& err) {
    throw CheckpointError(err.what());
  }
}

}  // namespace ssl::learning
