#include "learning/optim/shared_parameters.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <cmath>
#include <vector>

namespace ssl::learning {
namespace {

// Both sharing modes give the single-threaded Adam result, and share one step counter across
// the slices they update (a3c3.md §1.5: actor-critic and communicator steps share t).
TEST(SharedParameters, ModesAgreeWithPlainAdamAndShareTheStepCounter) {
  const AdamConfig config{0.05, 0.9, 0.999, 1e-8};
  for (auto mode : {SharingMode::kHogwild, SharingMode::kLocked}) {
    SharedParameters shared({1, 2, 3}, config, mode);
    std::vector<float> p = {1, 2, 3}, m(3, 0.0f), v(3, 0.0f);
    const std::vector<float> g01 = {0.5f, -0.25f};
    const std::vector<float> g2 = {2.0f};
    EXPECT_EQ(shared.apply(g01, {0, 2}), 1);
    EXPECT_EQ(shared.apply(g2, {2, 1}), 2);
    adam_update(config, 1, g01, {0, 2}, p, m, v);
    adam_update(config, 2, g2, {2, 1}, p, m, v);
    std::vector<float> local(3);
    shared.copy_to(local);
    EXPECT_EQ(local, p);
    const auto snap = shared.snapshot();
    EXPECT_EQ(snap.step, 2);
    EXPECT_EQ(snap.m, m);
  }
}

TEST(SharedParameters, SnapshotRestoresEverything) {
  SharedParameters a({1, 2}, {}, SharingMode::kLocked);
  const std::vector<float> g = {1.0f, 1.0f};
  a.apply(g, {0, 2});
  SharedParameters b({0, 0}, {}, SharingMode::kLocked);
  b.restore(a.snapshot());
  a.apply(g, {0, 2});
  b.apply(g, {0, 2});
  std::vector<float> pa(2), pb(2);
  a.copy_to(pa);
  b.copy_to(pb);
  EXPECT_EQ(pa, pb);
  EXPECT_THROW(b.restore(AdamSnapshot{{1}, {1}, {1}, 1}), std::invalid_argument);
}

// Concurrent lock-free updates all land on the step counter and leave finite parameters.
TEST(SharedParameters, HogwildUpdatesFromManyThreads) {
  SharedParameters shared(std::vector<float>(64, 0.0f), {}, SharingMode::kHogwild);
  std::vector<std::thread> threads;
  for (int w = 0; w < 4; ++w) {
    threads.emplace_back([&shared, w] {
      std::vector<float> g(64, w % 2 == 0 ? 1.0f : -0.5f);
      std::vector<float> local(64);
      for (int i = 0; i < 200; ++i) {
        shared.apply(g, {0, 64});
        shared.copy_to(local);
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(shared.snapshot().step, 800);
  std::vector<float> local(64);
  shared.copy_to(local);
  for (float x : local) EXPECT_TRUE(std::isfinite(x));
}

}  // namespace
}  // namespace ssl::learning
