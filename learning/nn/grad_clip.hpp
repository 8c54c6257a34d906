#pragma once
// Gradient clipping by global norm, as tf.clip_by_global_norm (a3c3.md §1.3: norm 40): when the
// L2 norm of the whole gradient exceeds the limit, every entry is scaled by limit / norm. The
// norm is summed in the gradient's own precision, as TF does, with Eigen's packet reduction.
#include <Eigen/Core>
#include <cmath>
#include <span>

namespace ssl::learning {

// Returns the norm before clipping (NaN or inf when the gradient is not finite; then nothing is
// scaled, and the caller is expected to stop).
template <class T>
double clip_by_global_norm(std::span<T> grad, double max_norm) {
  Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> g(grad.data(), static_cast<Eigen::Index>(grad.size()));
  const double norm = std::sqrt(static_cast<double>(g.square().sum()));
  if (std::isfinite(norm) && norm > max_norm) g *= static_cast<T>(max_norm / norm);
  return norm;
}

}  // namespace ssl::learning
