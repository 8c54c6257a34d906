#include "learning/a3c3/a3c3_net.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "learning/a3c3/message_credit.hpp"
#include "tests/learning/gradient_check.hpp"

namespace ssl::learning {
namespace {

using testing::expect_gradients_near;
using testing::numeric_gradient;

A3c3Config small_config(int comm, CriticKind critic) {
  A3c3Config c;
  c.comm_size = comm;
  c.comm_hidden = 5;
  c.hidden1 = 7;
  c.hidden2 = 6;
  c.critic = critic;
  c.gamma = 0.9;
  return c;
}

// A segment of random data for `agents` agents and `size` entries; the values stored at acting
// time are arbitrary (they are constants of the loss, a3c3.md §1.3).
Segment<double> random_segment(const A3c3Model& model, int agents, int size, std::uint64_t seed) {
  Segment<double> seg(model, agents, 8);
  Rng rng(seed);
  auto fill = [&rng](Mat<double>& m, double lo, double hi) {
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = rng.uniform(lo, hi);
  };
  fill(seg.observations, -1, 1);
  fill(seg.central, -1, 1);
  fill(seg.received, -1, 1);
  fill(seg.sent, -1, 1);
  for (auto& a : seg.actions) a = static_cast<int>(rng.bits() % static_cast<std::uint64_t>(model.env().actions));
  for (auto& r : seg.rewards) r = rng.uniform(-1, 2);
  for (auto& v : seg.values) v = rng.uniform(-1, 1);
  for (auto& b : seg.bootstrap) b = rng.uniform(-1, 1);
  seg.size = size;
  return seg;
}

std::vector<double> initial(const A3c3Model& model, std::uint64_t seed) {
  std::vector<double> p(model.parameter_count());
  Rng rng(seed);
  model.initialize<double>(rng, p);
  // The 0.01-norm policy head makes the policy almost flat; larger weights test more of it.
  for (std::size_t i = model.policy_head_offset(); i < model.critic_trunk_offset(); ++i) p[i] *= 60.0;
  return p;
}

struct LossCase {
  const char* name;
  CriticKind critic;
  bool carry;
  bool original_carry;
  bool pooled;
  bool critic_extras = false;  // the critic also sees the others' actions and the messages
};

class A3c3LossGradient : public ::testing::TestWithParam<LossCase> {};

// The whole actor-critic loss 0.5·value_loss + policy_loss - 0.01·entropy (a3c3.md §1.3) of one
// agent's segment, differentiated by hand, against finite differences in every parameter.
TEST_P(A3c3LossGradient, MatchesFiniteDifferences) {
  const LossCase& lc = GetParam();
  A3c3Config config = small_config(3, lc.critic);
  config.original_carry_training = lc.original_carry;
  config.critic_actions = config.critic_messages = lc.critic_extras;
  const A3c3Model model({4, 5, 3, 2, 3}, config);
  if (lc.critic_extras) {
    EXPECT_EQ(model.critic_input_size(), 5 + 2 * 3 + 2 * 3);
  }
  auto seg = random_segment(model, 3, 6, 17);
  seg.has_carry = lc.carry;
  auto params = initial(model, 23);
  A3c3Net<double> net(model, 8);
  constexpr int kAgent = 1;
  auto loss = [&] {
    std::vector<double> scratch(model.parameter_count(), 0.0);
    return net.actor_critic_gradient(params, seg, kAgent, config, lc.pooled, scratch, nullptr).loss;
  };
  std::vector<double> grad(model.parameter_count(), 0.0);
  const auto stats = net.actor_critic_gradient(params, seg, kAgent, config, lc.pooled, grad, nullptr);
  EXPECT_EQ(stats.batch, lc.carry && !lc.original_carry ? 5 : 6);
  EXPECT_GT(stats.entropy, 0.0);
  expect_gradients_near(grad, numeric_gradient(loss, params), 1e-6, lc.name);
  // The actor-critic step never touches the communicator (a3c3.md §1.4).
  for (std::size_t i = model.communicator_offset(); i < model.parameter_count(); ++i) EXPECT_EQ(grad[i], 0.0);
}

INSTANTIATE_TEST_SUITE_P(Variants, A3c3LossGradient,
                         ::testing::Values(LossCase{"central", CriticKind::kCentral, false, false, false},
                                           LossCase{"local_a3c2", CriticKind::kLocal, false, false, false},
                                           LossCase{"carry_fixed", CriticKind::kCentral, true, false, false},
                                           LossCase{"carry_original", CriticKind::kCentral, true, true, false},
                                           LossCase{"pooled_mean", CriticKind::kCentral, false, false, true},
                                           LossCase{"critic_inputs", CriticKind::kCentral, true, false, false, true}),
                         [](const auto& p) { return std::string(p.param.name); });

// Agent 0's value loss over a 3-entry segment against the one from the returns `R`, worked out
// by hand from the segment's rewards and bootstrap.
template <class MakeReturns>
void expect_value_loss_from(const A3c3Model& model, const A3c3Config& config, const Segment<double>& seg,
                            MakeReturns make_returns) {
  auto params = initial(model, 1);
  A3c3Net<double> net(model, 8);
  std::vector<double> grad(model.parameter_count(), 0.0);
  const auto stats = net.actor_critic_gradient(params, seg, 0, config, false, grad, nullptr);
  Mat<double> central = seg.central.middleCols(seg.column(0, 0), 3);
  net.values(params, central, 3);
  const std::array<double, 3> R =
      make_returns(config.gamma, seg.rewards[0], seg.rewards[1], seg.rewards[2], seg.bootstrap[0]);
  double expected = 0;
  for (int t = 0; t < 3; ++t) {
    const double e = R[static_cast<std::size_t>(t)] - net.value_output()(0, t);
    expected += 0.5 * e * e;
  }
  EXPECT_NEAR(stats.value_loss, expected, 1e-12);
}

// The returns are the plain discounted sums of a3c3.md §1.3: check the value loss by hand.
TEST(A3c3Loss, ValueLossUsesDiscountedReturnsWithBootstrap) {
  const A3c3Config config = small_config(0, CriticKind::kCentral);
  const A3c3Model model({4, 5, 3, 2}, config);
  expect_value_loss_from(model, config, random_segment(model, 2, 3, 5),
                         [](double g, double r0, double r1, double r2, double boot) {
                           return std::array<double, 3>{r0 + g * r1 + g * g * r2 + g * g * g * boot,
                                                        r1 + g * r2 + g * g * boot, r2 + g * boot};
                         });
}

// A step of length d (TimeStep::duration) discounts what follows it by γ^d: three steps of
// 0.5, 2 and 1 units give the returns worked out by hand.
TEST(A3c3Loss, StepsOfOtherLengthsDiscountByGammaToTheirDuration) {
  const A3c3Config config = small_config(0, CriticKind::kCentral);
  const A3c3Model model({4, 5, 3, 2}, config);
  auto seg = random_segment(model, 2, 3, 5);
  seg.durations[0] = 0.5;
  seg.durations[1] = 2.0;
  expect_value_loss_from(model, config, seg, [](double g, double r0, double r1, double r2, double boot) {
    const double R2 = r2 + g * boot;
    const double R1 = r1 + g * g * R2;
    return std::array<double, 3>{r0 + std::sqrt(g) * R1, R1, R2};
  });
  // The entry carried over to the next segment keeps its length.
  seg.durations[2] = 4.0;
  seg.carry_last();
  EXPECT_EQ(seg.durations[0], 4.0);
}

// An entry where the agent was not deciding (TimeStep::active = 0) trains nothing, and its
// reward reaches the agent's last decision discounted (Decision 24): the gradient equals that
// of the shorter segment whose bootstrap folds the inactive entry in.
TEST(A3c3Loss, InactiveEntriesOnlyCarryTheirRewardBack) {
  const A3c3Config config = small_config(0, CriticKind::kCentral);
  const A3c3Model model({4, 5, 3, 2}, config);
  auto params = initial(model, 3);
  A3c3Net<double> net(model, 8);
  auto masked = random_segment(model, 2, 3, 9);
  masked.active[masked.index(0, 1)] = 0;
  masked.active[masked.index(0, 2)] = 0;
  auto shorter = masked;
  shorter.size = 1;
  const double g = config.gamma;
  shorter.bootstrap[0] = masked.rewards[masked.index(0, 1)] +
                         g * (masked.rewards[masked.index(0, 2)] + g * masked.bootstrap[0]);
  std::vector<double> grad_masked(model.parameter_count(), 0.0), grad_shorter(model.parameter_count(), 0.0);
  const auto a = net.actor_critic_gradient(params, masked, 0, config, false, grad_masked, nullptr);
  const auto b = net.actor_critic_gradient(params, shorter, 0, config, false, grad_shorter, nullptr);
  EXPECT_NEAR(a.loss, b.loss, 1e-12);
  for (std::size_t i = 0; i < grad_masked.size(); ++i) EXPECT_NEAR(grad_masked[i], grad_shorter[i], 1e-12) << i;
}

// ∂(policy loss)/∂(received messages) — the quantity routed to the senders — against finite
// differences of the policy loss alone (Decision 5: not the value or entropy terms).
TEST(A3c3Loss, MessageGradientIsThePolicyLossGradientOfTheInput) {
  for (auto critic : {CriticKind::kCentral, CriticKind::kLocal}) {
    const A3c3Config config = small_config(3, critic);
    const A3c3Model model({4, 5, 3, 2}, config);
    auto seg = random_segment(model, 3, 6, 29);
    auto params = initial(model, 31);
    A3c3Net<double> net(model, 8);
    constexpr int kAgent = 2;
    Mat<double> mgrad = Mat<double>::Zero(model.received_size(), seg.capacity);
    std::vector<double> grad(model.parameter_count(), 0.0);
    net.actor_critic_gradient(params, seg, kAgent, config, false, grad, &mgrad);
    auto policy_loss = [&] {
      std::vector<double> scratch(model.parameter_count(), 0.0);
      return net.actor_critic_gradient(params, seg, kAgent, config, false, scratch, nullptr).policy_loss;
    };
    const int c0 = seg.column(kAgent, 0);
    Mat<double> block = seg.received.middleCols(c0, 6);
    std::vector<double> numeric;
    for (Eigen::Index i = 0; i < block.size(); ++i) {
      const Eigen::Index r = i % block.rows(), col = i / block.rows();
      double& x = seg.received(r, c0 + col);
      std::span<double> one(&x, 1);
      numeric.push_back(numeric_gradient(policy_loss, one)[0]);
    }
    Mat<double> analytic = mgrad.leftCols(6);
    expect_gradients_near(std::span<const double>(analytic.data(), analytic.size()), numeric, 1e-6,
                          critic == CriticKind::kCentral ? "central" : "local");
  }
}

// The full message path of a3c3.md §1.4, sender communicator <- receiver policy loss. Two agents
// talk all-to-all (S = 1), so every message has exactly one receiver and the routed credit is the
// exact chain rule: with sent = comm(o) (no noise), the regression gradient of the senders'
// communicator is 2/(B·C) times d/dθ_comm of Σ_j policy_loss_j, where receiver j's input at t is
// the sender's comm(o_{t-1}).
TEST(A3c3Loss, CommunicatorGradientCarriesTheReceiversPolicyLoss) {
  const A3c3Config config = small_config(2, CriticKind::kCentral);
  const A3c3Model model({4, 5, 3, 1}, config);
  constexpr int kAgents = 2, kSize = 7;
  auto seg = random_segment(model, kAgents, kSize, 41);
  auto params = initial(model, 43);
  A3c3Net<double> net(model, 8);
  for (int t = 0; t < kSize; ++t) {
    for (int j = 0; j < kAgents; ++j) seg.delivery_at(t)[static_cast<std::size_t>(j)] = t == 0 ? -1 : 1 - j;
  }
  // Makes sent and received consistent with the communicator under the current parameters.
  auto rebuild_messages = [&] {
    for (int i = 0; i < kAgents; ++i) {
      Mat<double> obs = seg.observations.middleCols(seg.column(i, 0), kSize);
      Mat<double> none = Mat<double>::Zero(model.received_size(), kSize);
      net.act(params, obs, none, kSize);
      seg.sent.middleCols(seg.column(i, 0), kSize) = net.messages().leftCols(kSize);
    }
    for (int j = 0; j < kAgents; ++j) {
      seg.received.col(seg.column(j, 0)).setZero();
      for (int t = 1; t < kSize; ++t) seg.received.col(seg.column(j, t)) = seg.sent.col(seg.column(1 - j, t - 1));
    }
  };
  auto total_policy_loss = [&] {
    rebuild_messages();
    double l = 0;
    for (int j = 0; j < kAgents; ++j) {
      std::vector<double> scratch(model.parameter_count(), 0.0);
      l += net.actor_critic_gradient(params, seg, j, config, false, scratch, nullptr).policy_loss;
    }
    return l;
  };
  rebuild_messages();
  std::vector<Mat<double>> mgrads(kAgents, Mat<double>::Zero(model.received_size(), seg.capacity));
  for (int j = 0; j < kAgents; ++j) {
    std::vector<double> scratch(model.parameter_count(), 0.0);
    net.actor_critic_gradient(params, seg, j, config, false, scratch, &mgrads[static_cast<std::size_t>(j)]);
  }
  std::vector<Mat<double>> credit;
  std::vector<int> counts;
  route_message_credit<double>(seg, mgrads, false, credit, counts);
  std::vector<double> grad(model.parameter_count(), 0.0);
  for (int s = 0; s < kAgents; ++s) net.communicator_gradient(params, seg, s, credit[static_cast<std::size_t>(s)], grad);

  const auto range = model.communicator_range();
  const double to_chain_rule = (kSize - 1) * model.comm_size() / 2.0;
  std::vector<double> analytic;
  for (std::size_t i = 0; i < range.size; ++i) analytic.push_back(grad[range.offset + i] * to_chain_rule);
  const auto numeric = numeric_gradient(total_policy_loss, std::span<double>(params).subspan(range.offset, range.size));
  expect_gradients_near(analytic, numeric, 1e-6, "communicator");
  // Only the communicator gets the regression gradient.
  for (std::size_t i = 0; i < range.offset; ++i) EXPECT_EQ(grad[i], 0.0);
}

TEST(A3c3Net, NoCommunicationAblationHasNoCommunicator) {
  const A3c3Model model({6, 8, 5, 1}, small_config(0, CriticKind::kCentral));
  EXPECT_FALSE(model.communicates());
  EXPECT_EQ(model.actor_input_size(), 6);
  EXPECT_EQ(model.communicator_range().size, 0u);
  const A3c3Model local({6, 8, 5, 1}, small_config(0, CriticKind::kLocal));
  EXPECT_LT(local.parameter_count(), model.parameter_count());  // no critic trunk
}

TEST(A3c3Net, ActingGivesDistributionsMessagesInRangeAndValues) {
  const A3c3Config config = small_config(3, CriticKind::kCentral);
  const A3c3Model model({4, 5, 3, 2}, config);
  auto params = initial(model, 3);
  A3c3Net<double> net(model, 8);
  Mat<double> obs = Mat<double>::Random(4, 5) * 5.0;
  Mat<double> recv = Mat<double>::Random(6, 5);
  Mat<double> central = Mat<double>::Random(5, 5);
  net.act(params, obs, recv, 5);
  net.values(params, central, 5);
  for (int b = 0; b < 5; ++b) {
    EXPECT_NEAR(net.probabilities().col(b).sum(), 1.0, 1e-12);
    EXPECT_LE(net.messages().col(b).cwiseAbs().maxCoeff(), 1.0);
    EXPECT_TRUE(std::isfinite(net.value_output()(0, b)));
  }
}

}  // namespace
}  // namespace ssl::learning
