#include "envs/api/message_routing.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ssl::envs {
namespace {

TEST(MessageRouting, AllToAllSkipsTheReceiverItself) {
  const DeliveryMap map = all_to_all_delivery(4);
  ASSERT_EQ(map.rows(), 4);
  ASSERT_EQ(map.cols(), 3);
  DeliveryMap expected(4, 3);
  expected << 1, 2, 3, 0, 2, 3, 0, 1, 3, 0, 1, 2;
  EXPECT_EQ(map, expected);
  EXPECT_EQ(all_to_all_delivery(1).cols(), 0);
}

TEST(MessageRouting, SlotsCopyTheSenderAndMissingSendersGiveZeros) {
  DeliveryMap map(3, 2);
  map << 1, kNoSender, 2, 0, kNoSender, kNoSender;
  AgentMatrix sent(3, 2);
  sent << 1, 2, 3, 4, 5, 6;
  AgentMatrix received(3, 4);
  received.setConstant(9);  // stale content must be overwritten
  route_messages(map, sent, received);
  AgentMatrix expected(3, 4);
  expected << 3, 4, 0, 0, 5, 6, 1, 2, 0, 0, 0, 0;
  EXPECT_EQ(received, expected);
}

TEST(MessageRouting, ZeroSizedMessagesAndBadSenders) {
  DeliveryMap map(2, 1);
  map << 1, 0;
  AgentMatrix none(2, 0);
  AgentMatrix received;
  route_messages(map, none, received);
  EXPECT_EQ(received.rows(), 2);
  EXPECT_EQ(received.cols(), 0);
  map << 5, 0;
  AgentMatrix sent(2, 1);
  sent << 1, 2;
  EXPECT_THROW(route_messages(map, sent, received), std::out_of_range);
}

}  // namespace
}  // namespace ssl::envs
