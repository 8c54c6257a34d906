#include "envs/poc/poc_registry.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "envs/api/env_error.hpp"
#include "envs/api/random_policy.hpp"

namespace ssl::envs::poc {
namespace {

const std::vector<std::string> kNames = {"poc/hidden_reward", "poc/navigation", "poc/pursuit",
                                         "poc/traffic"};

TEST(PocRegistry, HoldsTheFourEnvironmentsWithTheLaunchersDefaults) {
  const EnvRegistry registry = poc_registry();
  EXPECT_EQ(registry.names(), kNames);
  struct Expected {
    int agents, obs, central, actions, senders;
  };
  const std::vector<Expected> expected = {
      {4, 3, 12, 5, 3}, {2, 6, 8, 5, 1}, {4, 52, 16, 5, 3}, {40, 4, 7, 2, 3}};
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    const auto env = registry.make(kNames[i]);
    const EnvSpec& s = env->spec();
    EXPECT_EQ(s.name, kNames[i]);
    EXPECT_EQ(s.num_agents, expected[i].agents) << kNames[i];
    EXPECT_EQ(s.observation_size, expected[i].obs) << kNames[i];
    EXPECT_EQ(s.central_observation_size, expected[i].central) << kNames[i];
    EXPECT_EQ(s.num_actions, expected[i].actions) << kNames[i];
    EXPECT_EQ(s.num_senders, expected[i].senders) << kNames[i];
    EXPECT_EQ(s.max_episode_steps, 500);
    EXPECT_NE(registry.make_heuristic(kNames[i]), nullptr);
  }
}

TEST(PocRegistry, ParametersReachTheEnvironment) {
  const EnvRegistry registry = poc_registry();
  auto nav = registry.make("poc/navigation", EnvParams{}.set("num_agents", 3).set("grid_size", "9"));
  EXPECT_EQ(nav->spec().num_agents, 3);
  EXPECT_EQ(nav->spec().observation_size, 8);
  auto pursuit = registry.make("poc/pursuit", EnvParams{}.set("window", 3).set("max_episode_steps", 100));
  EXPECT_EQ(pursuit->spec().observation_size, 3 * 3 * 2 + 2);
  EXPECT_EQ(pursuit->spec().max_episode_steps, 100);
  auto traffic = registry.make("poc/traffic", EnvParams{}.set("num_cars", 10).set("original_central_state", true));
  EXPECT_EQ(traffic->spec().num_agents, 10);
}

TEST(PocRegistry, UnknownNamesAndBadParametersAreErrors) {
  const EnvRegistry registry = poc_registry();
  EXPECT_THROW(registry.make("poc/blind_group_up"), EnvError);
  EXPECT_THROW(registry.make("poc/pursuit", EnvParams{}.set("num_agents", 4)), EnvError);
  EXPECT_THROW(registry.make("poc/hidden_reward", EnvParams{}.set("num_agents", 0)), EnvError);
  EXPECT_THROW(registry.make("poc/traffic", EnvParams{}.set("num_cars", 1.5)), EnvError);
  EXPECT_THROW(registry.make("poc/traffic", EnvParams{}.set("original_central_state", "maybe")), EnvError);
  // Ranges pass but the combination does not: an even window, a window wider than the map.
  try {
    registry.make("poc/pursuit", EnvParams{}.set("window", 4));
    FAIL() << "no error";
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("poc/pursuit"), std::string::npos);
  }
  EXPECT_THROW(registry.make("poc/pursuit", EnvParams{}.set("window", 15).set("grid_size", 7)), EnvError);
  EXPECT_THROW(registry.make("poc/navigation", EnvParams{}.set("grid_size", 2).set("num_agents", 2)), EnvError);
}

// Plays `steps` seeded random steps and returns everything the env handed back, flattened.
std::vector<float> trace(MultiAgentEnv& env, std::uint64_t seed, int steps) {
  RandomPolicy policy(env.spec().num_actions);
  policy.reset(seed);
  std::vector<int> actions(static_cast<std::size_t>(env.spec().num_agents));
  std::vector<float> out;
  const TimeStep* ts = &env.reset(seed);
  for (int t = 0; t < steps; ++t) {
    out.insert(out.end(), ts->observations.data(), ts->observations.data() + ts->observations.size());
    out.insert(out.end(), ts->central_observations.data(),
               ts->central_observations.data() + ts->central_observations.size());
    for (Eigen::Index i = 0; i < ts->delivery.size(); ++i) out.push_back(static_cast<float>(ts->delivery.data()[i]));
    out.push_back(ts->team_reward);
    if (ts->done()) ts = &env.reset(seed + 1000 + static_cast<std::uint64_t>(t));
    policy.act(*ts, actions);
    ts = &env.step(actions);
  }
  return out;
}

TEST(PocRegistry, EpisodesAreBitReproducibleFromTheSeed) {
  const EnvRegistry registry = poc_registry();
  for (const auto& name : kNames) {
    auto a = registry.make(name);
    auto b = registry.make(name);
    EXPECT_EQ(trace(*a, 42, 120), trace(*b, 42, 120)) << name;
    auto c = registry.make(name);
    EXPECT_NE(trace(*c, 43, 120), trace(*b, 42, 120)) << name;
  }
}

TEST(PocRegistry, ClonesContinueIdenticallyAndIndependently) {
  const EnvRegistry registry = poc_registry();
  for (const auto& name : kNames) {
    auto env = registry.make(name);
    std::vector<int> actions(static_cast<std::size_t>(env->spec().num_agents), 1);
    env->reset(7);
    env->step(actions);
    auto copy = env->clone();
    for (int t = 0; t < 5 && !env->last().done(); ++t) {
      const TimeStep& a = env->step(actions);
      const TimeStep& b = copy->step(actions);
      EXPECT_EQ(a.observations, b.observations) << name;
      EXPECT_EQ(a.rewards, b.rewards) << name;
      EXPECT_EQ(a.terminated, b.terminated) << name;
    }
    auto many = registry.make_many(name, 3);
    many[0]->reset(1);
    EXPECT_FALSE(many[1]->episode_running());
  }
}

}  // namespace
}  // namespace ssl::envs::poc
