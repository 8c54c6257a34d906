#include "agent/ball/ball_filter.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "trace_csv.hpp"

namespace ssl::agent {
namespace {

struct Sample {
  double t, x, y;
};

// Ground-truth ball positions of a roll trace, every vision cycle from the kick on.
std::vector<Sample> roll(const std::string& file) {
  testing::TraceCsv trace(file);
  std::vector<Sample> out;
  for (std::size_t r = 0; r < trace.rows(); ++r) {
    if (trace.text(r, "phase") != "ball_log" || !trace.get(r, "ballpos_x")) continue;
    out.push_back({*trace.get(r, "game_time"), *trace.get(r, "ballpos_x"), *trace.get(r, "ballpos_y")});
  }
  return out;
}

TEST(BallRollModel, RestPositionOfAnExponentialDecay) {
  const BallRollModel m;
  const Eigen::Vector2d p(1, 2), v(2, 0);
  EXPECT_NEAR((m.rest_position(p, v) - Eigen::Vector2d(1 + 2 / m.decay_rate_per_s, 2)).norm(), 0, 1e-12);
  // Stepping the motion in small pieces arrives where one long step does.
  Eigen::Vector2d q = p, w = v;
  for (int i = 0; i < 100; ++i) {
    q += m.travel_factor(0.02) * w;
    w *= m.velocity_factor(0.02);
  }
  EXPECT_NEAR((q - m.position_after(p, v, 2.0)).norm(), 0, 1e-9);
  EXPECT_GT(m.time_to_rest_s(v), 4.0);
  EXPECT_EQ(m.time_to_rest_s(Eigen::Vector2d(0.01, 0)), 0);
}

// The filter, fed the real rolls (every 60 ms, printed to 0.01 m), predicts where they stop.
TEST(BallFilter, PredictsTheRealRestPositionWithinTenPercent) {
  for (const char* file : {"ball_roll.percepts.csv", "ball_roll_fast.percepts.csv"}) {
    const auto samples = roll(file);
    ASSERT_GT(samples.size(), 60u) << file;
    const double final_x = samples.back().x;
    BallFilter f;
    double prev_t = samples.front().t;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      f.predict(samples[i].t - prev_t);
      prev_t = samples[i].t;
      f.observe({samples[i].x, samples[i].y}, 0.02, samples[i].t);
      // From 0.3 s after the kick on, when the ball rolls (slipping is over).
      if (samples[i].t - samples.front().t < 0.3) continue;
      const double predicted = f.rest_position().x();
      if (i == 6 || i == 20 || i == 40) {
        std::printf("%s t=%.2f s: predicted rest x %.3f, final %.2f (%.1f%%)\n", file, samples[i].t - samples.front().t,
                    predicted, final_x, 100 * (predicted - final_x) / final_x);
      }
      EXPECT_NEAR(predicted, final_x, 0.1 * final_x) << file << " t=" << samples[i].t;
    }
  }
}

TEST(BallFilter, ConvergesOnNoisySightingsOfARollingBall) {
  const BallRollModel model;
  BallFilter f;
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0, 0.08);
  Eigen::Vector2d p(-3, 1), v(1.5, -0.8);
  const Eigen::Vector2d rest = model.rest_position(p, v);
  for (int cycle = 0; cycle < 120; ++cycle) {
    p = model.position_after(p, v, 0.02);
    v *= model.velocity_factor(0.02);
    f.predict(0.02);
    if (cycle % 3 == 0) f.observe(p + Eigen::Vector2d(noise(rng), noise(rng)), 0.08, cycle * 0.02);
  }
  EXPECT_LT((f.estimate().position - p).norm(), 0.06);
  EXPECT_LT((f.estimate().velocity - v).norm(), 0.15);
  EXPECT_LT((f.rest_position() - rest).norm(), 0.15);
}

TEST(BallFilter, AKickRestartsTheEstimate) {
  BallFilter f;
  for (int i = 0; i < 20; ++i) {
    f.predict(0.06);
    f.observe({0, 0}, 0.05, i * 0.06);
  }
  EXPECT_LT(f.estimate().velocity.norm(), 0.05);
  // The ball is suddenly 1 m away and keeps going: after two out-of-gate sightings the filter
  // starts over at the sighting instead of dragging the old estimate.
  f.predict(0.06);
  f.observe({1.0, 0}, 0.05, 1.26);
  EXPECT_LT(f.estimate().position.x(), 0.5);
  f.predict(0.06);
  f.observe({1.2, 0}, 0.05, 1.32);
  EXPECT_NEAR(f.estimate().position.x(), 1.2, 1e-9);
}

}  // namespace
}  // namespace ssl::agent
