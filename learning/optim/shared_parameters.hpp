#pragma once
// The global parameter vector that all workers read from and apply Adam updates to
// (a3c3.md §1.5: one optimizer on the global variables, moments shared by every worker).
//
// Two ways to share it:
// - kHogwild: lock-free, as the original (use_locking=False). Every element is read and written
//   through std::atomic_ref with relaxed order, so concurrent updates may interleave element by
//   element (that is Hogwild) but no access is a data race in the C++ sense.
// - kLocked: one mutex around each update and each copy. It serialises the updates but lets
//   them run vectorised in place: bench/learning measured clip + Adam of the Traffic networks
//   at 3.4 µs (locked) against 15 µs (Hogwild, whose element-wise atomic copies do not
//   vectorise) of CPU time. With 2 workers the one mutex is the bottleneck: 1.58x the env
//   steps per second of 1 worker, against Hogwild's 1.79x, from a higher start.
// - kStriped (the default): one spin lock per stripe of kStripe floats. An update or a copy
//   takes the stripes in order, one at a time, so it runs vectorised in place like kLocked,
//   while two workers collide only when both are on the same stripe, and then the second
//   follows the first down the vector: Hogwild's concurrency at the locked kernel's speed.
//   bench/learning (best of 3 runs each, idle machine): 2 workers give 1.83x (Navigation) and
//   1.87x (Traffic) the env steps per second of 1, against 1.61x and 1.69x locked, and the
//   most steps per second of the three schemes with 2 workers (246k and 20.6k).
// All run the same Adam kernel element by element, so with one worker they give the same bits.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include "learning/nn/aligned_vector.hpp"
#include "learning/optim/adam.hpp"

namespace ssl::learning {

enum class SharingMode { kHogwild, kLocked, kStriped };

struct AdamSnapshot {
  std::vector<float> params;
  std::vector<float> m;
  std::vector<float> v;
  std::int64_t step = 0;
};

class SharedParameters {
 public:
  SharedParameters(std::vector<float> initial, AdamConfig config, SharingMode mode);

  std::size_t size() const { return params_.size(); }
  const AdamConfig& config() const { return config_; }
  SharingMode mode() const { return mode_; }

  // local = global (the re-sync a worker does at episode start and after each update).
  void copy_to(std::span<float> local) const;
  // One Adam update of [range] with `grad` (grad.size() == range.size); returns its step t.
  std::int64_t apply(std::span<const float> grad, ParamRange range);

  // For checkpoints: a copy of everything (safe while workers train), and its restoration
  // (before the workers start).
  AdamSnapshot snapshot() const;
  void restore(const AdamSnapshot& s);

 private:
  AdamConfig config_;
  SharingMode mode_;
  AlignedFloats params_;
  AlignedFloats m_;
  AlignedFloats v_;
  std::atomic<std::int64_t> step_{0};
  mutable std::mutex mutex_;
  // kStriped: 4 KiB of parameters (and their moments) per lock, a multiple of the Adam chunk.
  // A lock is held for about a microsecond (one stripe of Adam or of a copy), far less than a
  // futex sleep and wake-up costs, so the waiter spins (yielding now and then, in case there are
  // more workers than cores); each lock has its own cache line, so that workers on neighbouring
  // stripes do not contend for it.
  static constexpr std::size_t kStripe = 1024;
  struct alignas(64) StripeLock {
    std::atomic<bool> held{false};
    void lock();
    void unlock() { held.store(false, std::memory_order_release); }
  };
  mutable std::vector<StripeLock> stripes_;
  StripeLock& stripe_lock(std::size_t index) const { return stripes_[index / kStripe]; }
};

}  // namespace ssl::learning
