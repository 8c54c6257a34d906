#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace ssl::core {

// One problem found in a configuration file, at a line (1-based).
struct ConfigDiagnostic {
  std::string file;
  int line = 0;
  std::string message;
};

// Thrown by the configuration loader: a file that cannot be read, is not well-formed XML,
// does not follow its schema, or holds a value its reader cannot use. what() reads
// "file:line: message", one line per diagnostic.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigDiagnostic> diagnostics);
  ConfigError(std::string file, int line, std::string message);

  const std::vector<ConfigDiagnostic>& diagnostics() const { return diagnostics_; }
  const std::string& file() const { return diagnostics_.front().file; }
  int line() const { return diagnostics_.front().line; }

 private:
  struct Checked {
    std::vector<ConfigDiagnostic> diagnostics;
  };
  explicit ConfigError(Checked checked);

  std::vector<ConfigDiagnostic> diagnostics_;
};

}  // namespace ssl::core
