#pragma once
// Think time per cycle (receive done -> message sent), kept as samples for percentiles.
#include <cstddef>
#include <vector>

namespace ssl::behaviors {

class ThinkTime {
 public:
  void add(double seconds) { samples_.push_back(seconds); }
  std::size_t count() const { return samples_.size(); }
  // The q-quantile (0..1) in seconds; 0 without samples.
  double quantile(double q) const;

 private:
  std::vector<double> samples_;
};

}  // namespace ssl::behaviors
