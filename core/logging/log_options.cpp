#include "core/logging/log_options.hpp"

namespace ssl::core {

void add_log_options(CLI::App& app, LogSettings& settings) {
  app.add_option_function<std::string>(
         "--log-level",
         [&settings](const std::string& text) {
           auto level = parse_log_level(text);
           if (!level) throw CLI::ValidationError("--log-level", "unknown level '" + text + "'");
           settings.level = *level;
         },
         "trace, debug, info, warn, error, critical or off (default info)")
      ->type_name("LEVEL");
  app.add_option("--log-file", settings.file, "also write the log to this file")->type_name("FILE");
}

}  // namespace ssl::core
