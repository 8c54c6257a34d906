#pragma once
// The matrix types of the learner. A batch is stored one sample per column (column-major), so a
// dense layer is one GEMM, Y = W X + b, on the first `batch` columns of a preallocated buffer.
#include <Eigen/Core>

namespace ssl::learning {

template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T>
using MatRef = Eigen::Ref<Mat<T>>;
template <class T>
using ConstMatRef = Eigen::Ref<const Mat<T>>;
template <class T>
using MatMap = Eigen::Map<Mat<T>>;
template <class T>
using ConstMatMap = Eigen::Map<const Mat<T>>;

}  // namespace ssl::learning
