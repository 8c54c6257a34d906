#include "learning/optim/adam.hpp"

#include <cmath>

namespace ssl::learning {

double adam_step_size(const AdamConfig& config, std::int64_t t) {
  const double td = static_cast<double>(t);
  return config.learning_rate * std::sqrt(1.0 - std::pow(config.beta2, td)) / (1.0 - std::pow(config.beta1, td));
}

void adam_update(const AdamConfig& config, std::int64_t t, std::span<const float> grad, ParamRange range,
                 std::span<float> params, std::span<float> m, std::span<float> v) {
  const float lr_t = static_cast<float>(adam_step_size(config, t));
  const float b1 = static_cast<float>(config.beta1);
  const float b2 = static_cast<float>(config.beta2);
  const float eps = static_cast<float>(config.epsilon);
  float* p = params.data() + range.offset;
  float* mm = m.data() + range.offset;
  float* vv = v.data() + range.offset;
  const float* g = grad.data();
  for (std::size_t i = 0; i < range.size; ++i) {
    mm[i] = b1 * mm[i] + (1.0f - b1) * g[i];
    vv[i] = b2 * vv[i] + (1.0f - b2) * g[i] * g[i];
    p[i] -= lr_t * mm[i] / (std::sqrt(vv[i]) + eps);
  }
}

}  // namespace ssl::learning
