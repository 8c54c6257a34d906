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
  for (auto mode : {SharingMode::kHogwild, SharingMode::kLocked, SharingMode::kStriped}) {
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

// Striped locks split an update at stripe boundaries (1024 floats): ranges across them, and
// ones starting off a boundary, give the locked mode's bits.
TEST(SharedParameters, StripedUpdatesAcrossStripesMatchTheLockedOnes) {
  const AdamConfig config{0.01, 0.9, 0.999, 1e-8};
  std::vector<float> initial(3000);
  for (std::size_t i = 0; i < initial.size(); ++i) initial[i] = 0.001f * static_cast<float>(i);
  SharedParameters locked(initial, config, SharingMode::kLocked);
  SharedParameters striped(initial, config, SharingMode::kStriped);
  for (const ParamRange r : {ParamRange{0, 3000}, ParamRange{1000, 1500}, ParamRange{17, 1030}, ParamRange{2047, 2}}) {
    std::vector<float> g(r.size);
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = std::sin(0.1f * static_cast<float>(i + r.offset));
    EXPECT_EQ(locked.apply(g, r), striped.apply(g, r));
  }
  std::vector<float> a(3000), b(3000);
  locked.copy_to(a);
  striped.copy_to(b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(locked.snapshot().v, striped.snapshot().v);
}

// Concurrent lock-free or striped updates all land on the step counter and leave finite
// parameters; striped ones are whole per stripe, so with equal gradients every element of a
// stripe has seen the same number of steps.
TEST(SharedParameters, StripedUpdatesFromManyThreads) {
  SharedParameters shared(std::vector<float>(2500, 0.0f), {}, SharingMode::kStriped);
  std::vector<std::thread> threads;
  for (int w = 0; w < 4; ++w) {
    threads.emplace_back([&shared] {
      std::vector<float> g(2500, 1.0f);
      std::vector<float> local(2500);
      for (int i = 0; i < 200; ++i) {
        shared.apply(g, {0, 2500});
        shared.copy_to(local);
      }
    });
  }
  for (auto& t : threads) t.join();
  const auto snap = shared.snapshot();
  EXPECT_EQ(snap.step, 800);
  for (float x : snap.params) EXPECT_TRUE(std::isfinite(x));
  // Equal gradients: every element got 800 updates with the same g, so m is equal everywhere.
  for (float m : snap.m) EXPECT_EQ(m, snap.m[0]);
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
