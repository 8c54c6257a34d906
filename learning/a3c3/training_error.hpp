#pragma once
// Training stops on a non-finite loss or gradient (the brief of issue #3): the global parameters
// are left as they were before the bad update and the last checkpoint on disk stays the last
// good one. The message says where it happened.
#include <stdexcept>
#include <string>

namespace ssl::learning {

class TrainingDiverged : public std::runtime_error {
 public:
  explicit TrainingDiverged(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ssl::learning
