#pragma once
// Environments by name ("poc/pursuit", ...), each with its declared parameters, a factory and,
// where the environment has one, its hand-written centralized controller. Workers are threads
// that each make their own instances: make() may be called from many threads once the
// registry is filled (it is only read then).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envs/api/env_params.hpp"
#include "envs/api/joint_policy.hpp"
#include "envs/api/multi_agent_env.hpp"

namespace ssl::envs {

struct EnvEntry {
  std::string name;
  std::string summary;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<MultiAgentEnv>(const ResolvedParams&)> make_env;
  // Empty when the environment has no heuristic controller.
  std::function<std::unique_ptr<JointPolicy>(const ResolvedParams&)> make_heuristic;
};

class EnvRegistry {
 public:
  // Throws EnvError on an empty or duplicate name, or a missing factory.
  void add(EnvEntry entry);

  bool contains(const std::string& name) const;
  std::vector<std::string> names() const;  // sorted
  // Throws EnvError for an unknown name (the message lists the known ones).
  const EnvEntry& entry(const std::string& name) const;

  // Check `params` against the declaration and build; EnvError on any mismatch.
  ResolvedParams resolve(const std::string& name, const EnvParams& params = {}) const;
  std::unique_ptr<MultiAgentEnv> make(const std::string& name, const EnvParams& params = {}) const;
  // `count` independent instances with the same parameters, e.g. one per worker.
  std::vector<std::unique_ptr<MultiAgentEnv>> make_many(const std::string& name, int count,
                                                        const EnvParams& params = {}) const;
  // The environment's centralized controller for the same parameters.
  std::unique_ptr<JointPolicy> make_heuristic(const std::string& name,
                                              const EnvParams& params = {}) const;

  // An environment whose heuristic runs inside it (its players decide for themselves and the
  // actions are ignored) names the parameters that switch it on; a baseline is then scored by
  // building the env with them, so the same env code judges both. Throws EnvError for an
  // unknown name or parameter.
  void set_heuristic_params(const std::string& name, EnvParams params);
  // Those parameters, or nothing.
  const EnvParams* heuristic_params(const std::string& name) const;

 private:
  std::unique_ptr<MultiAgentEnv> build(const std::string& name, const ResolvedParams& params) const;

  std::vector<EnvEntry> entries_;
  std::map<std::string, EnvParams> heuristic_params_;
};

}  // namespace ssl::envs
