#include "agent/decision/received_messages.hpp"

#include <gtest/gtest.h>

namespace ssl::agent {
namespace {

TEST(ReceivedMessages, OneSlotPerTeammateInUnumOrderZerosWhenMissingOrStale) {
  WorldState w;
  w.game.unum = 2;
  w.game.game_time_s = 10.0;
  w.teammate_comm[0] = {{0.5f, -0.5f}, 9.5};   // unum 1: fresh
  w.teammate_comm[1] = {{0.9f, 0.9f}, 9.9};    // self: never an input
  w.teammate_comm[2] = {{0.25f, 0.75f}, 7.0};  // unum 3: older than 2 s
  w.teammate_comm[3] = {{1.0f}, 9.9};          // unum 4: wrong size
  EXPECT_EQ(received_messages(w, 3, 2), (std::vector<float>{0.5f, -0.5f, 0.0f, 0.0f}));
  EXPECT_EQ(received_messages(w, 3, 2, 5.0), (std::vector<float>{0.5f, -0.5f, 0.25f, 0.75f}));
  EXPECT_EQ(received_messages(w, 5, 2, 5.0),
            (std::vector<float>{0.5f, -0.5f, 0.25f, 0.75f, 0.0f, 0.0f, 0.0f, 0.0f}));
  EXPECT_TRUE(received_messages(w, 3, 0).empty());
}

}  // namespace
}  // namespace ssl::agent
