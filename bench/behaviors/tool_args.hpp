#pragma once
// Command-line checks shared by the skill tuners: a mistyped TYPE or an option left without its
// value must stop the run with a message, not start a long tuning of the wrong thing.
#include <cstdio>
#include <optional>
#include <string_view>

namespace ssl::bench {

// A hetero type given as exactly one digit 0-4 ("--help" or "7" is not one); none, with a
// message, otherwise.
inline std::optional<int> parse_type(const char* arg) {
  const std::string_view s = arg;
  if (s.size() == 1 && s[0] >= '0' && s[0] <= '4') return s[0] - '0';
  std::fprintf(stderr, "TYPE must be 0-4, not '%s'\n", arg);
  return std::nullopt;
}

// Options from argv[first] on come in pairs (--name value); false, with a message, when the
// last one has no value.
inline bool options_paired(int argc, char** argv, int first) {
  if ((argc - first) % 2 == 0) return true;
  std::fprintf(stderr, "option %s needs a value\n", argv[argc - 1]);
  return false;
}

}  // namespace ssl::bench
