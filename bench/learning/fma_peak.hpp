#pragma once
// This machine's single-core FMA peak for the instruction set the project is built for
// (x86-64-v3: AVX2 + FMA, 8 floats per register): a kernel of independent fused multiply-adds
// with enough chains in flight to hide the FMA latency, timed in the same run as the learner's
// benchmarks so that "fraction of peak" compares like with like.
namespace ssl::bench {

// Measured GFLOP/s (an FMA counts as 2 FLOPs) of one thread, per second of its CPU time.
double measure_fma_peak_gflops();

}  // namespace ssl::bench
