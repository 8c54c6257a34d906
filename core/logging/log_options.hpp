#pragma once
// The logging options every binary takes: --log-level and --log-file.
#include <CLI/CLI.hpp>

#include "core/logging/logging.hpp"

namespace ssl::core {

// Adds the options to `app`; their values land in `settings` when the app parses.
void add_log_options(CLI::App& app, LogSettings& settings);

}  // namespace ssl::core
