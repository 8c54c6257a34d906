#include "behaviors/team/trained_decision_clock.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <utility>

namespace ssl::behaviors {
namespace {

std::string experiment(const std::string& params) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<experiment name="soccer_passing" seed="1">
  <env name="soccer/passing">
    <param name="seed" value="1"/>
)" + params +
         R"(  </env>
  <algorithm name="a3c3" gamma="0.9" learning_rate="0.001"/>
  <workers count="2" sharing="striped"/>
</experiment>
)";
}

// The clock read from an experiment whose env sets these parameters (name, value).
core::Expected<DecisionClock, std::string> clock_of(
    std::initializer_list<std::pair<const char*, const char*>> params) {
  std::string lines;
  for (const auto& [name, value] : params) {
    lines += std::string("    <param name=\"") + name + "\" value=\"" + value + "\"/>\n";
  }
  return decision_clock_of_experiment(experiment(lines), "run/experiment.xml");
}

TEST(TrainedDecisionClock, ReadsTheDecisionLengthsOfTheExperimentsEnv) {
  const auto c = clock_of({{"min_decision_cycles", "5"}, {"max_decision_cycles", "250"}});
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->min_cycles, 5);
  EXPECT_EQ(c->max_cycles, 250);
}

TEST(TrainedDecisionClock, ALengthTheExperimentDoesNotSetIsTheEnvironmentsDefault) {
  const auto c = clock_of({{"max_decision_cycles", "300"}});
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->min_cycles, DecisionClock{}.min_cycles);
  EXPECT_EQ(c->max_cycles, 300);
  const auto none = clock_of({});
  ASSERT_TRUE(none) << none.error();
  EXPECT_EQ(none->min_cycles, DecisionClock{}.min_cycles);
  EXPECT_EQ(none->max_cycles, DecisionClock{}.max_cycles);
}

TEST(TrainedDecisionClock, AShorterLongestDecisionIsRaisedToTheShortestAsTheScenariosDo) {
  const auto c = clock_of({{"min_decision_cycles", "40"}, {"max_decision_cycles", "20"}});
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->min_cycles, 40);
  EXPECT_EQ(c->max_cycles, 40);
}

TEST(TrainedDecisionClock, WhatDoesNotParseOrFitIsNamedWithItsSource) {
  const auto broken = decision_clock_of_experiment("<experiment><env>", "run/experiment.xml");
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().find("run/experiment.xml"), std::string::npos) << broken.error();
  const auto not_a_number = clock_of({{"max_decision_cycles", "long"}});
  ASSERT_FALSE(not_a_number);
  EXPECT_NE(not_a_number.error().find("value"), std::string::npos) << not_a_number.error();
  const auto zero = clock_of({{"min_decision_cycles", "0"}});
  ASSERT_FALSE(zero);
  EXPECT_NE(zero.error().find("at least 1"), std::string::npos) << zero.error();
  EXPECT_FALSE(decision_clock_of_experiment("<formation/>", "f.xml"));
}

TEST(TrainedDecisionClock, APolicyFileWithoutAnExperimentGetsTheDefaults) {
  learning::PolicyFile file;
  const auto c = trained_decision_clock(file, "p.pol");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->max_cycles, DecisionClock{}.max_cycles);
  file.experiment_xml = experiment(R"(    <param name="max_decision_cycles" value="100"/>
)");
  const auto old = trained_decision_clock(file, "p.pol");
  ASSERT_TRUE(old) << old.error();
  EXPECT_EQ(old->max_cycles, 100);
}

}  // namespace
}  // namespace ssl::behaviors
