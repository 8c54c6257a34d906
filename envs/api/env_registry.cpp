#include "envs/api/env_registry.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "envs/api/env_error.hpp"

namespace ssl::envs {

void EnvRegistry::add(EnvEntry entry) {
  if (entry.name.empty()) throw EnvError("EnvRegistry::add: an environment needs a name");
  if (contains(entry.name)) {
    throw EnvError("EnvRegistry::add: environment '" + entry.name + "' is already registered");
  }
  if (!entry.make_env) {
    throw EnvError("EnvRegistry::add: environment '" + entry.name + "' has no factory");
  }
  entries_.push_back(std::move(entry));
}

bool EnvRegistry::contains(const std::string& name) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const EnvEntry& e) { return e.name == name; });
}

std::vector<std::string> EnvRegistry::names() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.name);
  std::sort(out.begin(), out.end());
  return out;
}

const EnvEntry& EnvRegistry::entry(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return e;
  }
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw EnvError("unknown environment '" + name + "' (known: " + (known.empty() ? "none" : known) +
                 ")");
}

ResolvedParams EnvRegistry::resolve(const std::string& name, const EnvParams& params) const {
  const EnvEntry& e = entry(name);
  return ResolvedParams(e.name, e.params, params);
}

std::unique_ptr<MultiAgentEnv> EnvRegistry::make(const std::string& name,
                                                 const EnvParams& params) const {
  return build(name, resolve(name, params));
}

std::unique_ptr<MultiAgentEnv> EnvRegistry::build(const std::string& name,
                                                  const ResolvedParams& params) const {
  try {
    return entry(name).make_env(params);
  } catch (const EnvError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    // A combination the per-parameter ranges could not rule out (e.g. a window wider than
    // the map): reported like any other bad parameter.
    throw EnvError("environment '" + name + "': " + e.what());
  }
}

std::vector<std::unique_ptr<MultiAgentEnv>> EnvRegistry::make_many(const std::string& name,
                                                                   int count,
                                                                   const EnvParams& params) const {
  if (count < 0) throw EnvError("make_many '" + name + "': count must be >= 0");
  const ResolvedParams resolved = resolve(name, params);
  std::vector<std::unique_ptr<MultiAgentEnv>> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out.push_back(build(name, resolved));
  return out;
}

std::unique_ptr<JointPolicy> EnvRegistry::make_heuristic(const std::string& name,
                                                         const EnvParams& params) const {
  const EnvEntry& e = entry(name);
  if (!e.make_heuristic) throw EnvError("environment '" + name + "' has no heuristic controller");
  return e.make_heuristic(resolve(name, params));
}

void EnvRegistry::set_heuristic_params(const std::string& name, EnvParams params) {
  resolve(name, params);
  heuristic_params_[name] = std::move(params);
}

const EnvParams* EnvRegistry::heuristic_params(const std::string& name) const {
  entry(name);
  const auto it = heuristic_params_.find(name);
  return it == heuristic_params_.end() ? nullptr : &it->second;
}

}  // namespace ssl::envs
