#pragma once
// A multilayer perceptron: a chain of linear layers, each followed by an activation. The shape is
// an immutable value (model); the parameters are a flat span owned elsewhere (global or local
// copy); the activations of a forward pass live in an MlpWorkspace allocated once for a maximum
// batch, so training loops do not allocate (CONVENTIONS.md, "Model and data apart").
#include <cstddef>
#include <span>
#include <vector>

#include "learning/nn/activation.hpp"
#include "learning/nn/linear.hpp"

namespace ssl::learning {

struct LayerSpec {
  int size = 0;
  Activation activation = Activation::kRelu;
};

class MlpShape {
 public:
  MlpShape() = default;
  // Throws std::invalid_argument on a non-positive size or an empty layer list.
  MlpShape(int input_size, std::vector<LayerSpec> layers);

  int input_size() const { return input_; }
  int output_size() const { return layers_.back().size; }
  std::size_t layer_count() const { return layers_.size(); }
  const LayerSpec& layer(std::size_t i) const { return layers_[i]; }
  LinearShape linear(std::size_t i) const { return linears_[i]; }
  std::size_t offset(std::size_t i) const { return offsets_[i]; }  // of layer i's W in the span
  std::size_t parameter_count() const { return parameter_count_; }
  // Multiply-adds of one forward pass for one sample (benchmarks report FLOP/s from it).
  std::size_t macs_per_sample() const;

 private:
  int input_ = 0;
  std::vector<LayerSpec> layers_;
  std::vector<LinearShape> linears_;
  std::vector<std::size_t> offsets_;
  std::size_t parameter_count_ = 0;
};

template <class T>
class MlpWorkspace {
 public:
  MlpWorkspace() = default;
  MlpWorkspace(const MlpShape& shape, int max_batch);

  int max_batch() const { return max_batch_; }
  // The input block: fill its first `batch` columns before forward().
  Mat<T>& input() { return a_.front(); }
  const Mat<T>& input() const { return a_.front(); }
  // After forward(): the network output, output_size × max_batch (first `batch` columns valid).
  const Mat<T>& output() const { return a_.back(); }
  // Before backward(): dL/d(output), first `batch` columns.
  Mat<T>& output_grad() { return d_.back(); }
  // After backward(..., want_input_grad = true): dL/d(input).
  const Mat<T>& input_grad() const { return input_grad_; }
  // Hidden activation after layer i (i = 0 .. layers-1); the last one is output().
  const Mat<T>& activation(std::size_t i) const { return a_[i + 1]; }

 private:
  template <class U>
  friend void mlp_forward(const MlpShape&, std::span<const U>, MlpWorkspace<U>&, int);
  template <class U>
  friend void mlp_backward(const MlpShape&, std::span<const U>, MlpWorkspace<U>&, int, std::span<U>, bool);

  int max_batch_ = 0;
  std::vector<Mat<T>> z_;  // pre-activations, one per layer
  std::vector<Mat<T>> a_;  // a_[0] = input, a_[i+1] = f(z_[i])
  std::vector<Mat<T>> d_;  // dL/da_[i+1], then dL/dz_[i] in place
  Mat<T> input_grad_;
};

// Forward pass on the first `batch` columns of ws.input().
template <class T>
void mlp_forward(const MlpShape& shape, std::span<const T> params, MlpWorkspace<T>& ws, int batch);

// Backward pass from ws.output_grad() for the forward pass last run on ws. Accumulates the
// parameter gradient into `grad` (skipped when empty) and, when asked, writes ws.input_grad().
// The output_grad buffer is consumed (overwritten).
template <class T>
void mlp_backward(const MlpShape& shape, std::span<const T> params, MlpWorkspace<T>& ws, int batch,
                  std::span<T> grad, bool want_input_grad);

}  // namespace ssl::learning
