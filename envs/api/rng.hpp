#pragma once
// The random generator every environment owns. Episodes must be bit-reproducible from the
// seed given to reset() on any compiler and standard library (a3c3.md, "Decisions": seeding
// that makes a single-worker run bit-reproducible), and the std:: distributions are
// implementation-defined, so the draws below are our own: xoshiro256** seeded through
// SplitMix64, integers by rejection, reals from the top 53 bits.
#include <cstdint>

namespace ssl::envs {

class Rng {
 public:
  using result_type = std::uint64_t;

  explicit Rng(std::uint64_t seed = 0) { seed_with(seed); }

  void seed_with(std::uint64_t seed);

  // Meets UniformRandomBitGenerator, so std::shuffle and friends accept it (their results
  // are then only as portable as the standard library's algorithm).
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return next(); }

  std::uint64_t next();
  // Uniform on [0, n); n must be positive.
  int uniform_int(int n);
  // Uniform on [lo, hi], both included.
  int uniform_int(int lo, int hi) { return lo + uniform_int(hi - lo + 1); }
  // Uniform on [0, 1).
  double uniform01();
  // True with probability 1/2.
  bool coin() { return (next() >> 63) != 0; }

  friend bool operator==(const Rng&, const Rng&) = default;

 private:
  std::uint64_t s_[4] = {};
};

}  // namespace ssl::envs
