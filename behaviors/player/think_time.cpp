#include "behaviors/player/think_time.hpp"

#include <algorithm>
#include <cmath>

namespace ssl::behaviors {

double ThinkTime::quantile(double q) const {
  if (samples_.empty()) return 0;
  std::vector<double> s = samples_;
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(s.size() - 1));
  std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(k), s.end());
  return s[k];
}

}  // namespace ssl::behaviors
