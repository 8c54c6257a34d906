#pragma once
// Gradient clipping by global norm, as tf.clip_by_global_norm (a3c3.md §1.3: norm 40): when the
// L2 norm of the whole gradient exceeds the limit, every entry is scaled by limit / norm.
#include <cmath>
#include <span>

namespace ssl::learning {

// Returns the norm before clipping (NaN or inf when the gradient is not finite; then nothing is
// scaled, and the caller is expected to stop).
template <class T>
double clip_by_global_norm(std::span<T> grad, double max_norm) {
  double sq = 0.0;
  for (T g : grad) sq += static_cast<double>(g) * static_cast<double>(g);
  const double norm = std::sqrt(sq);
  if (std::isfinite(norm) && norm > max_norm) {
    const T scale = static_cast<T>(max_norm / norm);
    for (T& g : grad) g *= scale;
  }
  return norm;
}

}  // namespace ssl::learning
