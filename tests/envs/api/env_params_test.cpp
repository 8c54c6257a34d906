#include "envs/api/env_params.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "envs/api/env_error.hpp"

namespace ssl::envs {
namespace {

const std::vector<ParamSpec> kSpecs = {
    {"num_agents", ParamType::kInt, 4, 1, 16, "agents"},
    {"noise", ParamType::kReal, 0.25, 0.0, 1.0, "noise"},
    {"original", ParamType::kBool, 0, 0, 0, "flag"},
};

std::string error_of(const EnvParams& given) {
  try {
    ResolvedParams r("test/env", kSpecs, given);
  } catch (const EnvError& e) {
    return e.what();
  }
  return "";
}

TEST(EnvParams, DefaultsApplyWhenNothingIsGiven) {
  const ResolvedParams r("test/env", kSpecs, EnvParams{});
  EXPECT_EQ(r.get_int("num_agents"), 4);
  EXPECT_DOUBLE_EQ(r.get_real("noise"), 0.25);
  EXPECT_FALSE(r.get_bool("original"));
}

TEST(EnvParams, TypedValuesAndTextAreAccepted) {
  EnvParams p;
  p.set("num_agents", 7).set("noise", 1).set("original", true);
  const ResolvedParams r("test/env", kSpecs, p);
  EXPECT_EQ(r.get_int("num_agents"), 7);
  EXPECT_DOUBLE_EQ(r.get_real("noise"), 1.0);  // an int widens to a real
  EXPECT_TRUE(r.get_bool("original"));

  EnvParams text;
  text.set("num_agents", "9").set("noise", " 0.5 ").set("original", "1");
  const ResolvedParams rt("test/env", kSpecs, text);
  EXPECT_EQ(rt.get_int("num_agents"), 9);
  EXPECT_DOUBLE_EQ(rt.get_real("noise"), 0.5);
  EXPECT_TRUE(rt.get_bool("original"));
}

TEST(EnvParams, BadValuesAreNamed) {
  EXPECT_NE(error_of(EnvParams{}.set("agents", 3)).find("no parameter 'agents'"), std::string::npos);
  EXPECT_NE(error_of(EnvParams{}.set("agents", 3)).find("num_agents, noise, original"),
            std::string::npos);
  EXPECT_NE(error_of(EnvParams{}.set("num_agents", 2.5)).find("must be a int"), std::string::npos);
  EXPECT_NE(error_of(EnvParams{}.set("num_agents", "four")).find("'four'"), std::string::npos);
  EXPECT_NE(error_of(EnvParams{}.set("num_agents", 17)).find("outside"), std::string::npos);
  EXPECT_NE(error_of(EnvParams{}.set("num_agents", 0)).find("outside"), std::string::npos);
  EXPECT_NE(error_of(EnvParams{}.set("noise", -0.1)).find("outside"), std::string::npos);
  EXPECT_NE(error_of(EnvParams{}.set("original", 1)).find("must be a bool"), std::string::npos);
  EXPECT_NE(error_of(EnvParams{}.set("noise", "nan")).find("must be a real"), std::string::npos);
  EXPECT_EQ(error_of(EnvParams{}.set("num_agents", 16)), "");
}

TEST(EnvParams, AskingForAnUndeclaredParameterIsAProgrammingError) {
  const ResolvedParams r("test/env", kSpecs, EnvParams{});
  EXPECT_THROW(r.get_int("missing"), std::logic_error);
  EXPECT_THROW(r.get_real("num_agents"), std::logic_error);
}

}  // namespace
}  // namespace ssl::envs
