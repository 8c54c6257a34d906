#pragma once
// Central finite differences in double precision, the yardstick for every hand-written backward
// pass (CONVENTIONS.md, "Gradients are checked against finite differences").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace ssl::learning::testing {

// d f / d x_i by (f(x + h e_i) - f(x - h e_i)) / 2h, for every i.
inline std::vector<double> numeric_gradient(const std::function<double()>& f, std::span<double> x, double h = 1e-6) {
  std::vector<double> g(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double keep = x[i];
    x[i] = keep + h;
    const double up = f();
    x[i] = keep - h;
    const double down = f();
    x[i] = keep;
    g[i] = (up - down) / (2 * h);
  }
  return g;
}

// Every component agrees to `tol` relative to max(1, |value|).
inline void expect_gradients_near(std::span<const double> analytic, std::span<const double> numeric, double tol,
                                  const std::string& what) {
  ASSERT_EQ(analytic.size(), numeric.size()) << what;
  double worst = 0.0;
  std::size_t worst_i = 0;
  for (std::size_t i = 0; i < analytic.size(); ++i) {
    const double scale = std::max({1.0, std::abs(analytic[i]), std::abs(numeric[i])});
    const double err = std::abs(analytic[i] - numeric[i]) / scale;
    if (err > worst) {
      worst = err;
      worst_i = i;
    }
  }
  // A check of gradients that are all ~0 would prove nothing.
  double largest = 0.0;
  for (double n : numeric) largest = std::max(largest, std::abs(n));
  EXPECT_GT(largest, 1e-3) << what << ": the gradient is too small to check anything";
  EXPECT_LT(worst, tol) << what << ": worst component " << worst_i << " analytic " << analytic[worst_i]
                        << " numeric " << numeric[worst_i];
}

}  // namespace ssl::learning::testing
