#include "learning/optim/shared_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace ssl::learning {

void SharedParameters::StripeLock::lock() {
  int spins = 0;
  while (held.exchange(true, std::memory_order_acquire)) {
    while (held.load(std::memory_order_relaxed)) {
      if (++spins % 256 == 0) std::this_thread::yield();
#if defined(__x86_64__) || defined(__i386__)
      else __builtin_ia32_pause();
#endif
    }
  }
}

SharedParameters::SharedParameters(std::vector<float> initial, AdamConfig config, SharingMode mode)
    : config_(config),
      mode_(mode),
      params_(initial.begin(), initial.end()),
      m_(params_.size(), 0.0f),
      v_(params_.size(), 0.0f),
      stripes_(mode == SharingMode::kStriped ? (params_.size() + kStripe - 1) / kStripe : 0) {}

void SharedParameters::copy_to(std::span<float> local) const {
  if (local.size() != params_.size()) throw std::invalid_argument("SharedParameters::copy_to: size mismatch");
  if (mode_ == SharingMode::kLocked) {
    std::lock_guard lock(mutex_);
    std::copy(params_.begin(), params_.end(), local.begin());
    return;
  }
  if (mode_ == SharingMode::kStriped) {
    for (std::size_t begin = 0; begin < params_.size(); begin += kStripe) {
      const std::size_t end = std::min(params_.size(), begin + kStripe);
      std::lock_guard lock(stripe_lock(begin));
      std::copy(params_.begin() + static_cast<std::ptrdiff_t>(begin), params_.begin() + static_cast<std::ptrdiff_t>(end),
                local.begin() + static_cast<std::ptrdiff_t>(begin));
    }
    return;
  }
  auto* p = const_cast<float*>(params_.data());  // atomic_ref needs a non-const object; loads only
  for (std::size_t i = 0; i < local.size(); ++i) local[i] = std::atomic_ref<float>(p[i]).load(std::memory_order_relaxed);
}

std::int64_t SharedParameters::apply(std::span<const float> grad, ParamRange range) {
  if (grad.size() != range.size || range.offset + range.size > params_.size()) {
    throw std::invalid_argument("SharedParameters::apply: range does not fit");
  }
  if (mode_ == SharingMode::kLocked) {
    std::lock_guard lock(mutex_);
    const std::int64_t t = step_.fetch_add(1, std::memory_order_relaxed) + 1;
    adam_update(config_, t, grad, range, params_, m_, v_);
    return t;
  }
  if (mode_ == SharingMode::kStriped) {
    const std::int64_t t = step_.fetch_add(1, std::memory_order_relaxed) + 1;
    const std::size_t end = range.offset + range.size;
    for (std::size_t at = range.offset; at < end;) {
      const std::size_t stripe_end = std::min(end, (at / kStripe + 1) * kStripe);
      std::lock_guard lock(stripe_lock(at));
      adam_update(config_, t, grad.subspan(at - range.offset, stripe_end - at), {at, stripe_end - at}, params_, m_, v_);
      at = stripe_end;
    }
    return t;
  }
  // Lock-free: each chunk is read through atomic_ref, updated by the same kernel as the locked
  // path, and written back, so concurrent workers interleave at element granularity.
  const std::int64_t t = step_.fetch_add(1, std::memory_order_relaxed) + 1;
  const double step = adam_step_size(config_, t);
  alignas(64) float g[kAdamChunk], p[kAdamChunk], mm[kAdamChunk], vv[kAdamChunk];
  for (std::size_t begin = 0; begin < range.size; begin += kAdamChunk) {
    const int n = static_cast<int>(std::min<std::size_t>(kAdamChunk, range.size - begin));
    const std::size_t at = range.offset + begin;
    for (int i = 0; i < n; ++i) {
      g[i] = grad[begin + static_cast<std::size_t>(i)];
      p[i] = std::atomic_ref<float>(params_[at + static_cast<std::size_t>(i)]).load(std::memory_order_relaxed);
      mm[i] = std::atomic_ref<float>(m_[at + static_cast<std::size_t>(i)]).load(std::memory_order_relaxed);
      vv[i] = std::atomic_ref<float>(v_[at + static_cast<std::size_t>(i)]).load(std::memory_order_relaxed);
    }
    adam_chunk(config_, step, g, p, mm, vv, n);
    for (int i = 0; i < n; ++i) {
      std::atomic_ref<float>(params_[at + static_cast<std::size_t>(i)]).store(p[i], std::memory_order_relaxed);
      std::atomic_ref<float>(m_[at + static_cast<std::size_t>(i)]).store(mm[i], std::memory_order_relaxed);
      std::atomic_ref<float>(v_[at + static_cast<std::size_t>(i)]).store(vv[i], std::memory_order_relaxed);
    }
  }
  return t;
}

AdamSnapshot SharedParameters::snapshot() const {
  std::lock_guard lock(mutex_);
  auto plain = [](const AlignedFloats& from) { return std::vector<float>(from.begin(), from.end()); };
  if (mode_ == SharingMode::kLocked) return {plain(params_), plain(m_), plain(v_), step_.load()};
  if (mode_ == SharingMode::kStriped) {
    // Stripe by stripe, as the workers write: each stripe is consistent in itself.
    AdamSnapshot s{std::vector<float>(params_.size()), std::vector<float>(m_.size()), std::vector<float>(v_.size()),
                   step_.load()};
    for (std::size_t begin = 0; begin < params_.size(); begin += kStripe) {
      const auto b = static_cast<std::ptrdiff_t>(begin);
      const auto e = static_cast<std::ptrdiff_t>(std::min(params_.size(), begin + kStripe));
      std::lock_guard stripe(stripe_lock(begin));
      std::copy(params_.begin() + b, params_.begin() + e, s.params.begin() + b);
      std::copy(m_.begin() + b, m_.begin() + e, s.m.begin() + b);
      std::copy(v_.begin() + b, v_.begin() + e, s.v.begin() + b);
    }
    return s;
  }
  // Hogwild workers may be writing while a checkpoint is taken: read element by element through
  // atomic_ref as they write (the snapshot is then as consistent as Hogwild itself).
  auto copy = [](const AlignedFloats& from) {
    std::vector<float> to(from.size());
    auto* p = const_cast<float*>(from.data());
    for (std::size_t i = 0; i < to.size(); ++i) to[i] = std::atomic_ref<float>(p[i]).load(std::memory_order_relaxed);
    return to;
  };
  return {copy(params_), copy(m_), copy(v_), step_.load()};
}

void SharedParameters::restore(const AdamSnapshot& s) {
  if (s.params.size() != params_.size() || s.m.size() != params_.size() || s.v.size() != params_.size()) {
    throw std::invalid_argument("SharedParameters::restore: snapshot of a different network");
  }
  std::lock_guard lock(mutex_);
  params_.assign(s.params.begin(), s.params.end());
  m_.assign(s.m.begin(), s.m.end());
  v_.assign(s.v.begin(), s.v.end());
  step_.store(s.step);
}

}  // namespace ssl::learning
