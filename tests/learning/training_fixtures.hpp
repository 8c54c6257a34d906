#pragma once
// Shared by the trainer and command tests: a scratch folder, a registry with the POC suite and a
// test environment whose reward turns NaN on a chosen episode, and small experiments.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "envs/api/env_registry.hpp"
#include "envs/api/message_routing.hpp"
#include "envs/poc/poc_registry.hpp"
#include "learning/experiment/experiment.hpp"

namespace ssl::learning::testing {

namespace fs = std::filesystem;

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag)
      : path_(fs::temp_directory_path() / ("ssl_learning_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two agents, 10-step episodes, reward 1 per step, except that every step of episode number
// `nan_episode` (counted over this instance's resets, from 0) is rewarded NaN.
class NanRewardEnv final : public envs::MultiAgentEnv {
 public:
  explicit NanRewardEnv(int nan_episode)
      : MultiAgentEnv(envs::EnvSpec{"test/nan_reward", 2, 2, 2, 3, 1, envs::RewardKind::kTeam, 50, {}}),
        nan_episode_(nan_episode) {}
  std::unique_ptr<MultiAgentEnv> clone() const override { return std::make_unique<NanRewardEnv>(*this); }

 private:
  void on_reset(envs::TimeStep& out) override {
    ++episode_;
    t_ = 0;
    write(out);
  }
  void on_step(std::span<const int> actions, envs::TimeStep& out) override {
    ++t_;
    const float r = episode_ == nan_episode_ ? std::numeric_limits<float>::quiet_NaN() : 1.0f + 0.1f * static_cast<float>(actions[0]);
    out.rewards.setConstant(r);
    out.terminated = t_ >= 10;
    write(out);
  }
  void write(envs::TimeStep& out) {
    for (int i = 0; i < 2; ++i) {
      out.observations(i, 0) = static_cast<float>(i);
      out.observations(i, 1) = static_cast<float>(t_) / 10.0f;
      out.central_observations.row(i).setConstant(static_cast<float>(t_) / 10.0f);
    }
    out.delivery = envs::all_to_all_delivery(2);
  }
  int nan_episode_;
  int episode_ = -1;
  int t_ = 0;
};

inline envs::EnvRegistry test_registry() {
  envs::EnvRegistry r;
  envs::poc::register_poc_envs(r);
  r.add(envs::EnvEntry{"test/nan_reward",
                       "reward NaN on one episode",
                       {{"nan_episode", envs::ParamType::kInt, 1000000, 0, 1e9, "episode of NaN rewards"}},
                       [](const envs::ResolvedParams& p) { return std::make_unique<NanRewardEnv>(p.get_int("nan_episode")); },
                       {}});
  return r;
}

// A small but complete experiment: every element present, small networks so tests are quick.
inline std::string experiment_text(const std::string& env, const std::string& env_params, int comm, int workers,
                                   int episodes, const fs::path& out, int checkpoint_every) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n<experiment name=\"test\" seed=\"7\">\n  <env name=\"" << env << "\">" << env_params
    << "</env>\n"
    << "  <algorithm name=\"a3c3\" gamma=\"0.9\" learning_rate=\"1e-3\" comm_size=\"" << comm << "\" n_step=\"5\"/>\n"
    << "  <network comm_hidden=\"8\" hidden1=\"16\" hidden2=\"8\"/>\n"
    << "  <channel/>\n  <original/>\n"
    << "  <workers count=\"" << workers << "\"/>\n"
    << "  <budget episodes=\"" << episodes << "\"/>\n"
    << "  <output dir=\"" << out.string() << "\" checkpoint_every=\"" << checkpoint_every << "\"/>\n"
    << "</experiment>\n";
  return x.str();
}

}  // namespace ssl::learning::testing
