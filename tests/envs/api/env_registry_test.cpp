#include "envs/api/env_registry.hpp"

#include <gtest/gtest.h>

#include <string>

#include "envs/api/env_error.hpp"
#include "envs/api/random_policy.hpp"
#include "tests/envs/api/toy_env.hpp"

namespace ssl::envs {
namespace {

EnvRegistry toy_registry() {
  EnvRegistry registry;
  registry.add(EnvEntry{
      "test/toy",
      "two counters",
      {{"max_episode_steps", ParamType::kInt, 0, 0, 100, "cap"}},
      [](const ResolvedParams& p) {
        return std::make_unique<testing::ToyEnv>(p.get_int("max_episode_steps"));
      },
      [](const ResolvedParams&) { return std::make_unique<RandomPolicy>(2); }});
  registry.add(EnvEntry{"test/bare", "no heuristic", {},
                        [](const ResolvedParams&) { return std::make_unique<testing::ToyEnv>(); },
                        {}});
  return registry;
}

TEST(EnvRegistry, MakesByNameWithParameters) {
  const EnvRegistry registry = toy_registry();
  EXPECT_TRUE(registry.contains("test/toy"));
  EXPECT_FALSE(registry.contains("test/none"));
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"test/bare", "test/toy"}));
  auto env = registry.make("test/toy", EnvParams{}.set("max_episode_steps", 5));
  EXPECT_EQ(env->spec().max_episode_steps, 5);
  EXPECT_EQ(registry.make("test/toy")->spec().max_episode_steps, 0);
  EXPECT_NE(registry.make_heuristic("test/toy"), nullptr);
}

TEST(EnvRegistry, MakeManyGivesIndependentInstances) {
  const EnvRegistry registry = toy_registry();
  auto envs = registry.make_many("test/toy", 3);
  ASSERT_EQ(envs.size(), 3U);
  EXPECT_NE(envs[0].get(), envs[1].get());
  envs[0]->reset(1);
  EXPECT_TRUE(envs[0]->episode_running());
  EXPECT_FALSE(envs[1]->episode_running());
}

TEST(EnvRegistry, ErrorsNameWhatWasWrong) {
  const EnvRegistry registry = toy_registry();
  try {
    registry.make("test/nope");
    FAIL() << "no error";
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown environment 'test/nope'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("test/bare, test/toy"), std::string::npos);
  }
  EXPECT_THROW(registry.make("test/toy", EnvParams{}.set("speed", 1)), EnvError);
  EXPECT_THROW(registry.make("test/toy", EnvParams{}.set("max_episode_steps", 101)), EnvError);
  EXPECT_THROW(registry.make_heuristic("test/bare"), EnvError);
  EXPECT_THROW(registry.make_many("test/toy", -1), EnvError);
}

TEST(EnvRegistry, RefusesDuplicatesAndIncompleteEntries) {
  EnvRegistry registry = toy_registry();
  EXPECT_THROW(registry.add(EnvEntry{"test/toy", "", {},
                                     [](const ResolvedParams&) {
                                       return std::make_unique<testing::ToyEnv>();
                                     },
                                     {}}),
               EnvError);
  EXPECT_THROW(registry.add(EnvEntry{"test/empty", "", {}, {}, {}}), EnvError);
  EXPECT_THROW(registry.add(EnvEntry{"", "", {}, {}, {}}), EnvError);
}

}  // namespace
}  // namespace ssl::envs
