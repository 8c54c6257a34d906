// A policy exported by the trainer acts as the trainer's own actor does (learning/policy/policy.hpp).
#include "learning/policy/policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "learning/a3c3/a3c3_net.hpp"
#include "learning/a3c3/trainer.hpp"
#include "learning/io/checkpoint.hpp"
#include "learning/io/policy_export.hpp"
#include "learning/nn/aligned_vector.hpp"
#include "tests/learning/training_fixtures.hpp"

namespace ssl::learning {
namespace {

using testing::experiment_text;
using testing::ScratchDir;
using testing::test_registry;

struct Trained {
  Experiment experiment;
  envs::EnvSpec spec;
  AlignedFloats params;  // the trainer's final global parameters
};

Trained train_pursuit(const std::filesystem::path& out, int comm) {
  const char* params = "<param name=\"max_episode_steps\" value=\"30\"/>";
  Trained t{parse_experiment(experiment_text("poc/pursuit", params, comm, 1, 4, out, 0), "pursuit.xml"), {}, {}};
  const auto reg = test_registry();
  train(t.experiment, reg, {});
  t.spec = reg.make(t.experiment.env_name, env_params(t.experiment))->spec();
  const auto c = read_checkpoint(out / "checkpoint.ckpt");
  t.params.assign(c.optimizer.params.begin(), c.optimizer.params.end());
  return t;
}

void expect_same_acting(int comm) {
  ScratchDir dir("policy_round_trip_" + std::to_string(comm));
  const Trained t = train_pursuit(dir.path() / "run", comm);
  const PolicyExpectations expect{t.spec.name, 1u, t.spec.observation_size, t.spec.num_actions, t.spec.num_senders, {}};
  auto loaded = Policy::load(dir.path() / "run" / "policy.pol", expect);
  ASSERT_TRUE(loaded) << loaded.error().message;
  Policy& policy = *loaded;
  EXPECT_EQ(policy.file().env_name, "poc/pursuit");
  EXPECT_EQ(policy.file().observation_version, 1u);
  EXPECT_EQ(policy.message_size(), comm);

  const A3c3Model model(env_sizes(t.spec), t.experiment.a3c3);
  A3c3Net<float> net(model, 1);
  auto env = test_registry().make(t.experiment.env_name, env_params(t.experiment));
  Rng rng(3);
  double worst_p = 0, worst_m = 0;
  int bitwise = 0, compared = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto& ts = env->reset(seed, comm);
    for (int agent = 0; agent < t.spec.num_agents; ++agent) {
      Mat<float> obs = ts.observations.row(agent).transpose();
      Mat<float> received(std::max(model.received_size(), 1), 1);
      for (int i = 0; i < received.rows(); ++i) received(i, 0) = static_cast<float>(rng.uniform(-1, 1));
      net.act(t.params, obs, received, 1);
      const std::span<const float> r(received.data(), static_cast<std::size_t>(model.received_size()));
      const PolicyStep step = policy.act({obs.data(), static_cast<std::size_t>(obs.size())}, r, ActionSelection::kGreedy);
      bool same = true;
      for (int a = 0; a < t.spec.num_actions; ++a) {
        const double d = std::abs(policy.probabilities()[static_cast<std::size_t>(a)] - net.probabilities()(a, 0));
        worst_p = std::max(worst_p, d);
        same = same && d == 0;
      }
      Eigen::Index best = 0;
      net.probabilities().col(0).maxCoeff(&best);
      EXPECT_EQ(step.action, static_cast<int>(best));
      ASSERT_EQ(step.message.size(), static_cast<std::size_t>(comm));
      for (int c = 0; c < comm; ++c) {
        worst_m = std::max(worst_m, static_cast<double>(std::abs(step.message[static_cast<std::size_t>(c)] -
                                                                 net.messages()(c, 0))));
      }
      bitwise += same ? 1 : 0;
      ++compared;
    }
  }
  EXPECT_LE(worst_p, 1e-6);
  EXPECT_LE(worst_m, 1e-6);
  std::cout << "[policy round trip, C=" << comm << "] " << compared << " agents: max |dp| " << worst_p
            << ", max |dmessage| " << worst_m << ", bit-identical probabilities " << bitwise << "/" << compared << "\n";
}

TEST(PolicyRoundTrip, ActsAsTheTrainersActorWithMessages) { expect_same_acting(4); }

TEST(PolicyRoundTrip, ActsAsTheTrainersActorWithoutMessages) { expect_same_acting(0); }

TEST(PolicyRoundTrip, SamplingFollowsTheProbabilities) {
  PolicyFile f;
  f.env_name = "test";
  f.observation_version = 1;
  f.observation_size = 1;
  f.actions = 3;
  f.actor.shape = MlpShape(1, {{3, Activation::kLinear}});
  // logits = b = log(0.2, 0.3, 0.5)
  f.actor.params = {0.0f, 0.0f, 0.0f, std::log(0.2f), std::log(0.3f), std::log(0.5f)};
  auto p = Policy::from_file(f);
  ASSERT_TRUE(p) << p.error().message;
  Rng rng(1);
  std::array<int, 3> counts{};
  const std::array<float, 1> obs{0.0f};
  for (int i = 0; i < 20000; ++i) ++counts[static_cast<std::size_t>(p->act(obs, {}, ActionSelection::kSample, &rng).action)];
  EXPECT_NEAR(counts[0] / 20000.0, 0.2, 0.015);
  EXPECT_NEAR(counts[1] / 20000.0, 0.3, 0.015);
  EXPECT_NEAR(counts[2] / 20000.0, 0.5, 0.015);
  EXPECT_EQ(p->act(obs, {}, ActionSelection::kGreedy).action, 2);
  EXPECT_THROW(p->act(obs, {}, ActionSelection::kSample), std::invalid_argument);
  EXPECT_THROW(p->act({}, {}, ActionSelection::kGreedy), std::invalid_argument);
}

TEST(PolicyRoundTrip, NormalisationIsAppliedBeforeTheActor) {
  PolicyFile f;
  f.env_name = "test";
  f.observation_size = 2;
  f.actions = 2;
  f.actor.shape = MlpShape(2, {{2, Activation::kLinear}});
  f.actor.params = {1.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f};  // logits = normalised observation
  f.observation_mean = {10.0f, 0.0f};
  f.observation_std = {2.0f, 1.0f};
  auto p = Policy::from_file(f);
  ASSERT_TRUE(p) << p.error().message;
  // raw (11, 1) normalises to (0.5, 1): action 1; without normalisation it would be action 0.
  EXPECT_EQ(p->act(std::array<float, 2>{11.0f, 1.0f}, {}, ActionSelection::kGreedy).action, 1);
  EXPECT_NEAR(p->probabilities()[1], 1.0 / (1.0 + std::exp(-0.5)), 1e-6);
}

}  // namespace
}  // namespace ssl::learning
