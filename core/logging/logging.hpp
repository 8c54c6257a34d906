#pragma once
// One named spdlog logger per module ("server_bridge", "standin", "agent", ...), all writing to
// stderr and, when asked, to a file. Binaries call configure_logging() once from their
// --log-level/--log-file options; libraries only call logger().
#include <spdlog/logger.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace ssl::core {

struct LogSettings {
  spdlog::level::level_enum level = spdlog::level::info;
  std::string file;  // empty: stderr only
};

// "trace", "debug", "info", "warn", "error", "critical" or "off".
std::optional<spdlog::level::level_enum> parse_log_level(std::string_view text);

// Applies to every logger, those made before and after the call. Throws std::runtime_error
// when the log file cannot be opened.
void configure_logging(const LogSettings& settings);

// The logger of a module, created on first use; thread-safe.
std::shared_ptr<spdlog::logger> logger(std::string_view module);

}  // namespace ssl::core
