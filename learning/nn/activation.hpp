#pragma once
// Element-wise activations of a dense layer and their derivatives, written out by hand so that
// the backward pass needs no autodiff. ELU and sigmoid are the alternatives of the original's
// Navigation parameter search (a3c3.md §1.1; quirk 9 is not replicated: "sigmoid" is sigmoid).
#include <cmath>
#include <optional>
#include <string_view>

#include "learning/nn/matrix.hpp"

namespace ssl::learning {

enum class Activation { kLinear, kRelu, kElu, kSigmoid, kTanh };

std::optional<Activation> parse_activation(std::string_view name);
std::string_view activation_name(Activation a);

// a = f(z) over n contiguous values (a batch block of a column-major buffer is contiguous, so
// the loops run over one flat array and vectorise without per-column remainders).
template <class T>
void activate(Activation f, const T* z_data, T* a_data, Eigen::Index n) {
  Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>> z(z_data, n);
  Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> a(a_data, n);
  switch (f) {
    case Activation::kLinear: a = z; break;
    case Activation::kRelu: a = z.max(T(0)); break;
    case Activation::kElu: a = z.unaryExpr([](T v) { return v > T(0) ? v : std::expm1(v); }); break;
    case Activation::kSigmoid: a = z.unaryExpr([](T v) { return T(1) / (T(1) + std::exp(-v)); }); break;
    case Activation::kTanh: a = z.tanh(); break;
  }
}

// d = d ⊙ f'(z) over n contiguous values, with f' written through z or through a = f(z),
// whichever is cheaper.
template <class T>
void activation_backward(Activation f, const T* z_data, const T* a_data, T* d_data, Eigen::Index n) {
  Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>> z(z_data, n);
  Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>> a(a_data, n);
  Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> d(d_data, n);
  switch (f) {
    case Activation::kLinear: break;
    case Activation::kRelu:
      // A multiply by the 0/1 mask, which compiles to packet compare-and-multiply.
      for (Eigen::Index i = 0; i < n; ++i) d_data[i] *= static_cast<T>(z_data[i] > T(0));
      break;
    case Activation::kElu: d = (z > T(0)).select(d, d * (a + T(1))); break;
    case Activation::kSigmoid: d *= a * (T(1) - a); break;
    case Activation::kTanh: d *= T(1) - a.square(); break;
  }
}

// The same on whole matrices (z, a, d of one shape, each stored contiguously).
template <class T>
void activate(Activation f, const Mat<T>& z, Mat<T>& a) {
  activate<T>(f, z.data(), a.data(), z.size());
}
template <class T>
void activation_backward(Activation f, const Mat<T>& z, const Mat<T>& a, Mat<T>& d) {
  activation_backward<T>(f, z.data(), a.data(), d.data(), z.size());
}

}  // namespace ssl::learning
