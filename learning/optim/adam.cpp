#include "learning/optim/adam.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ssl::learning {

double adam_step_size(const AdamConfig& config, std::int64_t t) {
  const double td = static_cast<double>(t);
  return config.learning_rate * std::sqrt(1.0 - std::pow(config.beta2, td)) / (1.0 - std::pow(config.beta1, td));
}

void adam_chunk(const AdamConfig& config, double step_size, const float* grad, float* params, float* m, float* v, int n) {
  const float lr_t = static_cast<float>(step_size);
  const float b1 = static_cast<float>(config.beta1);
  const float b2 = static_cast<float>(config.beta2);
  const float eps = static_cast<float>(config.epsilon);
  Eigen::Map<const Eigen::ArrayXf, Eigen::Aligned64> g(grad, n);
  Eigen::Map<Eigen::ArrayXf, Eigen::Aligned64> p(params, n), mm(m, n), vv(v, n);
  mm = b1 * mm + (1.0f - b1) * g;
  vv = b2 * vv + (1.0f - b2) * g.square();
  p -= lr_t * mm / (vv.sqrt() + eps);
}

void adam_update(const AdamConfig& config, std::int64_t t, std::span<const float> grad, ParamRange range,
                 std::span<float> params, std::span<float> m, std::span<float> v) {
  const double step = adam_step_size(config, t);
  alignas(64) float g[kAdamChunk], p[kAdamChunk], mm[kAdamChunk], vv[kAdamChunk];
  auto aligned = [](const float* x) { return reinterpret_cast<std::uintptr_t>(x) % 64 == 0; };
  for (std::size_t begin = 0; begin < range.size; begin += kAdamChunk) {
    const int n = static_cast<int>(std::min<std::size_t>(kAdamChunk, range.size - begin));
    const std::size_t at = range.offset + begin;
    float* pp = params.data() + at;
    float* pm = m.data() + at;
    float* pv = v.data() + at;
    const float* pg = grad.data() + begin;
    if (aligned(pp) && aligned(pm) && aligned(pv) && aligned(pg)) {
      // In place: the same kernel on the same alignment as the buffered path, so the same bits.
      adam_chunk(config, step, pg, pp, pm, pv, n);
      continue;
    }
    std::copy_n(grad.data() + begin, n, g);
    std::copy_n(params.data() + at, n, p);
    std::copy_n(m.data() + at, n, mm);
    std::copy_n(v.data() + at, n, vv);
    adam_chunk(config, step, g, p, mm, vv, n);
    std::copy_n(p, n, params.data() + at);
    std::copy_n(mm, n, m.data() + at);
    std::copy_n(vv, n, v.data() + at);
  }
}

}  // namespace ssl::learning
