// Policy files: round trip, and malformed files refused with a clear error, never a crash.
#include "learning/policy/policy_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "learning/io/checkpoint.hpp"
#include "learning/io/policy_export.hpp"
#include "learning/policy/binary_file.hpp"
#include "learning/policy/policy.hpp"
#include "tests/learning/training_fixtures.hpp"

namespace ssl::learning {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::ScratchDir;

PolicyFile sample() {
  PolicyFile f;
  f.env_name = "test/env";
  f.observation_version = 4;
  f.observation_size = 3;
  f.senders = 2;
  f.message_size = 1;
  f.actions = 2;
  f.actor.shape = MlpShape(5, {{4, Activation::kRelu}, {2, Activation::kLinear}});
  f.actor.params.resize(f.actor.shape.parameter_count());
  for (std::size_t i = 0; i < f.actor.params.size(); ++i) f.actor.params[i] = 0.01f * static_cast<float>(i) - 0.1f;
  f.communicator = PolicyNetwork{MlpShape(3, {{2, Activation::kRelu}, {1, Activation::kTanh}}), {}};
  f.communicator->params.assign(f.communicator->shape.parameter_count(), 0.5f);
  f.observation_mean = {0.0f, 1.0f, 2.0f};
  f.observation_std = {1.0f, 2.0f, 4.0f};
  f.experiment_xml = "<experiment/>";
  f.episodes = 9;
  f.env_steps = 99;
  return f;
}

void write_bytes(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

TEST(PolicyFile, RoundTripsEveryField) {
  ScratchDir dir("policy_file");
  const auto path = dir.path() / "p.pol";
  ASSERT_TRUE(write_policy_file(path, sample()));
  EXPECT_FALSE(fs::exists(dir.path() / "p.pol.tmp"));
  auto f = read_policy_file(path);
  ASSERT_TRUE(f) << f.error().message;
  const PolicyFile s = sample();
  EXPECT_EQ(f->env_name, s.env_name);
  EXPECT_EQ(f->observation_version, 4u);
  EXPECT_EQ(f->observation_size, 3);
  EXPECT_EQ(f->senders, 2);
  EXPECT_EQ(f->message_size, 1);
  EXPECT_EQ(f->actions, 2);
  EXPECT_EQ(f->actor.shape.layer_count(), 2u);
  EXPECT_EQ(f->actor.shape.layer(0).activation, Activation::kRelu);
  EXPECT_EQ(f->actor.params, s.actor.params);
  ASSERT_TRUE(f->communicator);
  EXPECT_EQ(f->communicator->shape.layer(1).activation, Activation::kTanh);
  EXPECT_EQ(f->communicator->params, s.communicator->params);
  EXPECT_EQ(f->observation_mean, s.observation_mean);
  EXPECT_EQ(f->observation_std, s.observation_std);
  EXPECT_EQ(f->experiment_xml, "<experiment/>");
  EXPECT_EQ(f->episodes, 9);
  EXPECT_EQ(f->env_steps, 99);
}

TEST(PolicyFile, RefusesInconsistentContentOnWrite) {
  ScratchDir dir("policy_inconsistent");
  auto f = sample();
  f.actions = 3;  // the actor has 2 outputs
  auto w = write_policy_file(dir.path() / "p.pol", f);
  ASSERT_FALSE(w);
  EXPECT_EQ(w.error().kind, PolicyErrorKind::kCorrupt);
  EXPECT_NE(w.error().message.find("2 outputs for 3 actions"), std::string::npos) << w.error().message;
  f = sample();
  f.observation_std[1] = 0.0f;
  EXPECT_FALSE(write_policy_file(dir.path() / "p.pol", f));
  f = sample();
  f.communicator.reset();
  EXPECT_FALSE(write_policy_file(dir.path() / "p.pol", f));
  EXPECT_FALSE(fs::exists(dir.path() / "p.pol"));
}

// Senders and message size are each within bounds but their product exceeds int (a fuzzer find).
TEST(PolicyFile, HugeSendersTimesMessageSizeIsRefusedNotOverflowed) {
  auto f = sample();
  f.senders = 65535;
  f.message_size = 65536;
  f.communicator->shape = MlpShape(3, {{65536, Activation::kTanh}});
  auto v = validate_policy_file(f, "huge");
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().kind, PolicyErrorKind::kCorrupt);
  EXPECT_NE(v.error().message.find("received messages 4294901760"), std::string::npos) << v.error().message;
}

// Each damage gives its own kind of error and a message that says what is wrong.
TEST(PolicyFile, RefusesDamagedFiles) {
  ScratchDir dir("policy_damaged");
  const auto good = dir.path() / "good.pol";
  ASSERT_TRUE(write_policy_file(good, sample()));
  const std::string bytes = read_text(good);
  std::string flipped = bytes;
  flipped[40] = static_cast<char>(flipped[40] ^ 0x01);
  std::string version = bytes;
  version[8] = 9;
  struct Case {
    const char* name;
    std::string content;
    PolicyErrorKind kind;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"empty", "", PolicyErrorKind::kBadMagic, "bad magic"},
      {"magic", "XDSSLA3C" + bytes.substr(8), PolicyErrorKind::kBadMagic, "bad magic"},
      {"header_only", bytes.substr(0, 12), PolicyErrorKind::kTruncated, "truncated"},
      {"truncated", bytes.substr(0, bytes.size() - 5), PolicyErrorKind::kTruncated, "truncated"},
      {"extended", bytes + "x", PolicyErrorKind::kTruncated, "present"},
      {"flipped_byte", flipped, PolicyErrorKind::kChecksum, "checksum mismatch"},
      {"version", version, PolicyErrorKind::kUnsupportedVersion, "format version 9"},
  };
  for (const auto& c : cases) {
    const auto p = dir.path() / (std::string(c.name) + ".pol");
    write_bytes(p, c.content);
    auto r = read_policy_file(p);
    ASSERT_FALSE(r) << c.name << " was accepted";
    EXPECT_EQ(r.error().kind, c.kind) << c.name << ": " << r.error().message;
    EXPECT_NE(r.error().message.find(c.message), std::string::npos) << c.name << ": " << r.error().message;
    EXPECT_EQ(r.error().message.rfind(p.string(), 0), 0u) << c.name << ": the message names the file";
  }
  auto missing = read_policy_file(dir.path() / "missing.pol");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, PolicyErrorKind::kIo);
}

