#include "core/config/config_error.hpp"

#include <utility>

namespace ssl::core {
namespace {

std::string format(const std::vector<ConfigDiagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.file + ':' + std::to_string(d.line) + ": " + d.message;
  }
  return text;
}

std::vector<ConfigDiagnostic> non_empty(std::vector<ConfigDiagnostic> diagnostics) {
  if (diagnostics.empty()) diagnostics.push_back({"<unknown>", 0, "unspecified configuration error"});
  return diagnostics;
}

}  // namespace

ConfigError::ConfigError(std::vector<ConfigDiagnostic> diagnostics)
    : ConfigError(Checked{non_empty(std::move(diagnostics))}) {}

ConfigError::ConfigError(Checked checked)
    : std::runtime_error(format(checked.diagnostics)), diagnostics_(std::move(checked.diagnostics)) {}

ConfigError::ConfigError(std::string file, int line, std::string message)
    : ConfigError(std::vector<ConfigDiagnostic>{{std::move(file), line, std::move(message)}}) {}

}  // namespace ssl::core
