#include "learning/policy/policy.hpp"

#include <stdexcept>

#include "learning/nn/softmax.hpp"

namespace ssl::learning {

namespace {

core::Unexpected<PolicyError> mismatch(PolicyErrorKind kind, const std::string& source, const std::string& what,
                                       const std::string& file_value, const std::string& expected) {
  return core::Unexpected(
      PolicyError{kind, source + ": " + what + " is " + file_value + " in the file, " + expected + " here"});
}

}  // namespace

Policy::Policy(PolicyFile file)
    : file_(std::move(file)), actor_ws_(file_.actor.shape, 1), probs_(static_cast<std::size_t>(file_.actions), 0.0f) {
  if (file_.communicator) comm_ws_ = MlpWorkspace<float>(file_.communicator->shape, 1);
}

core::Expected<Policy, PolicyError> Policy::load(const std::filesystem::path& path, const PolicyExpectations& expect) {
  auto f = read_policy_file(path);
  if (!f) return core::Unexpected(f.error());
  return from_file(std::move(*f), expect, path.string());
}

core::Expected<Policy, PolicyError> Policy::from_file(PolicyFile f, const PolicyExpectations& e, const std::string& source) {
  if (auto ok = validate_policy_file(f, source); !ok) return core::Unexpected(ok.error());
  if (e.env_name && *e.env_name != f.env_name) {
    return mismatch(PolicyErrorKind::kEnvironment, source, "the environment", "'" + f.env_name + "'",
                    "'" + *e.env_name + "'");
  }
  if (e.observation_version && *e.observation_version != f.observation_version) {
    const std::string in_file = f.observation_version == kUnknownObservationVersion
                                    ? std::string("unknown")
                                    : std::to_string(f.observation_version);
    return mismatch(PolicyErrorKind::kObservationVersion, source, "the observation layout version", in_file,
                    std::to_string(*e.observation_version));
  }
  if (e.observation_size && *e.observation_size != f.observation_size) {
    return mismatch(PolicyErrorKind::kSize, source, "the observation size", std::to_string(f.observation_size),
                    std::to_string(*e.observation_size));
  }
  if (e.actions && *e.actions != f.actions) {
    return mismatch(PolicyErrorKind::kSize, source, "the action count", std::to_string(f.actions),
                    std::to_string(*e.actions));
  }
  if (e.senders && f.message_size > 0 && *e.senders != f.senders) {
    return mismatch(PolicyErrorKind::kSize, source, "the number of message senders", std::to_string(f.senders),
                    std::to_string(*e.senders));
  }
  if (e.max_message_size && f.message_size > *e.max_message_size) {
    return mismatch(PolicyErrorKind::kSize, source, "the message size", std::to_string(f.message_size),
                    "at most " + std::to_string(*e.max_message_size));
  }
  return Policy(std::move(f));
}

PolicyStep Policy::act(std::span<const float> observation, std::span<const float> received, ActionSelection selection,
                       Rng* rng) {
  const int no = file_.observation_size;
  const int nr = received_size();
  if (observation.size() != static_cast<std::size_t>(no) || received.size() != static_cast<std::size_t>(nr)) {
    throw std::invalid_argument("Policy::act: " + std::to_string(observation.size()) + " observation and " +
                                std::to_string(received.size()) + " received values given, the policy takes " +
                                std::to_string(no) + " and " + std::to_string(nr));
  }
  if (selection == ActionSelection::kSample && rng == nullptr) {
    throw std::invalid_argument("Policy::act: sampling needs an Rng");
  }
  auto& in = actor_ws_.input();
  for (int i = 0; i < no; ++i) {
    const auto k = static_cast<std::size_t>(i);
    in(i, 0) = file_.observation_mean.empty() ? observation[k]
                                              : (observation[k] - file_.observation_mean[k]) / file_.observation_std[k];
  }
  for (int i = 0; i < nr; ++i) in(no + i, 0) = received[static_cast<std::size_t>(i)];
  mlp_forward<float>(file_.actor.shape, file_.actor.params, actor_ws_, 1);
  Eigen::Map<Mat<float>> p(probs_.data(), file_.actions, 1);
  softmax_forward<float>(actor_ws_.output().leftCols(1), p);

  PolicyStep step;
  if (selection == ActionSelection::kGreedy) {
    for (int a = 1; a < file_.actions; ++a) {
      if (probs_[static_cast<std::size_t>(a)] > probs_[static_cast<std::size_t>(step.action)]) step.action = a;
    }
  } else {
    step.action = rng->categorical(probs_, file_.actions);
  }
  if (file_.communicator) {
    // a3c3.md §1.1: the communicator sees the (normalised) local observation only.
    comm_ws_.input().col(0) = in.col(0).head(no);
    mlp_forward<float>(file_.communicator->shape, file_.communicator->params, comm_ws_, 1);
    const auto& m = comm_ws_.output();
    step.message.assign(m.data(), m.data() + file_.message_size);
  }
  return step;
}

}  // namespace ssl::learning
