#include "ssl_gym/pool/server_command.hpp"

#include <cstdlib>

namespace ssl::gym {

std::string default_standin_executable() {
  if (const char* path = std::getenv("SSL_STANDIN"); path != nullptr && *path != '\0') return path;
  return SSL_STANDIN_EXECUTABLE;
}

std::string resolve_executable(const ServerCommand& command) {
  if (!command.executable.empty()) return command.executable;
  return command.kind == ServerCommand::Kind::kStandin ? default_standin_executable() : "rcssserver3d";
}

std::vector<std::string> server_arguments(const ServerCommand& command, PortPair ports) {
  std::vector<std::string> args{"--agent-port", std::to_string(ports.agent), "--server-port",
                                std::to_string(ports.monitor)};
  if (command.kind == ServerCommand::Kind::kStandin) {
    if (command.sync) args.emplace_back("--sync");
    args.insert(args.end(), {"--seed", std::to_string(command.seed), "--referee", command.referee ? "full" : "off",
                             "--noise", command.noise ? "on" : "off", "--log-level", command.log_level});
    if (command.ground_truth) args.emplace_back("--ground-truth");
  }
  args.insert(args.end(), command.extra_args.begin(), command.extra_args.end());
  return args;
}

}  // namespace ssl::gym
