#pragma once
// Which simulator a pool runs and how its command line is built: the project's ssl-standin by
// default, or a real rcssserver3d executable when the configuration names one.
#include <cstdint>
#include <string>
#include <vector>

#include "ssl_gym/pool/port_pair.hpp"

namespace ssl::gym {

struct ServerCommand {
  enum class Kind { kStandin, kRcssserver3d };
  Kind kind = Kind::kStandin;
  std::string executable;  // empty: default_standin_executable() (the stand-in only)

  // Stand-in options (README, "What runs today"). rcssserver3d takes its sync mode, seed and
  // referee from its spark.rb / rcssserver3d.rb, not from the command line.
  bool sync = true;
  std::uint64_t seed = 0;
  bool referee = true;
  bool noise = true;
  bool ground_truth = false;
  std::string log_level = "info";

  std::vector<std::string> extra_args;  // appended as they are
};

// The ssl-standin this build made (a path fixed when the project is configured), or the one
// named by the SSL_STANDIN environment variable when that is set.
std::string default_standin_executable();

// The executable that `command` runs.
std::string resolve_executable(const ServerCommand& command);

// argv[1..] for one server on `ports`. Both servers take --agent-port and --server-port
// (protocol.md 1).
std::vector<std::string> server_arguments(const ServerCommand& command, PortPair ports);

}  // namespace ssl::gym