// Every prefix and every single-byte change of a valid file is refused without a crash (the
// sanitizer build checks the "without" part).
TEST(PolicyFile, NoPrefixOrFlippedByteIsAccepted) {
  ScratchDir dir("policy_exhaustive");
  const auto good = dir.path() / "good.pol";
  ASSERT_TRUE(write_policy_file(good, sample()));
  const std::string bytes = read_text(good);
  const auto p = dir.path() / "bad.pol";
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    write_bytes(p, bytes.substr(0, n));
    EXPECT_FALSE(read_policy_file(p)) << "prefix of " << n << " bytes";
  }
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string b = bytes;
    b[i] = static_cast<char>(b[i] ^ 0x10);
    write_bytes(p, b);
    EXPECT_FALSE(read_policy_file(p)) << "byte " << i << " changed";
  }
}

// A payload with a valid checksum but nonsense inside (as a buggy writer would make it).
TEST(PolicyFile, RefusesAWellSealedButInconsistentPayload) {
  ScratchDir dir("policy_sealed");
  const auto p = dir.path() / "p.pol";
  ByteWriter w;
  w.put_string("x");
  w.put<std::uint32_t>(1);
  w.put<std::int32_t>(3);
  w.put<std::int32_t>(0);
  w.put<std::int32_t>(0);
  w.put<std::int32_t>(2);
  w.put<std::int32_t>(3);           // actor input 3
  w.put<std::uint32_t>(1);          // one layer
  w.put<std::int32_t>(2);           // of 2
  w.put<std::uint32_t>(0);          // linear
  w.put<std::uint64_t>(1u << 30);   // 2^30 parameters claimed
  ASSERT_TRUE(write_envelope(p, FileKind::kPolicy, w.bytes()));
  auto r = read_policy_file(p);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, PolicyErrorKind::kCorrupt);
  EXPECT_NE(r.error().message.find("at byte"), std::string::npos) << r.error().message;

  ByteWriter bad_activation;
  bad_activation.put_string("x");
  for (int v : {1, 3, 0, 0, 2, 3, 1, 2, 77}) bad_activation.put<std::int32_t>(v);
  ASSERT_TRUE(write_envelope(p, FileKind::kPolicy, bad_activation.bytes()));
  r = read_policy_file(p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("unknown activation code 77"), std::string::npos) << r.error().message;
}

// The fuzzer's seed is a valid payload (so that mutations start from a file that loads).
TEST(PolicyFile, TheFuzzSeedPayloadLoads) {
  ScratchDir dir("policy_seed");
  const std::string payload = read_text(fs::path(SSL_TEST_FIXTURES) / "policy_payloads" / "minimal.bin");
  ASSERT_FALSE(payload.empty());
  const auto path = dir.path() / "seed.pol";
  ASSERT_TRUE(write_envelope(path, FileKind::kPolicy, {payload.data(), payload.size()}));
  const std::string bytes = read_text(path);
  auto f = parse_policy_file({bytes.begin(), bytes.end()}, "seed");
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->env_name, "fuzz/env");
  EXPECT_TRUE(Policy::from_file(std::move(*f)));
}

TEST(PolicyFile, TrainingCheckpointsAreNotPolicies) {
  ScratchDir dir("policy_kind");
  Checkpoint c;
  c.optimizer = {{1.0f}, {0.0f}, {0.0f}, 1};
  write_checkpoint(dir.path() / "c.ckpt", c);
  auto r = read_policy_file(dir.path() / "c.ckpt");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, PolicyErrorKind::kWrongKind);
  ASSERT_TRUE(write_policy_file(dir.path() / "p.pol", sample()));
  EXPECT_THROW(read_checkpoint(dir.path() / "p.pol"), CheckpointError);
}

