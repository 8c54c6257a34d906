#pragma once
// The global parameter vector that all workers read from and apply Adam updates to
// (a3c3.md §1.5: one optimizer on the global variables, moments shared by every worker).
//
// Two ways to share it:
// - kHogwild: lock-free, as the original (use_locking=False). Every element is read and written
//   through std::atomic_ref with relaxed order, so concurrent updates may interleave element by
//   element (that is Hogwild) but no access is a data race in the C++ sense.
// - kLocked: one mutex around each update and each copy. It serialises the updates but lets
//   them run vectorised in place. It is the default: bench/learning measured clip + Adam of
//   the Traffic networks at 3.5 µs (locked) against 15 µs (Hogwild, whose element-wise atomic
//   copies do not vectorise) of CPU time, and training at 136k against 106k (Navigation) and
//   11.0k against 8.2k (Traffic) env steps per CPU second, with 1 and with 2 workers alike.
// Both run the same Adam kernel on the same alignment, so with one worker they give the same bits.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include "learning/nn/aligned_vector.hpp"
#include "learning/optim/adam.hpp"

namespace ssl::learning {

enum class SharingMode { kHogwild, kLocked };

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
};

}  // namespace ssl::learning
