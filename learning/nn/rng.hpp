#pragma once
// The learner's random numbers: one engine per worker (and per episode, see a3c3/worker.hpp),
// with the uniform, normal and categorical draws written out here rather than taken from
// <random>'s distributions, whose algorithms differ between standard libraries. A run is then
// bit-reproducible from its seed on any platform.
#include <cmath>
#include <cstdint>
#include <random>

namespace ssl::learning {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Stream `stream` of a seed: independent engines for workers, episodes and initialisation.
  static Rng derive(std::uint64_t seed, std::uint64_t stream, std::uint64_t sub = 0) {
    return Rng(mix(mix(seed ^ 0x9e3779b97f4a7c15ull) ^ mix(stream + 0x632be59bd9b4e019ull) ^ mix(~sub)));
  }

  std::uint64_t bits() { return engine_(); }
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal by Box-Muller (one of the pair is discarded to keep the engine state simple).
  double normal() {
    const double u1 = 1.0 - uniform();  // in (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  bool bernoulli(double p) { return p > 0.0 && uniform() < p; }
  // An index drawn with the given (non-negative, summing to ~1) probabilities.
  template <class Probs>
  int categorical(const Probs& p, int n) {
    const double u = uniform();
    double acc = 0.0;
    for (int i = 0; i < n; ++i) {
      acc += static_cast<double>(p[i]);
      if (u < acc) return i;
    }
    for (int i = n; i-- > 0;) {
      if (p[i] > 0) return i;  // rounding left u above the total: the last likely action
    }
    return n - 1;
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {  // splitmix64 finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::mt19937_64 engine_;
};

}  // namespace ssl::learning