TEST(PolicyLoad, ChecksWhatTheCallerExpects) {
  ScratchDir dir("policy_expect");
  const auto path = dir.path() / "p.pol";
  ASSERT_TRUE(write_policy_file(path, sample()));
  EXPECT_TRUE(Policy::load(path, {"test/env", 4u, 3, 2, 2, 1}));
  struct Case {
    const char* name;
    PolicyExpectations expect;
    PolicyErrorKind kind;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"env", {"other/env", {}, {}, {}, {}, {}}, PolicyErrorKind::kEnvironment, "'test/env' in the file, 'other/env' here"},
      {"version", {{}, 5u, {}, {}, {}, {}}, PolicyErrorKind::kObservationVersion,
       "observation layout version is 4 in the file, 5 here"},
      {"observation", {{}, {}, 4, {}, {}, {}}, PolicyErrorKind::kSize, "observation size is 3 in the file, 4 here"},
      {"actions", {{}, {}, {}, 5, {}, {}}, PolicyErrorKind::kSize, "action count is 2 in the file, 5 here"},
      {"senders", {{}, {}, {}, {}, 10, {}}, PolicyErrorKind::kSize, "senders is 2 in the file, 10 here"},
      {"message", {{}, {}, {}, {}, {}, 0}, PolicyErrorKind::kSize, "message size is 1 in the file, at most 0 here"},
  };
  for (const auto& c : cases) {
    auto p = Policy::load(path, c.expect);
    ASSERT_FALSE(p) << c.name;
    EXPECT_EQ(p.error().kind, c.kind) << c.name;
    EXPECT_NE(p.error().message.find(c.message), std::string::npos) << c.name << ": " << p.error().message;
  }
}

// A format-2 policy file (the whole parameter vector and the experiment) is refused by the
// inference reader and rebuilt by the trainer's side with an unknown observation version, which
// a caller that asks for a version rejects.
TEST(PolicyLoad, FormatTwoFilesHaveAnUnknownLayoutVersion) {
  ScratchDir dir("policy_v2");
  const auto exp = testing::experiment_text("poc/navigation", "", 2, 1, 1, dir.path() / "run", 0);
  const Experiment e = parse_experiment(exp, "v2.xml");
  const auto reg = testing::test_registry();
  const auto spec = reg.make(e.env_name, {})->spec();
  const A3c3EnvSizes sizes{spec.observation_size, spec.central_observation_size, spec.num_actions, spec.num_senders};
  const A3c3Model model(sizes, e.a3c3);
  std::vector<float> params(model.parameter_count());
  for (std::size_t i = 0; i < params.size(); ++i) params[i] = 0.001f * static_cast<float>(i % 100);
  ByteWriter w;
  w.put_string(exp);
  w.put_string(spec.name + " agents=2 obs=" + std::to_string(sizes.observation) + " central=" +
               std::to_string(sizes.central_observation) + " actions=" + std::to_string(sizes.actions) +
               " senders=" + std::to_string(sizes.senders));
  w.put<std::int64_t>(5);
  w.put<std::int64_t>(50);
  w.put_vector(std::vector<std::int64_t>{5});
  w.put_vector(std::vector<double>{});
  w.put_vector(params);
  w.put_vector(std::vector<float>{});
  w.put_vector(std::vector<float>{});
  w.put<std::int64_t>(0);
  const auto path = dir.path() / "old.pol";
  ASSERT_TRUE(write_envelope(path, FileKind::kPolicy, w.bytes(), 2));

  auto direct = read_policy_file(path);
  ASSERT_FALSE(direct);
  EXPECT_EQ(direct.error().kind, PolicyErrorKind::kOldFormat);
  EXPECT_NE(direct.error().message.find("unknown layout"), std::string::npos) << direct.error().message;

  auto rebuilt = policy_from_any_file(path);
  ASSERT_TRUE(rebuilt) << rebuilt.error().message;
  EXPECT_EQ(rebuilt->observation_version, kUnknownObservationVersion);
  EXPECT_EQ(rebuilt->env_name, "poc/navigation");
  EXPECT_EQ(rebuilt->message_size, 2);
  EXPECT_EQ(model_parameters(model, *rebuilt, "old.pol").size(), params.size());
  EXPECT_TRUE(Policy::from_file(*rebuilt));
  auto rejected = Policy::from_file(*rebuilt, {{}, 1u, {}, {}, {}, {}});
  ASSERT_FALSE(rejected);
  EXPECT_EQ(rejected.error().kind, PolicyErrorKind::kObservationVersion);
  EXPECT_NE(rejected.error().message.find("unknown in the file"), std::string::npos) << rejected.error().message;
  EXPECT_EQ(read_checkpoint(path).kind, CheckpointKind::kPolicy);
}

}  // namespace
}  // namespace ssl::learning
