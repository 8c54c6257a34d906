#pragma once
// Initialisation of a dense network as the original's TF1-slim layers do it (a3c3.md §1.1,
// Decision 11): Xavier-uniform weights with limit sqrt(6/(fan_in+fan_out)), Xavier-uniform biases
// with limit sqrt(3/n), and "normalized columns" output heads whose weights feeding each output
// unit, and whose bias vector as a whole, are N(0,1) draws rescaled to a given L2 norm.
#include <span>

#include "learning/nn/mlp.hpp"
#include "learning/nn/rng.hpp"

namespace ssl::learning {

enum class LayerInit {
  kXavier,             // hidden and message layers
  kNormalizedPolicy,   // norm 0.01: the softmax head starts near uniform
  kNormalizedValue,    // norm 1.0: the value bias starts at exactly +1 or -1
};

// Initialises layer `layer` of `shape` inside `params`.
template <class T>
void init_layer(const MlpShape& shape, std::size_t layer, LayerInit how, Rng& rng, std::span<T> params);

// Every layer with Xavier except the last, which gets `last`.
template <class T>
void init_mlp(const MlpShape& shape, LayerInit last, Rng& rng, std::span<T> params);

}  // namespace ssl::learning
