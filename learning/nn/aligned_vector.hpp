#pragma once
// A flat parameter or gradient vector whose first element sits on a 64-byte boundary. Eigen
// chooses how to split small products and reductions into packets from the run-time alignment
// of the data it is given, and the float sums differ in their last bits with the split; with the
// base of every flat vector at one fixed alignment, all sub-network offsets have one alignment
// too, and a seeded run computes the same bits every time (the determinism of a3c3.md's
// "Decisions": a bit-reproducible single-worker run).
#include <cstddef>
#include <new>
#include <vector>

namespace ssl::learning {

template <class T>
struct CacheAlignedAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};
  CacheAlignedAllocator() = default;
  template <class U>
  explicit CacheAlignedAllocator(const CacheAlignedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, kAlignment); }
  template <class U>
  bool operator==(const CacheAlignedAllocator<U>&) const noexcept {
    return true;
  }
};

using AlignedFloats = std::vector<float, CacheAlignedAllocator<float>>;

}  // namespace ssl::learning
