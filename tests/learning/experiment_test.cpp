#include "learning/experiment/experiment.hpp"

#include <gtest/gtest.h>

#include "core/config/config_error.hpp"
#include "tests/learning/training_fixtures.hpp"

namespace ssl::learning {
namespace {

namespace fs = std::filesystem;

using testing::experiment_text;

std::string valid() { return experiment_text("poc/traffic", "<param name=\"num_cars\" value=\"12\"/>", 3, 2, 50, "out", 10); }

TEST(Experiment, ReadsEveryValueWithSchemaDefaults) {
  const auto e = parse_experiment(valid(), "valid.xml");
  EXPECT_EQ(e.name, "test");
  EXPECT_EQ(e.seed, 7u);
  EXPECT_EQ(e.env_name, "poc/traffic");
  ASSERT_EQ(e.env_params.size(), 1u);
  EXPECT_EQ(e.env_params[0].second, "12");
  EXPECT_EQ(e.a3c3.comm_size, 3);
  EXPECT_EQ(e.a3c3.n_step, 5);
  EXPECT_DOUBLE_EQ(e.a3c3.entropy_coef, 0.01);  // schema defaults = a3c3.md §4
  EXPECT_DOUBLE_EQ(e.a3c3.clip_norm, 40.0);
  EXPECT_DOUBLE_EQ(e.a3c3.adam.beta2, 0.999);
  EXPECT_FALSE(e.a3c3.original_credit_map);
  EXPECT_EQ(e.workers, 2);
  EXPECT_EQ(e.budget_episodes, 50);
  EXPECT_EQ(e.checkpoint_every, 10);
}

TEST(Experiment, OverridesAreAppliedAndValidated) {
  const auto e = parse_experiment(valid(), "valid.xml",
                                  {"algorithm.gamma=0.01", "env.param.num_cars=20", "env.param.intersections=3",
                                   "original.pooled_update=true", "algorithm.name=a3c2"});
  EXPECT_DOUBLE_EQ(e.a3c3.gamma, 0.01);
  EXPECT_TRUE(e.a3c3.pooled_update);
  EXPECT_EQ(e.a3c3.critic, CriticKind::kLocal);
  ASSERT_EQ(e.env_params.size(), 2u);
  EXPECT_EQ(e.env_params[0].second, "20");
  EXPECT_EQ(e.env_params[1].first, "intersections");
}

// The entropy weight is constant unless annealed: then it goes linearly from entropy_coef to
// entropy_coef_final over the first entropy_anneal_steps env steps, and stays there.
TEST(Experiment, TheEntropyWeightIsAnnealedLinearlyWhenAsked) {
  const auto constant = parse_experiment(valid(), "valid.xml");
  EXPECT_EQ(constant.a3c3.entropy_anneal_steps, 0);
  EXPECT_DOUBLE_EQ(entropy_coef_at(constant.a3c3, 0), 0.01);
  EXPECT_DOUBLE_EQ(entropy_coef_at(constant.a3c3, 1000000000), 0.01);
  const auto e = parse_experiment(valid(), "valid.xml",
                                  {"algorithm.entropy_coef=0.3", "algorithm.entropy_coef_final=0.01",
                                   "algorithm.entropy_anneal_steps=1000"});
  EXPECT_DOUBLE_EQ(entropy_coef_at(e.a3c3, 0), 0.3);
  EXPECT_NEAR(entropy_coef_at(e.a3c3, 500), 0.155, 1e-15);
  EXPECT_NEAR(entropy_coef_at(e.a3c3, 1000), 0.01, 1e-15);
  EXPECT_NEAR(entropy_coef_at(e.a3c3, 5000), 0.01, 1e-15);
  const auto again = parse_experiment(experiment_to_xml(e), "resolved.xml");
  EXPECT_DOUBLE_EQ(again.a3c3.entropy_coef_final, 0.01);
  EXPECT_EQ(again.a3c3.entropy_anneal_steps, 1000);
  EXPECT_THROW(parse_experiment(valid(), "valid.xml", {"algorithm.entropy_anneal_steps=-1"}),
               core::ConfigError);
  EXPECT_THROW(parse_experiment(valid(), "valid.xml", {"algorithm.entropy_coef_final=-0.1"}),
               core::ConfigError);
}

TEST(Experiment, CriticInputsSelectActionsAndMessages) {
  EXPECT_FALSE(parse_experiment(valid(), "valid.xml").a3c3.critic_actions);  // default 0 (a3c3.md §1.1)
  for (int k = 0; k < 8; ++k) {
    const auto e = parse_experiment(valid(), "valid.xml", {"algorithm.critic_inputs=" + std::to_string(k)});
    EXPECT_EQ(e.a3c3.critic_actions, (k & 1) != 0) << k;
    EXPECT_EQ(e.a3c3.critic_messages, (k & 2) != 0) << k;
    EXPECT_EQ(e.a3c3.critic_observation, (k & 4) != 0) << k;
    EXPECT_EQ(critic_inputs_code(e.a3c3), k);
    const auto again = parse_experiment(experiment_to_xml(e), "resolved.xml");
    EXPECT_EQ(again.a3c3.critic_actions, e.a3c3.critic_actions) << k;
    EXPECT_EQ(again.a3c3.critic_messages, e.a3c3.critic_messages) << k;
    EXPECT_EQ(again.a3c3.critic_observation, e.a3c3.critic_observation) << k;
  }
}

TEST(Experiment, ResolvedXmlParsesBackToTheSameExperiment) {
  const auto e = parse_experiment(valid(), "valid.xml", {"channel.noise=0.5", "algorithm.learning_rate=3.3e-5"});
  const auto again = parse_experiment(experiment_to_xml(e), "resolved.xml");
  EXPECT_EQ(experiment_to_xml(again), experiment_to_xml(e));
  EXPECT_DOUBLE_EQ(again.a3c3.comm_noise, 0.5);
  EXPECT_DOUBLE_EQ(again.a3c3.adam.learning_rate, 3.3e-5);
}

// Malformed experiments: each gives a ConfigError naming the source, the line and the problem.
TEST(Experiment, InvalidFilesGiveClearErrors) {
  struct Case {
    const char* name;
    std::string text;
    std::vector<std::string> overrides;
    const char* message;
  };
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::vector<Case> cases = {
      {"not_xml", "<experiment", {}, "bad.xml:"},
      {"missing_gamma", replace(valid(), "gamma=\"0.9\" ", ""), {}, "gamma"},
      {"gamma_range", replace(valid(), "gamma=\"0.9\"", "gamma=\"1.5\""), {}, "gamma"},
      {"unknown_element", replace(valid(), "<channel/>", "<channel/><extra/>"), {}, "extra"},
      {"bad_activation", replace(valid(), "hidden2=\"8\"", "hidden2=\"8\" activation=\"swish\""), {}, "activation"},
      {"no_budget", replace(valid(), "episodes=\"50\"", "episodes=\"0\""), {}, "budget needs env_steps or episodes"},
      {"unknown_override", valid(), {"algorithm.gama=0.5"}, "unknown key 'algorithm.gama'"},
      {"override_range", valid(), {"workers.count=0"}, "count"},
      {"override_syntax", valid(), {"gamma"}, "expected key=value"},
      {"critic_inputs_range", valid(), {"algorithm.critic_inputs=8"}, "critic_inputs"},
      {"critic_inputs_negative", valid(), {"algorithm.critic_inputs=-1"}, "critic_inputs"},
      {"critic_observation_local", valid(), {"algorithm.critic_inputs=4", "algorithm.name=a3c2"}, "local critic has none"},
      {"critic_inputs_local", valid(), {"algorithm.critic_inputs=1", "algorithm.name=a3c2"}, "local critic has none"},
      {"critic_messages_without_comm", valid(), {"algorithm.critic_inputs=2", "algorithm.comm_size=0"},
       "comm_size is 0"},
  };
  for (const auto& c : cases) {
    try {
      parse_experiment(c.text, "bad.xml", c.overrides);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const core::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad.xml"), std::string::npos) << c.name << ": " << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << c.name << ": " << what;
    }
  }
}

TEST(Experiment, ShippedExperimentsAreValid) {
  for (const char* f : {"poc_hidden_reward.xml", "poc_navigation.xml", "poc_pursuit.xml", "poc_traffic.xml"}) {
    const auto e = load_experiment(fs::path(SSL_SOURCE_DIR) / "experiments" / f);
    EXPECT_EQ(e.env_name.rfind("poc/", 0), 0u) << f;
    const auto reg = testing::test_registry();
    EXPECT_NO_THROW(reg.make(e.env_name, [&] {
      envs::EnvParams p;
      for (const auto& [k, v] : e.env_params) p.set(k, envs::ParamValue{v});
      return p;
    }())) << f;
  }
}

}  // namespace
}  // namespace ssl::learning
