#include "agent/comm/team_message.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "agent/comm/bit_packer.hpp"
#include "server_bridge/effector/action.hpp"

namespace ssl::agent {
namespace {

TEST(BitPacker, RoundTripAndAlphabet) {
  BitWriter w;
  w.write(5, 3);
  w.write(1234567, 21);
  w.write(1, 1);
  const std::string t = w.text();
  EXPECT_EQ(t.size(), 5u);  // 25 bits in 6-bit characters
  auto r = BitReader::from_text(t);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->read(3), 5u);
  EXPECT_EQ(r->read(21), 1234567u);
  EXPECT_EQ(r->read(1), 1u);
  EXPECT_FALSE(r->read(6));
  EXPECT_FALSE(BitReader::from_text("ab(c"));
  EXPECT_FALSE(BitReader::from_text("a b"));
  EXPECT_EQ(quantise(-1, -1, 1, 6), 0u);
  EXPECT_EQ(quantise(1, -1, 1, 6), 63u);
  EXPECT_EQ(quantise(7, -1, 1, 6), 63u);
  EXPECT_NEAR(dequantise(quantise(0.3, -1, 1, 8), -1, 1, 8), 0.3, 1.0 / 255);
}

TEST(TeamMessage, RoundTripWithinQuantisation) {
  const CommLayout layout{8, 6};
  TeamMessage m;
  m.unum = 7;
  m.time_s = 123.44;
  m.pose = {{-4.37, 6.21}, 2.5};
  m.fallen = true;
  m.ball = Eigen::Vector2d(11.9, -9.3);
  m.comm = {-1, -0.5, 0, 0.25, 0.5, 0.99, 1, -0.75};
  const auto text = encode_team_message(m, layout);
  ASSERT_TRUE(text);
  EXPECT_LE(text->size(), 20u);
  EXPECT_FALSE(server_bridge::say_error(*text)) << *text;  // the server would accept it
  const auto d = decode_team_message(*text, layout, 123.50);  // heard a cycle or three later
  ASSERT_TRUE(d);
  EXPECT_EQ(d->unum, 7);
  EXPECT_NEAR(d->time_s, 123.44, 0.021);
  EXPECT_NEAR(d->pose.position.x(), -4.37, 32.0 / 1023);
  EXPECT_NEAR(d->pose.position.y(), 6.21, 22.0 / 1023);
  EXPECT_NEAR(wrap_angle(d->pose.heading_rad - 2.5), 0, std::numbers::pi / 64 + 1e-9);
  EXPECT_TRUE(d->fallen);
  ASSERT_TRUE(d->ball);
  EXPECT_NEAR(d->ball->x(), 11.9, 0.02);
  EXPECT_NEAR(d->ball->y(), -9.3, 0.02);
  ASSERT_EQ(d->comm.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(d->comm[i], m.comm[i], 1.0 / 63 + 1e-6) << i;
}

TEST(TeamMessage, TimeStampSurvivesTheWrap) {
  TeamMessage m;
  m.unum = 1;
  m.time_s = 10.20;  // stored modulo 10.24 s
  const auto text = encode_team_message(m, {});
  ASSERT_TRUE(text);
  const auto d = decode_team_message(*text, {}, 10.30);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->time_s, 10.20, 1e-9);
  EXPECT_FALSE(d->ball);
}

TEST(TeamMessage, RefusesWhatItCannotCarryOrRead) {
  TeamMessage m;
  m.unum = 12;
  EXPECT_FALSE(encode_team_message(m, {}));
  m.unum = 3;
  EXPECT_FALSE(encode_team_message(m, {max_comm_bits() + 1, 1}));
  EXPECT_TRUE(encode_team_message(m, {max_comm_bits(), 1}));
  auto text = *encode_team_message(m, {4, 6});
  EXPECT_FALSE(decode_team_message(text, {5, 6}, 0));  // another layout
  text[3] = text[3] == 'A' ? 'B' : 'A';
  EXPECT_FALSE(decode_team_message(text, {4, 6}, 0));  // the check character catches it
  EXPECT_FALSE(decode_team_message("hello_from_A1", {}, 0));
  EXPECT_FALSE(decode_team_message("", {}, 0));
}

}  // namespace
}  // namespace ssl::agent

#include "agent/world/say_message.hpp"

namespace ssl::agent {
namespace {

TEST(SayMessage, FromTheWorldStateAndTakingTurns) {
  WorldState w;
  EXPECT_FALSE(say_text(w, {}));  // no unum yet
  w.game.unum = 4;
  w.game.game_time_s = 20;
  w.game.server_time_s = 30.0 + 0.02 * 6;
  w.self.pose = {{-1, 2}, 0.3};
  w.ball.known = true;
  w.ball.position = {3, 3};
  w.ball.last_seen_s = 19.5;
  const std::vector<float> comm{0.5f, -0.5f};
  const auto text = say_text(w, {2, 8}, comm);
  ASSERT_TRUE(text);
  const auto m = decode_team_message(*text, {2, 8}, 20.02);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->unum, 4);
  ASSERT_TRUE(m->ball);
  EXPECT_NEAR(m->comm[1], -0.5, 0.01);
  w.ball.last_seen_s = 18.0;  // too old to repeat
  EXPECT_FALSE(team_message_from(w).ball);
  // 30.12 s is cycle 1506 = 22 * 68 + 10: player 6's turn, not 4's.
  EXPECT_FALSE(is_my_turn_to_say(w));
  w.game.unum = 6;
  EXPECT_TRUE(is_my_turn_to_say(w));
}

}  // namespace
}  // namespace ssl::agent
