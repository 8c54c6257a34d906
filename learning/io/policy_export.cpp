#include "learning/io/policy_export.hpp"

#include <algorithm>
#include <sstream>

#include "learning/experiment/experiment.hpp"

namespace ssl::learning {

namespace {

// The actor as one network: the trunk's layers, then the policy head's.
MlpShape actor_shape(const A3c3Model& model) {
  std::vector<LayerSpec> layers;
  for (const MlpShape* s : {&model.actor_trunk(), &model.policy_head()}) {
    for (std::size_t i = 0; i < s->layer_count(); ++i) layers.push_back(s->layer(i));
  }
  return MlpShape(model.actor_input_size(), std::move(layers));
}

bool same_layout(const MlpShape& a, const MlpShape& b) {
  if (a.input_size() != b.input_size() || a.layer_count() != b.layer_count()) return false;
  for (std::size_t i = 0; i < a.layer_count(); ++i) {
    if (a.layer(i).size != b.layer(i).size || a.layer(i).activation != b.layer(i).activation) return false;
  }
  return true;
}

// "name agents=.. obs=.. central=.. actions=.. senders=.." (trainer.hpp's observation_layout).
std::optional<A3c3EnvSizes> sizes_from_layout(const std::string& layout) {
  A3c3EnvSizes s;
  int found = 0;
  std::istringstream in(layout);
  std::string word;
  while (in >> word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = word.substr(0, eq);
    int value = 0;
    try {
      value = std::stoi(word.substr(eq + 1));
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (key == "obs") s.observation = value, ++found;
    if (key == "central") s.central_observation = value, ++found;
    if (key == "actions") s.actions = value, ++found;
    if (key == "senders") s.senders = value, ++found;
    if (key == "agents") s.agents = value;  // matters only to a critic that sees actions
  }
  if (found != 4) return std::nullopt;
  return s;
}

}  // namespace

PolicyFile export_policy(const A3c3Model& model, std::span<const float> params, const PolicyProvenance& p) {
  if (params.size() != model.parameter_count()) {
    throw CheckpointError("export_policy: " + std::to_string(params.size()) + " parameters for a model of " +
                          std::to_string(model.parameter_count()));
  }
  PolicyFile f;
  f.env_name = p.env_name;
  f.observation_version = p.observation_version;
  f.observation_size = model.env().observation;
  f.senders = model.env().senders;
  f.message_size = model.comm_size();
  f.actions = model.env().actions;
  f.actor.shape = actor_shape(model);
  const auto actor = params.subspan(model.actor_trunk_offset(), f.actor.shape.parameter_count());
  f.actor.params.assign(actor.begin(), actor.end());
  if (model.communicates()) {
    const auto comm = params.subspan(model.communicator_offset(), model.communicator().parameter_count());
    f.communicator = PolicyNetwork{model.communicator(), {comm.begin(), comm.end()}};
  }
  f.experiment_xml = p.experiment_xml;
  f.episodes = p.episodes;
  f.env_steps = p.env_steps;
  return f;
}

std::vector<float> model_parameters(const A3c3Model& model, const PolicyFile& f, const std::string& source) {
  const bool comm_ok = model.communicates() ? f.communicator && same_layout(f.communicator->shape, model.communicator())
                                            : !f.communicator;
  if (!same_layout(f.actor.shape, actor_shape(model)) || !comm_ok || f.senders != model.env().senders ||
      f.message_size != model.comm_size()) {
    throw CheckpointError(source + ": the policy's networks are not the ones its experiment builds");
  }
  std::vector<float> params(model.parameter_count(), 0.0f);
  std::copy(f.actor.params.begin(), f.actor.params.end(), params.begin() + static_cast<std::ptrdiff_t>(model.actor_trunk_offset()));
  if (f.communicator) {
    std::copy(f.communicator->params.begin(), f.communicator->params.end(),
              params.begin() + static_cast<std::ptrdiff_t>(model.communicator_offset()));
  }
  return params;
}

core::Expected<PolicyFile, PolicyError> policy_from_any_file(const std::filesystem::path& path) {
  auto f = read_policy_file(path);
  if (f || f.error().kind != PolicyErrorKind::kOldFormat) return f;
  const std::string name = path.string();
  try {
    const Checkpoint c = read_checkpoint(path);
    const auto sizes = sizes_from_layout(c.observation_layout);
    if (!sizes) {
      return core::Unexpected(PolicyError{PolicyErrorKind::kCorrupt,
                                          name + ": unreadable observation layout '" + c.observation_layout + "'"});
    }
    const Experiment e = parse_experiment(c.experiment_xml, name + " (embedded experiment)");
    const A3c3Model model(*sizes, e.a3c3);
    if (c.optimizer.params.size() != model.parameter_count()) {
      return core::Unexpected(PolicyError{
          PolicyErrorKind::kCorrupt, name + ": holds " + std::to_string(c.optimizer.params.size()) +
                                         " parameters, the networks of its experiment need " +
                                         std::to_string(model.parameter_count())});
    }
    return export_policy(model, c.optimizer.params,
                         {e.env_name, kUnknownObservationVersion, c.experiment_xml, c.episodes, c.env_steps});
  } catch (const std::exception& err) {
    return core::Unexpected(PolicyError{PolicyErrorKind::kCorrupt, err.what()});
  }
}

}  // namespace ssl::learning
