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

// a = f(z); z and a have the same shape and may not alias.
template <class T>
void activate(Activation f, ConstMatRef<T> z, MatRef<T> a) {
  switch (f) {
    case Activation::kLinear: a = z; break;
    case Activation::kRelu: a = z.cwiseMax(T(0)); break;
    case Activation::kElu: a = z.unaryExpr([](T v) { return v > T(0) ? v : std::expm1(v); }); break;
    case Activation::kSigmoid: a = z.unaryExpr([](T v) { return T(1) / (T(1) + std::exp(-v)); }); break;
    case Activation::kTanh: a = z.array().tanh().matrix(); break;
  }
}

// d = d ⊙ f'(z), with f' written through z or through a = f(z), whichever is cheaper.
template <class T>
void activation_backward(Activation f, ConstMatRef<T> z, ConstMatRef<T> a, MatRef<T> d) {
  switch (f) {
    case Activation::kLinear: break;
    case Activation::kRelu: d = (z.array() > T(0)).select(d, T(0)); break;
    case Activation::kElu:
      d = (z.array() > T(0)).select(d.array(), d.array() * (a.array() + T(1))).matrix();
      break;
    case Activation::kSigmoid: d.array() *= a.array() * (T(1) - a.array()); break;
    case Activation::kTanh: d.array() *= T(1) - a.array().square(); break;
  }
}

}  // namespace ssl::learning
