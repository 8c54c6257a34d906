#include "bench/learning/fma_peak.hpp"

#include <immintrin.h>

#include <time.h>

#include <algorithm>

namespace ssl::bench {

namespace {

// 12 independent accumulators: FMA latency 4-5 cycles × 2 ports needs at least 10 in flight.
__attribute__((noinline)) float fma_kernel(long iterations, float seed) {
  __m256 acc[12];
  for (int i = 0; i < 12; ++i) acc[i] = _mm256_set1_ps(seed + static_cast<float>(i) * 1e-3f);
  const __m256 a = _mm256_set1_ps(0.999999f);
  const __m256 b = _mm256_set1_ps(1e-7f);
  for (long k = 0; k < iterations; ++k) {
    // Fully unrolled, so that the accumulators stay in registers.
#pragma GCC unroll 12
    for (int i = 0; i < 12; ++i) acc[i] = _mm256_fmadd_ps(acc[i], a, b);
  }
  __m256 s = acc[0];
  for (int i = 1; i < 12; ++i) s = _mm256_add_ps(s, acc[i]);
  alignas(32) float out[8];
  _mm256_store_ps(out, s);
  return out[0];
}

// CPU time of this thread: on a shared machine the core is not ours all the time, and Google
// Benchmark's rates are per CPU second too, so peak and update are measured alike.
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

double measure_fma_peak_gflops() {
  constexpr long kIterations = 20'000'000;
  volatile float sink = 0.0f;
  double best = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    const double t0 = thread_seconds();
    sink = sink + fma_kernel(kIterations, 1.0f + static_cast<float>(rep));
    const double s = thread_seconds() - t0;
    best = std::max(best, static_cast<double>(kIterations) * 12 * 8 * 2 / s / 1e9);
  }
  return best;
}

}  // namespace ssl::bench
