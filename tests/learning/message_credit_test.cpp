#include "learning/a3c3/message_credit.hpp"

#include <gtest/gtest.h>

#include "learning/a3c3/comm_channel.hpp"

namespace ssl::learning {
namespace {

// Three agents, two slots, C = 1. At t = 1: receiver 0 hears 1 and 2, receiver 1 hears 2 and
// nobody (failed), receiver 2 hears 0 and 1. Agent 2's message of t = 0 reached two receivers.
TEST(MessageCredit, AveragesOverReceiversAndSkipsFailedSlots) {
  A3c3Config config;
  config.comm_size = 1;
  const A3c3Model model({2, 2, 2, 2}, config);
  Segment<double> seg(model, 3, 4);
  seg.size = 2;
  const int map1[6] = {1, 2, 2, -1, 0, 1};
  std::copy(map1, map1 + 6, seg.delivery_at(1).begin());
  std::vector<Mat<double>> g(3, Mat<double>::Zero(2, 4));
  g[0](0, 1) = 1.0;   // 0 <- 1
  g[0](1, 1) = 2.0;   // 0 <- 2
  g[1](0, 1) = 4.0;   // 1 <- 2
  g[1](1, 1) = 100.0; // failed slot: ignored
  g[2](0, 1) = 8.0;   // 2 <- 0
  g[2](1, 1) = 16.0;  // 2 <- 1
  std::vector<Mat<double>> credit;
  std::vector<int> counts;
  route_message_credit<double>(seg, g, false, credit, counts);
  EXPECT_DOUBLE_EQ(credit[0](0, 0), 8.0);
  EXPECT_DOUBLE_EQ(credit[1](0, 0), (1.0 + 16.0) / 2);
  EXPECT_DOUBLE_EQ(credit[2](0, 0), (2.0 + 4.0) / 2);
  EXPECT_EQ(credit[0](0, 1), 0.0);  // the last entry's message has no receiver yet
}

// Decision 1 flag: after the first segment of an episode the original reads the map one step
// late (quirk 1); the fix reads the map that produced each input.
TEST(MessageCredit, OriginalMapQuirkShiftsTheMapInLaterSegments) {
  A3c3Config config;
  config.comm_size = 1;
  const A3c3Model model({2, 2, 2, 1}, config);
  Segment<double> seg(model, 2, 4);
  seg.size = 2;
  seg.has_carry = true;
  seg.delivery_at(1)[0] = 1;  // t = 1: 0 <- 1
  seg.delivery_at(1)[1] = -1;
  seg.next_delivery = {-1, 0};  // after the last entry: 1 <- 0
  std::vector<Mat<double>> g(2, Mat<double>::Zero(1, 4));
  g[0](0, 1) = 3.0;
  g[1](0, 1) = 5.0;
  std::vector<Mat<double>> credit;
  std::vector<int> counts;
  route_message_credit<double>(seg, g, false, credit, counts);
  EXPECT_DOUBLE_EQ(credit[1](0, 0), 3.0);
  EXPECT_DOUBLE_EQ(credit[0](0, 0), 0.0);
  route_message_credit<double>(seg, g, true, credit, counts);
  EXPECT_DOUBLE_EQ(credit[1](0, 0), 0.0);
  EXPECT_DOUBLE_EQ(credit[0](0, 0), 5.0);
}

TEST(CommChannel, NoiseIsOneScalarPerSender) {
  envs::AgentMatrix sent = envs::AgentMatrix::Zero(3, 4);
  Rng rng(1);
  add_message_noise(sent, 0.5, rng);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NE(sent(i, 0), 0.0f);
    for (int c = 1; c < 4; ++c) EXPECT_EQ(sent(i, c), sent(i, 0));
  }
  EXPECT_NE(sent(0, 0), sent(1, 0));
}

TEST(CommChannel, DeliveryFailureAndJumble) {
  envs::DeliveryMap map(2, 2);
  map << 1, -1, 0, 1;
  Rng rng(2);
  auto kept = map;
  fail_deliveries(kept, 0.0, rng);
  EXPECT_EQ(kept, map);
  fail_deliveries(kept, 1.0, rng);
  EXPECT_TRUE((kept.array() == envs::kNoSender).all());

  envs::AgentMatrix recv(1, 6);  // S = 3, C = 2
  recv << 1.0f, 2.0f, 0.0f, 7.0f, 3.0f, 4.0f;
  Eigen::VectorXf scratch;
  jumble_messages(recv, 3, 2, 1.0, rng, scratch);
  // Slots 0 and 2 have a non-zero first channel and become the sum (4, 13); slot 1 stays.
  EXPECT_EQ(recv(0, 0), 4.0f);
  EXPECT_EQ(recv(0, 1), 13.0f);
  EXPECT_EQ(recv(0, 2), 0.0f);
  EXPECT_EQ(recv(0, 3), 7.0f);
  EXPECT_EQ(recv(0, 4), 4.0f);
  EXPECT_EQ(recv(0, 5), 13.0f);
}

}  // namespace
}  // namespace ssl::learning
