// The training loop does not allocate once its buffers exist (issue #3: "batched forward/backward
// on preallocated buffers"): a counting global operator new watches a whole training episode —
// acting, env steps, message delivery, segment updates, Adam — after a first warm-up episode.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "envs/poc/poc_registry.hpp"
#include "learning/a3c3/worker.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// Not inlinable, so that the compiler does not pair a `new` it sees with the free() below.
[[gnu::noinline]] void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new(std::size_t n, std::align_val_t a) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace ssl::learning {
namespace {

void expect_episode_without_allocation(const char* env_name, int comm, CriticKind critic, SharingMode sharing) {
  const auto registry = envs::poc::poc_registry();
  auto env = registry.make(env_name);
  A3c3Config config;
  config.comm_size = comm;
  config.critic = critic;
  config.comm_noise = 0.1;
  config.delivery_failure = 0.1;
  config.jumble = 0.1;
  const auto& spec = env->spec();
  const A3c3Model model({spec.observation_size, spec.central_observation_size, spec.num_actions, spec.num_senders}, config);
  std::vector<float> init(model.parameter_count());
  Rng rng(1);
  model.initialize<float>(rng, init);
  SharedParameters global(init, config.adam, sharing);
  A3c3Worker worker(model, config, std::move(env), global, 0, 5);
  worker.run_episode(0);
  const long before = g_allocations.load();
  const auto summary = worker.run_episode(1);
  const long after = g_allocations.load();
  EXPECT_GT(summary.updates, 0) << env_name;
  EXPECT_EQ(after - before, 0) << env_name << ": allocations during a training episode of " << summary.steps << " steps";
}

// Traffic is left out: its own step allocates (std::stable_sort's buffer, one per step), which
// is the environment's and not the learner's.
TEST(TrainingLoop, AnEpisodeDoesNotAllocate) {
  expect_episode_without_allocation("poc/navigation", 10, CriticKind::kCentral, SharingMode::kLocked);
  expect_episode_without_allocation("poc/traffic", 5, CriticKind::kCentral, SharingMode::kStriped);
  expect_episode_without_allocation("poc/hidden_reward", 0, CriticKind::kLocal, SharingMode::kHogwild);
  expect_episode_without_allocation("poc/pursuit", 10, CriticKind::kCentral, SharingMode::kHogwild);
}

}  // namespace
}  // namespace ssl::learning
