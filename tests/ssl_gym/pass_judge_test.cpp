#include "ssl_gym/match/pass_judge.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ssl::gym {
namespace {

using V = Eigen::Vector2d;

// A track of ground-truth samples 40 ms apart (the monitor's rate): per sample the ball and
// the three players.
struct Track {
  std::vector<V> ball;
  std::vector<std::vector<V>> players;
  void add(const V& b, std::vector<V> p) {
    ball.push_back(b);
    players.push_back(std::move(p));
  }
  // Totals over the track.
  std::pair<int, int> judge(PassJudge& j) const {
    int passes = 0, handovers = 0;
    for (std::size_t k = 0; k < ball.size(); ++k) {
      const PassEvent e = j.observe({0.04 * static_cast<double>(k), ball[k], players[k]});
      passes += e.completed ? 1 : 0;
      handovers += e.handed_over ? 1 : 0;
    }
    return {passes, handovers};
  }
};

// Player 0 at the ball, players 1 and 2 further away; the ball is kicked at 2 m/s toward
// player 1 at (4, 0), slowing down,, and stops next to it.
Track kicked_pass() {
  Track t;
  const V p0(-0.2, 0), p1(4.0, 0), p2(0, 6);
  for (int k = 0; k < 10; ++k) t.add(V(0, 0), {p0, p1, p2});
  V b(0, 0);
  double v = 2.0;
  while (v > 0.01) {
    b.x() += v * 0.04;
    v -= 0.04 * 0.6;
    t.add(b, {p0, p1, p2});
  }
  for (int k = 0; k < 10; ++k) t.add(b, {p0, p1, p2});
  return t;
}

TEST(PassJudge, AKickedBallReceivedByATeammateIsOnePass) {
  const Track t = kicked_pass();
  ASSERT_GT(t.ball.back().x(), 3.2);
  PassJudge j;
  const auto [passes, handovers] = t.judge(j);
  EXPECT_EQ(passes, 1);
  EXPECT_EQ(handovers, 1);
  EXPECT_EQ(j.holder(), 1);
  EXPECT_EQ(j.passes(), 1);
}

TEST(PassJudge, ThePassIsCountedOnceWhileTheReceiverStaysAtTheBall) {
  Track t = kicked_pass();
  const V b = t.ball.back();
  for (int k = 0; k < 100; ++k) t.add(b, t.players.back());
  PassJudge j;
  EXPECT_EQ(t.judge(j).first, 1);
}

// The exploit: the holder walks away from a still ball and a teammate walks up to it.
TEST(PassJudge, WalkingAwayAndTowardAStillBallIsNoPass) {
  Track t;
  const V ball(0, 0);
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0;
    t.add(ball, {V(-0.3 - 3.0 * s, 0), V(4.0 - 3.5 * s, 0), V(0, 6)});
  }
  PassJudge j;
  const auto [passes, handovers] = t.judge(j);
  EXPECT_EQ(passes, 0);
  EXPECT_EQ(handovers, 1) << "possession still changes hands";
  EXPECT_EQ(j.holder(), 1);
}

// The holder pushes the ball along at walking pace for 3 m, walks off, and a teammate takes it:
// the ball travelled, but nobody kicked it.
TEST(PassJudge, ABallDribbledAtWalkingPaceIsNoPass) {
  Track t;
  for (int k = 0; k <= 200; ++k) {
    const double x = 3.0 * k / 200.0;  // 0.375 m/s at most
    t.add(V(x, 0), {V(x - 0.2, 0), V(8, 0), V(0, 6)});
  }
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0;
    t.add(V(3, 0), {V(2.8 - 3.0 * s, 0), V(8 - 4.6 * s, 0), V(0, 6)});
  }
  PassJudge j;
  EXPECT_EQ(t.judge(j).first, 0);
}

// A kick that travels less than 2 m from where the holder got the ball is no pass either.
TEST(PassJudge, AShortKickIsNoPass) {
  Track t;
  const V p0(-0.2, 0), p2(0, 6);
  V b(0, 0);
  for (int k = 0; k < 5; ++k) t.add(b, {p0, V(6, 0), p2});
  double v = 1.5;
  while (v > 0.01) {
    b.x() += v * 0.04;
    v -= 0.04 * 1.0;
    t.add(b, {p0, V(6, 0), p2});
  }
  ASSERT_LT(b.x(), 2.0);
  // The holder walks off, the teammate walks up.
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0;
    t.add(b, {V(-0.2 - 2.5 * s, 0), V(6 - (6 - b.x() - 0.5) * s, 0), p2});
  }
  PassJudge j;
  const auto [passes, handovers] = t.judge(j);
  EXPECT_EQ(passes, 0);
  EXPECT_EQ(handovers, 1);
}

// Fast ball motion that starts far from the holder (it bounced off someone else) is not its kick.
TEST(PassJudge, ABallMovingFastAwayFromTheHolderIsNotItsKick) {
  Track t;
  const V p1(5.5, 0), p2(0, 6);
  for (int k = 0; k < 5; ++k) t.add(V(-2.5, 0), {V(-3, 0), p1, p2});  // player 0 gets it (0.5 m)
  for (int k = 0; k <= 10; ++k) t.add(V(-2.5, 0), {V(-3 - 0.1 * k, 0), p1, p2});  // and steps back 1 m
  V b(-2.5, 0);
  while (b.x() < 5.0) {
    b.x() += 0.2;  // 5 m/s, from 1.5 m away from the holder
    t.add(b, {V(-4, 0), p1, p2});
  }
  PassJudge j;
  const auto [passes, handovers] = t.judge(j);
  EXPECT_EQ(passes, 0);
  EXPECT_EQ(handovers, 1);
}

// Two passes in a row: 0 to 1, then 1 back to 0.
TEST(PassJudge, PassesBackAndForthCountEach) {
  Track t = kicked_pass();
  const V p0(-0.2, 0), p1(4.0, 0), p2(0, 6);
  V b = t.ball.back();
  double v = -2.0;
  while (v < -0.01) {
    b.x() += v * 0.04;
    v += 0.04 * 0.6;
    t.add(b, {p0, p1, p2});
  }
  for (int k = 0; k < 10; ++k) t.add(b, {p0, p1, p2});
  PassJudge j;
  EXPECT_EQ(t.judge(j).first, 2);
  EXPECT_EQ(j.holder(), 0);
}

}  // namespace
}  // namespace ssl::gym
