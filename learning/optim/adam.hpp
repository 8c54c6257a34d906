#pragma once
// Adam as tf.train.AdamOptimizer computes it (a3c3.md §1.5): β1 0.9, β2 0.999, ε 1e-8, with the
// bias correction folded into the step size, lr_t = lr·sqrt(1-β2^t)/(1-β1^t), and ε added to
// sqrt(v) (TF's "epsilon hat"). One AdamState holds the moments of a whole flat parameter vector;
// the original builds one optimizer on the global variables, so all workers, the actor-critic
// steps and the communicator steps share the moments and the step counter t. An update touches
// only the slice of parameters that received a gradient (TF skips variables without one), but
// every update advances t.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ssl::learning {

struct AdamConfig {
  double learning_rate = 1e-4;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

// A contiguous slice [offset, offset + size) of a flat parameter vector.
struct ParamRange {
  std::size_t offset = 0;
  std::size_t size = 0;
};

// The step size of update number t (1-based) with the bias correction folded in.
double adam_step_size(const AdamConfig& config, std::int64_t t);

// The element-wise update of n <= kAdamChunk entries held in 64-byte aligned buffers. Every
// update runs through it chunk by chunk, so that the lock-free and the locked shared
// parameters and the plain function below compute the same bits wherever their data sits.
inline constexpr int kAdamChunk = 64;
void adam_chunk(const AdamConfig& config, double step_size, const float* grad, float* params, float* m, float* v, int n);

// One Adam update of params[range] with the gradient grad (grad.size() == range.size), using
// moments m, v of the whole vector, for update number t. Plain memory: the caller makes it safe.
void adam_update(const AdamConfig& config, std::int64_t t, std::span<const float> grad, ParamRange range,
                 std::span<float> params, std::span<float> m, std::span<float> v);

}  // namespace ssl::learning
