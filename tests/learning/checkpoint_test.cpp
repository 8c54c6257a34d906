#include "learning/io/checkpoint.hpp"

#include <gtest/gtest.h>

#include "tests/learning/training_fixtures.hpp"

namespace ssl::learning {
namespace {

namespace fs = std::filesystem;

using testing::ScratchDir;

Checkpoint sample() {
  Checkpoint c;
  c.experiment_xml = "<experiment/>";
  c.observation_layout = "poc/x obs=3";
  c.episodes = 12;
  c.env_steps = 345;
  c.worker_episodes = {7, 5};
  c.recent_returns = {1.5, -2.25};
  c.optimizer = {{1.0f, 2.0f, 3.0f}, {0.1f, 0.2f, 0.3f}, {0.01f, 0.02f, 0.03f}, 99};
  return c;
}

TEST(Checkpoint, RoundTripsEveryField) {
  ScratchDir dir("ckpt");
  const auto path = dir.path() / "a.ckpt";
  write_checkpoint(path, sample());
  const auto c = read_checkpoint(path);
  EXPECT_EQ(c.kind, CheckpointKind::kTraining);
  EXPECT_EQ(c.experiment_xml, "<experiment/>");
  EXPECT_EQ(c.observation_layout, "poc/x obs=3");
  EXPECT_EQ(c.episodes, 12);
  EXPECT_EQ(c.env_steps, 345);
  EXPECT_EQ(c.worker_episodes, (std::vector<std::int64_t>{7, 5}));
  EXPECT_EQ(c.recent_returns, (std::vector<double>{1.5, -2.25}));
  EXPECT_EQ(c.optimizer.params, sample().optimizer.params);
  EXPECT_EQ(c.optimizer.v, sample().optimizer.v);
  EXPECT_EQ(c.optimizer.step, 99);
  EXPECT_FALSE(fs::exists(dir.path() / "a.ckpt.tmp"));
}

// Policy files have their own writer (policy/policy_file.hpp).
TEST(Checkpoint, PolicyFilesAreNotWrittenAsCheckpoints) {
  ScratchDir dir("policy");
  auto c = sample();
  c.kind = CheckpointKind::kPolicy;
  EXPECT_THROW(write_checkpoint(dir.path() / "p.pol", c), CheckpointError);
  EXPECT_FALSE(fs::exists(dir.path() / "p.pol"));
}

// Malformed files: each is refused with a message saying what is wrong.
TEST(Checkpoint, RefusesDamagedFiles) {
  ScratchDir dir("damaged");
  const auto good = dir.path() / "good.ckpt";
  write_checkpoint(good, sample());
  const std::string bytes = testing::read_text(good);
  struct Case {
    const char* name;
    std::string content;
    const char* message;
  };
  std::string flipped = bytes;
  flipped[40] = static_cast<char>(flipped[40] ^ 0x20);
  std::string version = bytes;
  version[8] = 9;
  const std::vector<Case> cases = {
      {"empty", "", "not a 3dSSL checkpoint"},
      {"magic", "XDSSLA3C" + bytes.substr(8), "not a 3dSSL checkpoint"},
      {"version", version, "format version 9"},
      {"truncated", bytes.substr(0, bytes.size() - 5), "truncated"},
      {"flipped_bit", flipped, "checksum mismatch"},
  };
  for (const auto& c : cases) {
    const auto p = dir.path() / (std::string(c.name) + ".ckpt");
    std::ofstream(p, std::ios::binary) << c.content;
    try {
      read_checkpoint(p);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
    }
  }
  EXPECT_THROW(read_checkpoint(dir.path() / "missing.ckpt"), CheckpointError);
}

TEST(Checkpoint, AFailedWriteLeavesThePreviousFile) {
  ScratchDir dir("atomic");
  const auto path = dir.path() / "c.ckpt";
  write_checkpoint(path, sample());
  EXPECT_THROW(write_checkpoint(dir.path() / "no_such_dir" / "c.ckpt", sample()), CheckpointError);
  EXPECT_EQ(read_checkpoint(path).episodes, 12);
}

}  // namespace
}  // namespace ssl::learning
