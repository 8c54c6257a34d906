#include "core/logging/log_options.hpp"
#include "core/logging/logging.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ssl::core {
namespace {

TEST(Logging, ParsesLevels) {
  EXPECT_EQ(parse_log_level("debug"), spdlog::level::debug);
  EXPECT_EQ(parse_log_level("off"), spdlog::level::off);
  EXPECT_FALSE(parse_log_level("loud"));
}

TEST(Logging, OneLoggerPerModule) {
  auto a = logger("test_module_a");
  EXPECT_EQ(a, logger("test_module_a"));
  EXPECT_NE(a, logger("test_module_b"));
  EXPECT_EQ(a->name(), "test_module_a");
}

TEST(Logging, CommandLineSetsLevelAndFile) {
  const auto file = std::filesystem::temp_directory_path() / ("ssl_log_test_" + std::to_string(::getpid()) + ".log");
  CLI::App app("test");
  LogSettings settings;
  add_log_options(app, settings);
  const std::string file_arg = file.string();
  const char* argv[] = {"prog", "--log-level", "warn", "--log-file", file_arg.c_str()};
  app.parse(5, argv);
  EXPECT_EQ(settings.level, spdlog::level::warn);
  configure_logging(settings);
  auto log = logger("test_module_file");
  log->info("hidden line");
  log->warn("visible line");
  log->flush();
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("hidden line"), std::string::npos);
  EXPECT_NE(text.str().find("[test_module_file] visible line"), std::string::npos);
  configure_logging({});
  std::filesystem::remove(file);
}

TEST(Logging, RejectsUnknownLevelOnCommandLine) {
  CLI::App app("test");
  LogSettings settings;
  add_log_options(app, settings);
  const char* argv[] = {"prog", "--log-level", "loud"};
  EXPECT_THROW(app.parse(3, argv), CLI::ValidationError);
}

TEST(Logging, UnwritableLogFileIsAnError) {
  // A regular file where a directory should be: no permission trick is needed, and it fails
  // even as root.
  const auto blocker = std::filesystem::temp_directory_path() / ("ssl_log_blocker_" + std::to_string(::getpid()));
  std::ofstream(blocker) << "x";
  EXPECT_THROW(configure_logging({spdlog::level::info, (blocker / "x.log").string()}), std::runtime_error);
  std::filesystem::remove(blocker);
}

}  // namespace
}  // namespace ssl::core
