#include "learning/a3c3/trainer.hpp"

#include <gtest/gtest.h>

#include "learning/a3c3/evaluation.hpp"
#include "learning/a3c3/training_error.hpp"
#include "learning/io/checkpoint.hpp"
#include "learning/io/policy_export.hpp"
#include "tests/learning/training_fixtures.hpp"

namespace ssl::learning {
namespace {

namespace fs = std::filesystem;

using testing::experiment_text;
using testing::read_text;
using testing::ScratchDir;
using testing::test_registry;

const char* kTrafficParams = "<param name=\"num_cars\" value=\"12\"/><param name=\"intersections\" value=\"2\"/>";

Experiment traffic(const fs::path& out, int episodes, int workers = 1, std::vector<std::string> overrides = {}) {
  // The channel options on, so that the determinism covers noise, failures and jumbling too, on
  // Traffic's changing neighbour maps.
  overrides.insert(overrides.end(), {"channel.noise=0.3", "channel.delivery_failure=0.2", "channel.jumble=0.2"});
  return parse_experiment(experiment_text("poc/traffic", kTrafficParams, 3, workers, episodes, out, 0), "traffic.xml",
                          overrides);
}

TEST(Trainer, SingleWorkerRunsAreBitReproducible) {
  ScratchDir dir("determinism");
  const auto reg = test_registry();
  const auto a = train(traffic(dir.path() / "a", 12), reg, {});
  const auto b = train(traffic(dir.path() / "b", 12), reg, {});
  EXPECT_EQ(a.episodes, 12);
  EXPECT_EQ(a.env_steps, b.env_steps);
  const auto ma = read_text(dir.path() / "a" / "metrics.csv");
  EXPECT_EQ(ma, read_text(dir.path() / "b" / "metrics.csv"));
  EXPECT_EQ(std::count(ma.begin(), ma.end(), '\n'), 13);  // header + one row per episode
  EXPECT_EQ(read_policy_file(dir.path() / "a" / "policy.pol")->actor.params,
            read_policy_file(dir.path() / "b" / "policy.pol")->actor.params);
  // A different seed is a different run.
  train(traffic(dir.path() / "c", 12, 1, {"seed=8"}), reg, {});
  EXPECT_NE(ma, read_text(dir.path() / "c" / "metrics.csv"));
}

// With one worker the two ways of sharing the parameters run the same Adam kernel on the same
// alignment: the same run to the bit.
TEST(Trainer, SharingModesGiveTheSameSingleWorkerRun) {
  ScratchDir dir("sharing");
  const auto reg = test_registry();
  train(traffic(dir.path() / "h", 6, 1, {"workers.sharing=hogwild"}), reg, {});
  train(traffic(dir.path() / "l", 6, 1, {"workers.sharing=locked"}), reg, {});
  train(traffic(dir.path() / "s", 6, 1, {"workers.sharing=striped"}), reg, {});
  EXPECT_EQ(read_text(dir.path() / "h" / "metrics.csv"), read_text(dir.path() / "l" / "metrics.csv"));
  EXPECT_EQ(read_text(dir.path() / "s" / "metrics.csv"), read_text(dir.path() / "l" / "metrics.csv"));
  EXPECT_EQ(read_policy_file(dir.path() / "h" / "policy.pol")->actor.params,
            read_policy_file(dir.path() / "l" / "policy.pol")->actor.params);
}

TEST(Trainer, ResumeFromACheckpointContinuesIdentically) {
  ScratchDir dir("resume");
  const auto reg = test_registry();
  train(traffic(dir.path() / "whole", 16), reg, {});
  train(traffic(dir.path() / "split", 7), reg, {});
  TrainerOptions resume;
  resume.resume_from = dir.path() / "split" / "checkpoint.ckpt";
  const auto r = train(traffic(dir.path() / "split", 16), reg, resume);
  EXPECT_EQ(r.episodes, 16);
  EXPECT_EQ(read_text(dir.path() / "whole" / "metrics.csv"), read_text(dir.path() / "split" / "metrics.csv"));
  const auto w = read_checkpoint(dir.path() / "whole" / "checkpoint.ckpt");
  const auto s = read_checkpoint(dir.path() / "split" / "checkpoint.ckpt");
  EXPECT_EQ(w.optimizer.params, s.optimizer.params);
  EXPECT_EQ(w.optimizer.m, s.optimizer.m);
  EXPECT_EQ(w.optimizer.step, s.optimizer.step);
}

// An annealed entropy weight follows the run's env steps, which the checkpoint keeps: the resumed
// run goes on with the weight the whole one had, and the weight changes the run.
TEST(Trainer, ResumeContinuesAnAnnealedEntropyWeightIdentically) {
  ScratchDir dir("resume_anneal");
  const auto reg = test_registry();
  const std::vector<std::string> anneal{"algorithm.entropy_coef=0.5", "algorithm.entropy_coef_final=0.01",
                                        "algorithm.entropy_anneal_steps=400"};
  train(traffic(dir.path() / "whole", 16, 1, anneal), reg, {});
  train(traffic(dir.path() / "split", 7, 1, anneal), reg, {});
  TrainerOptions resume;
  resume.resume_from = dir.path() / "split" / "checkpoint.ckpt";
  train(traffic(dir.path() / "split", 16, 1, anneal), reg, resume);
  EXPECT_EQ(read_text(dir.path() / "whole" / "metrics.csv"), read_text(dir.path() / "split" / "metrics.csv"));
  train(traffic(dir.path() / "constant", 16), reg, {});
  EXPECT_NE(read_text(dir.path() / "whole" / "metrics.csv"),
            read_text(dir.path() / "constant" / "metrics.csv"));
}

TEST(Trainer, ResumeRefusesACheckpointOfOtherNetworks) {
  ScratchDir dir("resume_mismatch");
  const auto reg = test_registry();
  train(traffic(dir.path() / "a", 2), reg, {});
  TrainerOptions resume;
  resume.resume_from = dir.path() / "a" / "checkpoint.ckpt";
  EXPECT_THROW(train(traffic(dir.path() / "a", 4, 1, {"network.hidden1=17"}), reg, resume), CheckpointError);
}

// critic_inputs 1 and 2 can build critics of the same width (here (10-1)·2 actions = 3 slots ·
// 6 values): the parameter count alone would let the wrong one resume.
TEST(Trainer, ResumeRefusesACheckpointOfOtherCriticInputs) {
  ScratchDir dir("resume_critic");
  const auto reg = test_registry();
  const char* params = "<param name=\"num_cars\" value=\"10\"/><param name=\"intersections\" value=\"2\"/>";
  auto run = [&](int episodes, const char* critic) {
    return parse_experiment(experiment_text("poc/traffic", params, 6, 1, episodes, dir.path() / "a", 0), "t.xml",
                            {critic});
  };
  const auto a = run(2, "algorithm.critic_inputs=1");
  train(a, reg, {});
  const auto b = run(4, "algorithm.critic_inputs=2");
  auto sizes = [&](const Experiment& e) {
    return A3c3Model(env_sizes(reg.make(e.env_name, env_params(e))->spec()), e.a3c3).parameter_count();
  };
  ASSERT_EQ(sizes(a), sizes(b));
  TrainerOptions resume;
  resume.resume_from = dir.path() / "a" / "checkpoint.ckpt";
  try {
    train(b, reg, resume);
    ADD_FAILURE() << "resumed with other critic inputs";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("critic_inputs 1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(train(run(4, "algorithm.critic_inputs=1"), reg, resume).episodes, 4);
}

// A NaN loss stops training with a message that says where, before anything is applied, and the
// checkpoint on disk is the last one written before it.
TEST(Trainer, NanStopsTrainingAndKeepsTheLastGoodCheckpoint) {
  ScratchDir dir("nan");
  const auto reg = test_registry();
  const auto e = parse_experiment(
      experiment_text("test/nan_reward", "<param name=\"nan_episode\" value=\"5\"/>", 2, 1, 20, dir.path() / "run", 2),
      "nan.xml");
  try {
    train(e, reg, {});
    FAIL() << "training went on through NaN rewards";
  } catch (const TrainingDiverged& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("training diverged: worker 0, episode 5"), std::string::npos) << what;
    EXPECT_NE(what.find("nan"), std::string::npos) << what;
    EXPECT_NE(what.find("not updated"), std::string::npos) << what;
  }
  const auto c = read_checkpoint(dir.path() / "run" / "checkpoint.ckpt");
  // Checkpoints every 2 episodes: the last after the fourth; the fifth finished without one, and
  // the sixth (index 5) diverged.
  EXPECT_EQ(c.episodes, 4);
  for (float p : c.optimizer.params) ASSERT_TRUE(std::isfinite(p));
  EXPECT_FALSE(fs::exists(dir.path() / "run" / "policy.pol"));
}

TEST(Trainer, TwoWorkersShareTheBudgetExactly) {
  for (auto sharing : {"hogwild", "locked", "striped"}) {
    ScratchDir dir(std::string("two_workers_") + sharing);
    const auto reg = test_registry();
    const auto r = train(traffic(dir.path() / "run", 10, 2, {std::string("workers.sharing=") + sharing}), reg, {});
    EXPECT_EQ(r.episodes, 10);
    const auto c = read_checkpoint(dir.path() / "run" / "checkpoint.ckpt");
    EXPECT_EQ(c.worker_episodes.size(), 2u);
    EXPECT_EQ(c.worker_episodes[0] + c.worker_episodes[1], 10);
    EXPECT_GT(c.optimizer.step, 0);
  }
}

TEST(Trainer, EnvStepBudgetStopsAfterTheEpisodeThatReachesIt) {
  ScratchDir dir("steps");
  const auto reg = test_registry();
  auto e = parse_experiment(experiment_text("poc/hidden_reward", "", 0, 1, 0, dir.path() / "run", 0), "hr.xml",
                            {"budget.env_steps=100"});
  const auto r = train(e, reg, {});
  EXPECT_GE(r.env_steps, 100);
  EXPECT_LT(r.env_steps, 100 + 17);  // Hidden Reward episodes have at most 16 steps
}

TEST(Trainer, AblationsTrain) {
  ScratchDir dir("ablations");
  const auto reg = test_registry();
  for (const char* o : {"algorithm.comm_size=0", "algorithm.name=a3c2", "original.credit_map=true",
                        "original.carry_training=true", "original.timeout_terminal=true", "original.pooled_update=true",
                        "algorithm.critic_inputs=3"}) {
    const auto r = train(traffic(dir.path() / "run", 3, 1, {o}), reg, {});
    EXPECT_EQ(r.episodes, 3) << o;
  }
}

TEST(Evaluation, IsReproducibleAndSeedsLikeTheHeuristicRollout) {
  ScratchDir dir("eval");
  const auto reg = test_registry();
  const auto e = traffic(dir.path() / "run", 3);
  train(e, reg, {});
  const auto c = read_policy_file(dir.path() / "run" / "policy.pol");
  ASSERT_TRUE(c) << c.error().message;
  auto env = reg.make(e.env_name, env_params(e));
  const A3c3Model model(env_sizes(env->spec()), e.a3c3);
  const auto params = model_parameters(model, *c, "policy.pol");
  const auto a = evaluate_policy(model, e.a3c3, params, *env, 5, 11, false);
  const auto b = evaluate_policy(model, e.a3c3, params, *env, 5, 11, false);
  EXPECT_EQ(a.returns, b.returns);
  ASSERT_EQ(a.returns.size(), 5u);
  const auto g = evaluate_policy(model, e.a3c3, params, *env, 5, 11, true);
  EXPECT_EQ(g.returns.size(), 5u);
}

}  // namespace
}  // namespace ssl::learning
