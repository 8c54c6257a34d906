#pragma once
// The softmax of a policy head, column by column (one column per sample), and its backward pass.
#include <cmath>

#include "learning/nn/matrix.hpp"

namespace ssl::learning {

// p = softmax(z) per column, shifted by the column maximum so that exp cannot overflow.
template <class T>
void softmax_forward(ConstMatRef<T> z, MatRef<T> p) {
  for (Eigen::Index c = 0; c < z.cols(); ++c) {
    const T m = z.col(c).maxCoeff();
    p.col(c) = (z.col(c).array() - m).exp().matrix();
    p.col(c) /= p.col(c).sum();
  }
}

// dz = J^T dp with J the softmax Jacobian: dz_k = p_k (dp_k - Σ_j p_j dp_j).
template <class T>
void softmax_backward(ConstMatRef<T> p, ConstMatRef<T> dp, MatRef<T> dz) {
  for (Eigen::Index c = 0; c < p.cols(); ++c) {
    const T dot = p.col(c).dot(dp.col(c));
    dz.col(c) = (p.col(c).array() * (dp.col(c).array() - dot)).matrix();
  }
}

}  // namespace ssl::learning
