#pragma once
// The error the registry reports at its boundary: an unknown environment, an unknown
// parameter, a value of the wrong type or out of range. The message names the environment
// and the parameter, and lists what would have been accepted.
#include <stdexcept>
#include <string>

namespace ssl::envs {

class EnvError : public std::invalid_argument {
 public:
  explicit EnvError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace ssl::envs
