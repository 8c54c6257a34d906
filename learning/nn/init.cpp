#include "learning/nn/init.hpp"

#include <cmath>

namespace ssl::learning {

namespace {

template <class T>
void normalized(std::span<T> values, double norm, Rng& rng) {
  double sq = 0.0;
  for (auto& v : values) {
    const double x = rng.normal();
    v = static_cast<T>(x);
    sq += x * x;
  }
  const double scale = sq > 0.0 ? norm / std::sqrt(sq) : 0.0;
  for (auto& v : values) v = static_cast<T>(static_cast<double>(v) * scale);
}

}  // namespace

template <class T>
void init_layer(const MlpShape& shape, std::size_t layer, LayerInit how, Rng& rng, std::span<T> params) {
  const LinearShape ls = shape.linear(layer);
  T* w = params.data() + shape.offset(layer);
  T* b = w + ls.weight_count();
  if (how == LayerInit::kXavier) {
    const double wl = std::sqrt(6.0 / (ls.in + ls.out));
    for (std::size_t i = 0; i < ls.weight_count(); ++i) w[i] = static_cast<T>(rng.uniform(-wl, wl));
    const double bl = std::sqrt(3.0 / ls.out);
    for (int i = 0; i < ls.out; ++i) b[i] = static_cast<T>(rng.uniform(-bl, bl));
    return;
  }
  const double norm = how == LayerInit::kNormalizedPolicy ? 0.01 : 1.0;
  // TF's weight is in×out and its "columns" are the weights into one output unit, which is a
  // row of our column-major out×in W: draw it contiguous, then scatter.
  Vec<T> row(ls.in);
  for (int o = 0; o < ls.out; ++o) {
    normalized<T>(std::span<T>(row.data(), static_cast<std::size_t>(ls.in)), norm, rng);
    for (int i = 0; i < ls.in; ++i) w[static_cast<std::size_t>(i) * ls.out + o] = row[i];
  }
  normalized<T>(std::span<T>(b, static_cast<std::size_t>(ls.out)), norm, rng);
}

template <class T>
void init_mlp(const MlpShape& shape, LayerInit last, Rng& rng, std::span<T> params) {
  for (std::size_t i = 0; i < shape.layer_count(); ++i) {
    init_layer<T>(shape, i, i + 1 == shape.layer_count() ? last : LayerInit::kXavier, rng, params);
  }
}

template void init_layer<float>(const MlpShape&, std::size_t, LayerInit, Rng&, std::span<float>);
template void init_layer<double>(const MlpShape&, std::size_t, LayerInit, Rng&, std::span<double>);
template void init_mlp<float>(const MlpShape&, LayerInit, Rng&, std::span<float>);
template void init_mlp<double>(const MlpShape&, LayerInit, Rng&, std::span<double>);

}  // namespace ssl::learning
