// The critic's extra inputs (a3c3.md §1.1, the original's option `critic`): layout by hand, and
// what the acting code feeds the critic while acting and at a bootstrap.
#include "learning/a3c3/critic_input.hpp"

#include <gtest/gtest.h>

#include "learning/a3c3/team_actor.hpp"

namespace ssl::learning {
namespace {

A3c3Config config(bool actions, bool messages, bool observation = false) {
  A3c3Config c;
  c.comm_size = 2;
  c.comm_hidden = 4;
  c.hidden1 = 5;
  c.hidden2 = 4;
  c.critic_actions = actions;
  c.critic_messages = messages;
  c.critic_observation = observation;
  return c;
}

TEST(CriticInput, ColumnsAreCentralThenOtherAgentsActionsThenOwnMessages) {
  // 3 agents, central 2, actions 3, S = 2 senders of C = 2 values.
  const A3c3Model model({1, 2, 3, 2, 3}, config(true, true));
  ASSERT_EQ(model.critic_input_size(), 2 + 2 * 3 + 2 * 2);
  envs::AgentMatrix central(3, 2);
  central << 10, 11, 20, 21, 30, 31;
  envs::AgentMatrix received(3, 4);
  received << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12;
  Mat<float> one_hot;
  one_hot_actions(std::vector<int>{2, 0, 1}, 3, one_hot);
  const envs::AgentMatrix observations = envs::AgentMatrix::Constant(3, 1, -7);  // not read: option off
  Mat<float> out;
  fill_critic_inputs(model, central, observations, one_hot, received, out);
  ASSERT_EQ(out.rows(), 12);
  ASSERT_EQ(out.cols(), 3);
  Eigen::VectorXf agent1(12);
  // central of agent 1 | agent 0 chose 2 | agent 2 chose 1 | agent 1's received messages
  agent1 << 20, 21, 0, 0, 1, 0, 1, 0, 5, 6, 7, 8;
  EXPECT_EQ(out.col(1), agent1);
  Eigen::VectorXf agent0(12);
  agent0 << 10, 11, 1, 0, 0, 0, 1, 0, 1, 2, 3, 4;
  EXPECT_EQ(out.col(0), agent0);
}

// Every agent of Hidden Reward gets the same central observation; its own observation, last,
// tells the critic whose return it predicts.
TEST(CriticInput, OwnObservationComesLastAndDiffersPerAgent) {
  // 3 agents, observation 2, central 2, actions 3, S = 2 senders of C = 2 values.
  const A3c3Model model({2, 2, 3, 2, 3}, config(false, true, true));
  ASSERT_EQ(model.critic_observation_inputs(), 2);
  ASSERT_EQ(model.critic_input_size(), 2 + 2 * 2 + 2);
  EXPECT_TRUE(model.critic_has_extra_inputs());
  envs::AgentMatrix central(3, 2);
  central << 10, 11, 10, 11, 10, 11;  // the same for everyone
  envs::AgentMatrix observations(3, 2);
  observations << 1, 2, 3, 4, 5, 6;
  envs::AgentMatrix received(3, 4);
  received << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12;
  Mat<float> out;
  fill_critic_inputs(model, central, observations, Mat<float>(), received, out);
  ASSERT_EQ(out.rows(), 8);
  Eigen::VectorXf agent2(8);
  agent2 << 10, 11, 9, 10, 11, 12, 5, 6;  // central | received | own observation
  EXPECT_EQ(out.col(2), agent2);
  EXPECT_NE(out.col(0), out.col(1));

  // Without messages the observation follows the central part directly, and the acting code
  // feeds each agent's own row.
  const A3c3Model own_only({2, 2, 3, 2, 3}, config(false, false, true));
  ASSERT_EQ(own_only.critic_input_size(), 4);
  std::vector<float> params(own_only.parameter_count());
  Rng init(3);
  own_only.initialize<float>(init, params);
  TeamActor actor(own_only, 3, {});
  envs::TimeStep ts;
  ts.observations = observations;
  ts.central_observations = central;
  actor.begin_episode();
  Rng rng(4);
  actor.act(params, ts, rng, false, true);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(actor.critic_inputs().col(i).tail(2).isApprox(observations.row(i).transpose())) << i;
  }
  // A bootstrap (values_of) builds the same input.
  const Eigen::VectorXf acting = actor.net().value_output().leftCols(3).transpose();
  actor.values_of(params, ts);
  EXPECT_TRUE(actor.net().value_output().leftCols(3).transpose().isApprox(acting));
  EXPECT_NE(acting(0), acting(1));

