#include "learning/nn/mlp.hpp"

#include <stdexcept>
#include <string>

namespace ssl::learning {

MlpShape::MlpShape(int input_size, std::vector<LayerSpec> layers) : input_(input_size), layers_(std::move(layers)) {
  if (input_ <= 0) throw std::invalid_argument("MlpShape: input size must be positive");
  if (layers_.empty()) throw std::invalid_argument("MlpShape: at least one layer is needed");
  int in = input_;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    if (layers_[i].size <= 0) {
      throw std::invalid_argument("MlpShape: layer " + std::to_string(i) + " has size " +
                                  std::to_string(layers_[i].size));
    }
    linears_.push_back({in, layers_[i].size});
    offsets_.push_back(parameter_count_);
    parameter_count_ += linears_.back().parameter_count();
    in = layers_[i].size;
  }
}

std::size_t MlpShape::macs_per_sample() const {
  std::size_t macs = 0;
  for (const auto& l : linears_) macs += l.weight_count();
  return macs;
}

template <class T>
MlpWorkspace<T>::MlpWorkspace(const MlpShape& shape, int max_batch) : max_batch_(max_batch) {
  a_.emplace_back(Mat<T>::Zero(shape.input_size(), max_batch));
  for (std::size_t i = 0; i < shape.layer_count(); ++i) {
    const int n = shape.layer(i).size;
    z_.emplace_back(Mat<T>::Zero(n, max_batch));
    a_.emplace_back(Mat<T>::Zero(n, max_batch));
    d_.emplace_back(Mat<T>::Zero(n, max_batch));
  }
  input_grad_ = Mat<T>::Zero(shape.input_size(), max_batch);
}

template <class T>
void mlp_forward(const MlpShape& shape, std::span<const T> params, MlpWorkspace<T>& ws, int batch) {
  for (std::size_t i = 0; i < shape.layer_count(); ++i) {
    auto z = ws.z_[i].leftCols(batch);
    linear_forward<T>(shape.linear(i), params.data() + shape.offset(i), ws.a_[i].leftCols(batch), z);
    // leftCols of a column-major buffer is contiguous: the activation runs on one flat array.
    activate<T>(shape.layer(i).activation, ws.z_[i].data(), ws.a_[i + 1].data(), z.size());
  }
}

template <class T>
void mlp_backward(const MlpShape& shape, std::span<const T> params, MlpWorkspace<T>& ws, int batch,
                  std::span<T> grad, bool want_input_grad) {
  for (std::size_t k = shape.layer_count(); k-- > 0;) {
    auto dz = ws.d_[k].leftCols(batch);
    activation_backward<T>(shape.layer(k).activation, ws.z_[k].data(), ws.a_[k + 1].data(), ws.d_[k].data(), dz.size());
    T* g = grad.empty() ? nullptr : grad.data() + shape.offset(k);
    if (k > 0) {
      MatRef<T> dx = ws.d_[k - 1].leftCols(batch);
      linear_backward<T>(shape.linear(k), params.data() + shape.offset(k), ws.a_[k].leftCols(batch), dz, g, &dx);
    } else if (want_input_grad) {
      MatRef<T> dx = ws.input_grad_.leftCols(batch);
      linear_backward<T>(shape.linear(k), params.data() + shape.offset(k), ws.a_[k].leftCols(batch), dz, g, &dx);
    } else {
      linear_backward<T>(shape.linear(k), params.data() + shape.offset(k), ws.a_[k].leftCols(batch), dz, g, nullptr);
    }
  }
}

template class MlpWorkspace<float>;
template class MlpWorkspace<double>;
template void mlp_forward<float>(const MlpShape&, std::span<const float>, MlpWorkspace<float>&, int);
template void mlp_forward<double>(const MlpShape&, std::span<const double>, MlpWorkspace<double>&, int);
template void mlp_backward<float>(const MlpShape&, std::span<const float>, MlpWorkspace<float>&, int,
                                  std::span<float>, bool);
template void mlp_backward<double>(const MlpShape&, std::span<const double>, MlpWorkspace<double>&, int,
                                   std::span<double>, bool);

}  // namespace ssl::learning
