#pragma once
// A fully connected layer y = W x + b on a batch stored one sample per column. The parameters
// live in a flat vector (W column-major out×in, then b), so a whole network is one contiguous
// block that the optimizer, the gradient clip and the checkpoint treat as a single vector.
#include <cstddef>

#include "learning/nn/matrix.hpp"

namespace ssl::learning {

struct LinearShape {
  int in = 0;
  int out = 0;
  std::size_t weight_count() const { return static_cast<std::size_t>(in) * static_cast<std::size_t>(out); }
  std::size_t parameter_count() const { return weight_count() + static_cast<std::size_t>(out); }
};

// z = W x + b for the given columns of x; z must hold as many columns.
template <class T>
void linear_forward(const LinearShape& s, const T* params, ConstMatRef<T> x, MatRef<T> z) {
  ConstMatMap<T> w(params, s.out, s.in);
  Eigen::Map<const Vec<T>> b(params + s.weight_count(), s.out);
  // The bias is written first and the product added to it, which saves the zeroing pass that
  // Eigen's `z = w * x` would make.
  for (Eigen::Index c = 0; c < z.cols(); ++c) z.col(c) = b;
  z.noalias() += w * x;
}

// Given dz = dL/dz: grad += (dL/dW, dL/db); and dx = W^T dz when dx is not null.
template <class T>
void linear_backward(const LinearShape& s, const T* params, ConstMatRef<T> x, ConstMatRef<T> dz, T* grad,
                     MatRef<T>* dx) {
  if (grad != nullptr) {
    MatMap<T> dw(grad, s.out, s.in);
    Eigen::Map<Vec<T>> db(grad + s.weight_count(), s.out);
    dw.noalias() += dz * x.transpose();
    db.noalias() += dz.rowwise().sum();
  }
  if (dx != nullptr) {
    ConstMatMap<T> w(params, s.out, s.in);
    dx->noalias() = w.transpose() * dz;
  }
}

}  // namespace ssl::learning