  auto local = config(false, false, true);
  local.critic = CriticKind::kLocal;
  EXPECT_THROW(A3c3Model({2, 2, 3, 2, 3}, local), std::invalid_argument);
}

TEST(CriticInput, OptionsOffLeaveTheCentralObservationAlone) {
  const A3c3Model plain({1, 2, 3, 2, 3}, config(false, false));
  EXPECT_EQ(plain.critic_input_size(), 2);
  EXPECT_FALSE(plain.critic_has_extra_inputs());
  const A3c3Model messages({1, 2, 3, 2, 3}, config(false, true));
  EXPECT_EQ(messages.critic_input_size(), 2 + 4);
  // The critic's trunk is built on the wider input.
  EXPECT_EQ(messages.critic_trunk().input_size(), 6);
  EXPECT_GT(messages.parameter_count(), plain.parameter_count());
}

TEST(CriticInput, ImpossibleCombinationsAreRefused) {
  auto local = config(true, false);
  local.critic = CriticKind::kLocal;
  EXPECT_THROW(A3c3Model({1, 2, 3, 2, 3}, local), std::invalid_argument);
  EXPECT_THROW(A3c3Model({1, 2, 3, 2, 0}, config(true, false)), std::invalid_argument);  // team size unknown
}

// While acting the critic sees the actions just drawn; a critic that sees actions bootstraps
// through act() (the next actions drawn first), so values_of() refuses it.
TEST(CriticInput, ActingFeedsTheDrawnActionsToTheCritic) {
  const A3c3Model model({2, 3, 3, 2, 3}, config(true, true));
  std::vector<float> params(model.parameter_count());
  Rng init(5);
  model.initialize<float>(init, params);
  TeamActor actor(model, 3, {});
  envs::TimeStep ts;
  ts.observations = envs::AgentMatrix::Random(3, 2);
  ts.central_observations = envs::AgentMatrix::Random(3, 3);
  actor.begin_episode();
  Rng rng(9);
  actor.act(params, ts, rng, false, true);
  const Mat<float>& in = actor.critic_inputs();
  ASSERT_EQ(in.rows(), model.critic_input_size());
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(in.col(i).head(3).isApprox(ts.central_observations.row(i).transpose()));
    int block = 0;
    for (int j = 0; j < 3; ++j) {
      if (j == i) continue;
      const auto a = in.col(i).segment(3 + 3 * block, 3);
      EXPECT_FLOAT_EQ(a.sum(), 1.0f);
      EXPECT_FLOAT_EQ(a(actor.actions()[static_cast<std::size_t>(j)]), 1.0f) << i << " sees " << j;
      ++block;
    }
    EXPECT_TRUE(in.col(i).tail(4).isZero());  // nothing received at t = 0
  }
  EXPECT_TRUE(std::isfinite(actor.net().value_output()(0, 0)));
  EXPECT_THROW(actor.values_of(params, ts), std::logic_error);

  const A3c3Model messages_only({2, 3, 3, 2, 3}, config(false, true));
  TeamActor m(messages_only, 3, {});
  m.begin_episode();
  EXPECT_NO_THROW(m.values_of(std::vector<float>(messages_only.parameter_count(), 0.1f), ts));
}

}  // namespace
}  // namespace ssl::learning
