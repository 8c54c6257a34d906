#include <gtest/gtest.h>

#include "learning/apps/eval_command.hpp"
#include "learning/apps/train_command.hpp"
#include "tests/learning/training_fixtures.hpp"

namespace ssl::learning {
namespace {

using testing::ScratchDir;

int run(int (*command)(int, char**, const envs::EnvRegistry&), std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return command(static_cast<int>(argv.size()), argv.data(), testing::test_registry());
}

TEST(Commands, TrainThenEvaluate) {
  ScratchDir dir("commands");
  const auto xml = dir.path() / "e.xml";
  std::ofstream(xml) << testing::experiment_text("poc/navigation", "", 2, 1, 4, dir.path() / "run", 2);
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run(train_command, {"ssl-train", xml.string(), "--quiet", "--set", "budget.episodes=3"}), 0);
  EXPECT_EQ(run(eval_command, {"ssl-eval", (dir.path() / "run" / "policy.pol").string(), "--episodes", "4", "--seed", "3",
                               "--heuristic", "--csv", (dir.path() / "eval.csv").string()}),
            0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("3 episodes"), std::string::npos) << out;
  EXPECT_NE(out.find("policy: mean return"), std::string::npos) << out;
  EXPECT_NE(out.find("heuristic: mean return"), std::string::npos) << out;
  const auto csv = testing::read_text(dir.path() / "eval.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
}

TEST(Commands, BaselinesAreScoredFromAnExperimentFileAlone) {
  ScratchDir dir("commands_baselines");
  const auto xml = dir.path() / "e.xml";
  std::ofstream(xml) << testing::experiment_text("poc/navigation", "", 2, 1, 4, dir.path() / "run", 2);
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run(eval_command, {"ssl-eval", xml.string(), "--episodes", "3", "--baseline", "heuristic", "--baseline",
                               "random", "--csv", (dir.path() / "eval.csv").string()}),
            0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(out.find("policy: mean return"), std::string::npos) << out;
  EXPECT_NE(out.find("heuristic: mean return"), std::string::npos) << out;
  EXPECT_NE(out.find("random: mean return"), std::string::npos) << out;
  EXPECT_NE(out.find("  steps "), std::string::npos) << out;
  const auto csv = testing::read_text(dir.path() / "eval.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "episode,seed,heuristic_return,random_return");
  EXPECT_EQ(run(eval_command, {"ssl-eval", xml.string(), "--baseline", "greedy"}), 2);
}

// --set changes the environment a policy or a baseline is scored on, and nothing else.
TEST(Commands, EvaluationCanChangeEnvironmentParameters) {
  ScratchDir dir("commands_set");
  const auto xml = dir.path() / "e.xml";
  std::ofstream(xml) << testing::experiment_text("poc/traffic", "", 2, 1, 4, dir.path() / "run", 2);
  auto heuristic_line = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"ssl-eval", xml.string(), "--episodes", "5", "--baseline", "heuristic"};
    args.insert(args.end(), extra.begin(), extra.end());
    ::testing::internal::CaptureStdout();
    EXPECT_EQ(run(eval_command, args), 0);
    const std::string out = ::testing::internal::GetCapturedStdout();
    return out.substr(out.find("heuristic: mean return"), 40);
  };
  const std::string rule = heuristic_line({});
  const std::string aware = heuristic_line({"--set", "env.param.queue_aware_heuristic=1"});
  EXPECT_NE(rule, aware);
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run(eval_command, {"ssl-eval", xml.string(), "--baseline", "random", "--set", "algorithm.gamma=0.5"}), 1);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("env.param.NAME values only"), std::string::npos) << err;
}

TEST(Commands, InvalidExperimentFailsWithAClearMessage) {
  ScratchDir dir("commands_bad");
  const auto xml = dir.path() / "bad.xml";
  std::ofstream(xml) << "<experiment name=\"x\" seed=\"1\"><env name=\"poc/traffic\"/></experiment>\n";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run(train_command, {"ssl-train", xml.string(), "--quiet"}), 1);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("ssl-train: error: "), std::string::npos) << err;
  EXPECT_NE(err.find("bad.xml:1"), std::string::npos) << err;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run(eval_command, {"ssl-eval", xml.string()}), 1);
  const std::string eval_err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(eval_err.find("not a 3dSSL checkpoint"), std::string::npos) << eval_err;
  EXPECT_EQ(run(train_command, {"ssl-train"}), 2);
}

TEST(Commands, UnknownEnvironmentIsNamed) {
  ScratchDir dir("commands_env");
  const auto xml = dir.path() / "e.xml";
  std::ofstream(xml) << testing::experiment_text("poc/nowhere", "", 2, 1, 4, dir.path() / "run", 2);
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run(train_command, {"ssl-train", xml.string(), "--quiet"}), 1);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("poc/nowhere"), std::string::npos) << err;
}

}  // namespace
}  // namespace ssl::learning
