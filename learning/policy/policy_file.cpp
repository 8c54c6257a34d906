#include "learning/policy/policy_file.hpp"

#include <cmath>
#include <cstdint>

#include "learning/policy/binary_file.hpp"

namespace ssl::learning {

namespace {

// Bounds far above any network we build, so that a corrupt size fails here and not in an
// allocation.
constexpr int kMaxLayers = 64;
constexpr int kMaxWidth = 1 << 16;

// Activation codes of the file: fixed numbers, independent of the enum's order.
std::uint32_t activation_code(Activation a) {
  switch (a) {
    case Activation::kLinear: return 0;
    case Activation::kRelu: return 1;
    case Activation::kElu: return 2;
    case Activation::kSigmoid: return 3;
    case Activation::kTanh: return 4;
  }
  return 0;
}

std::optional<Activation> activation_from_code(std::uint32_t code) {
  switch (code) {
    case 0: return Activation::kLinear;
    case 1: return Activation::kRelu;
    case 2: return Activation::kElu;
    case 3: return Activation::kSigmoid;
    case 4: return Activation::kTanh;
    default: return std::nullopt;
  }
}

void put_network(ByteWriter& w, const PolicyNetwork& n) {
  w.put<std::int32_t>(n.shape.input_size());
  w.put<std::uint32_t>(static_cast<std::uint32_t>(n.shape.layer_count()));
  for (std::size_t i = 0; i < n.shape.layer_count(); ++i) {
    w.put<std::int32_t>(n.shape.layer(i).size);
    w.put<std::uint32_t>(activation_code(n.shape.layer(i).activation));
  }
  w.put_vector(n.params);
}

PolicyNetwork get_network(ByteReader& r, const char* what) {
  const auto input = r.get<std::int32_t>();
  const auto count = r.get<std::uint32_t>();
  if (input <= 0 || input > kMaxWidth) r.fail(std::string(what) + ": input size " + std::to_string(input));
  if (count == 0 || count > kMaxLayers) r.fail(std::string(what) + ": " + std::to_string(count) + " layers");
  std::vector<LayerSpec> layers;
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto size = r.get<std::int32_t>();
    const auto code = r.get<std::uint32_t>();
    if (size <= 0 || size > kMaxWidth) {
      r.fail(std::string(what) + ": layer " + std::to_string(i) + " of size " + std::to_string(size));
    }
    const auto act = activation_from_code(code);
    if (!act) r.fail(std::string(what) + ": unknown activation code " + std::to_string(code));
    layers.push_back({size, *act});
  }
  PolicyNetwork n{MlpShape(input, std::move(layers)), {}};
  n.params = r.get_vector<float>();
  return n;
}

core::Unexpected<PolicyError> error(PolicyErrorKind kind, std::string message) {
  return core::Unexpected(PolicyError{kind, std::move(message)});
}

bool all_finite(const std::vector<float>& v) {
  for (const float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

core::Expected<core::Ok, PolicyError> validate_policy_file(const PolicyFile& f, const std::string& source) {
  auto corrupt = [&](const std::string& what) { return error(PolicyErrorKind::kCorrupt, source + ": " + what); };
  if (f.observation_size <= 0 || f.actions <= 0 || f.senders < 0 || f.message_size < 0 ||
      f.observation_size > kMaxWidth || f.actions > kMaxWidth || f.senders > kMaxWidth || f.message_size > kMaxWidth) {
    return corrupt("impossible sizes: observation " + std::to_string(f.observation_size) + ", actions " +
                   std::to_string(f.actions) + ", senders " + std::to_string(f.senders) + ", message " +
                   std::to_string(f.message_size));
  }
  // 64-bit: each factor is bounded, their product is not bounded by int.
  const std::int64_t received =
      f.message_size > 0 ? static_cast<std::int64_t>(f.senders) * static_cast<std::int64_t>(f.message_size) : 0;
  if (f.actor.shape.layer_count() == 0) return corrupt("no actor network");
  if (static_cast<std::int64_t>(f.actor.shape.input_size()) != f.observation_size + received) {
    return corrupt("the actor takes " + std::to_string(f.actor.shape.input_size()) + " inputs, observation " +
                   std::to_string(f.observation_size) + " + received messages " + std::to_string(received) +
                   " were declared");
  }
  if (f.actor.shape.output_size() != f.actions) {
    return corrupt("the actor has " + std::to_string(f.actor.shape.output_size()) + " outputs for " +
                   std::to_string(f.actions) + " actions");
  }
  if (f.actor.params.size() != f.actor.shape.parameter_count()) {
    return corrupt("the actor holds " + std::to_string(f.actor.params.size()) + " parameters, its layers need " +
                   std::to_string(f.actor.shape.parameter_count()));
  }
  if (!all_finite(f.actor.params)) return corrupt("the actor has non-finite weights");
  if ((f.message_size > 0) != f.communicator.has_value()) {
    return corrupt(f.message_size > 0 ? "messages of " + std::to_string(f.message_size) + " values but no communicator"
                                      : "a communicator without messages");
  }
  if (f.communicator) {
    const auto& c = *f.communicator;
    if (c.shape.input_size() != f.observation_size || c.shape.output_size() != f.message_size) {
      return corrupt("the communicator maps " + std::to_string(c.shape.input_size()) + " to " +
                     std::to_string(c.shape.output_size()) + " values, observation " +
                     std::to_string(f.observation_size) + " to message " + std::to_string(f.message_size) +
                     " were declared");
    }
    if (c.params.size() != c.shape.parameter_count()) {
      return corrupt("the communicator holds " + std::to_string(c.params.size()) + " parameters, its layers need " +
                     std::to_string(c.shape.parameter_count()));
    }
    if (!all_finite(c.params)) return corrupt("the communicator has non-finite weights");
  }
  if (f.observation_mean.size() != f.observation_std.size() ||
      (!f.observation_mean.empty() && f.observation_mean.size() != static_cast<std::size_t>(f.observation_size))) {
    return corrupt("observation normalisation of " + std::to_string(f.observation_mean.size()) + " means and " +
                   std::to_string(f.observation_std.size()) + " deviations for " + std::to_string(f.observation_size) +
                   " features");
  }
  if (!all_finite(f.observation_mean)) return corrupt("non-finite observation mean");
  for (std::size_t i = 0; i < f.observation_std.size(); ++i) {
    if (!(f.observation_std[i] > 0.0f) || !std::isfinite(f.observation_std[i])) {
      return corrupt("observation deviation " + std::to_string(i) + " is " + std::to_string(f.observation_std[i]) +
                     " (must be positive)");
    }
  }
  return core::Ok{};
}

core::Expected<core::Ok, PolicyError> write_policy_file(const std::filesystem::path& path, const PolicyFile& f) {
  if (auto ok = validate_policy_file(f, path.string()); !ok) return core::Unexpected(ok.error());
  ByteWriter w;
  w.put_string(f.env_name);
  w.put<std::uint32_t>(f.observation_version);
  w.put<std::int32_t>(f.observation_size);
  w.put<std::int32_t>(f.senders);
  w.put<std::int32_t>(f.message_size);
  w.put<std::int32_t>(f.actions);
  put_network(w, f.actor);
  w.put<std::uint8_t>(f.communicator ? 1 : 0);
  if (f.communicator) put_network(w, *f.communicator);
  w.put_vector(f.observation_mean);
  w.put_vector(f.observation_std);
  w.put_string(f.experiment_xml);
  w.put<std::int64_t>(f.episodes);
  w.put<std::int64_t>(f.env_steps);
  if (auto r = write_envelope(path, FileKind::kPolicy, w.bytes()); !r) return error(PolicyErrorKind::kIo, r.error());
  return core::Ok{};
}

namespace {

core::Expected<PolicyFile, PolicyError> decode(const core::Expected<Envelope, EnvelopeFailure>& envelope,
                                               const std::string& name) {
  if (!envelope) {
    const auto& e = envelope.error();
    switch (e.kind) {
      case EnvelopeError::kIo: return error(PolicyErrorKind::kIo, e.message);
      case EnvelopeError::kBadMagic: return error(PolicyErrorKind::kBadMagic, e.message);
      case EnvelopeError::kTruncated: return error(PolicyErrorKind::kTruncated, e.message);
      case EnvelopeError::kChecksum: return error(PolicyErrorKind::kChecksum, e.message);
    }
  }
  const Envelope& e = *envelope;
  if (e.kind != static_cast<std::uint32_t>(FileKind::kPolicy)) {
    return error(PolicyErrorKind::kWrongKind,
                 name + ": a training checkpoint (kind " + std::to_string(e.kind) + "), not a policy file");
  }
  if (e.version == 2) {
    return error(PolicyErrorKind::kOldFormat,
                 name + ": policy file format 2 stores no network layout and no observation layout version "
                        "(unknown layout); re-export it, or read it with the trainer's policy_from_any_file");
  }
  if (e.version != kFileFormatVersion) {
    return error(PolicyErrorKind::kUnsupportedVersion, name + ": policy file format version " +
                                                           std::to_string(e.version) + ", this build reads " +
                                                           std::to_string(kFileFormatVersion));
  }
  PolicyFile f;
  try {
    ByteReader r = e.payload_reader(name);
    f.env_name = r.get_string();
    f.observation_version = r.get<std::uint32_t>();
    f.observation_size = r.get<std::int32_t>();
    f.senders = r.get<std::int32_t>();
    f.message_size = r.get<std::int32_t>();
    f.actions = r.get<std::int32_t>();
    f.actor = get_network(r, "actor");
    const auto has_comm = r.get<std::uint8_t>();
    if (has_comm > 1) r.fail("communicator flag " + std::to_string(has_comm));
    if (has_comm == 1) f.communicator = get_network(r, "communicator");
    f.observation_mean = r.get_vector<float>();
    f.observation_std = r.get_vector<float>();
    f.experiment_xml = r.get_string();
    f.episodes = r.get<std::int64_t>();
    f.env_steps = r.get<std::int64_t>();
    if (!r.at_end()) r.fail("trailing bytes");
  } catch (const FileFormatError& err) {
    return error(PolicyErrorKind::kCorrupt, err.what());
  }
  if (auto ok = validate_policy_file(f, name); !ok) return core::Unexpected(ok.error());
  return f;
}

}  // namespace

core::Expected<PolicyFile, PolicyError> read_policy_file(const std::filesystem::path& path) {
  return decode(read_envelope(path), path.string());
}

core::Expected<PolicyFile, PolicyError> parse_policy_file(std::vector<char> bytes, const std::string& source) {
  return decode(parse_envelope(std::move(bytes), source), source);
}

}  // namespace ssl::learning
