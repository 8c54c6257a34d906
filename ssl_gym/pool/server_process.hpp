#pragma once
// One simulator server as a child process: started on a free loopback port pair in its own
// process group, ready once both ports accept connections, stopped by SIGKILL to the group and
// reaped. Its stdout and stderr go to a log file (a pipe nobody drains would stall a server
// that logs a lot), whose tail explains an early death.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "core/expected.hpp"
#include "ssl_gym/pool/pool_error.hpp"
#include "ssl_gym/pool/port_pair.hpp"
#include "ssl_gym/pool/server_command.hpp"

namespace ssl::gym {

struct StartOptions {
  std::string log_path;                         // the server's stdout + stderr
  std::chrono::milliseconds ready_timeout{10000};
  int port_attempts = 3;                        // a port taken by someone else: try a new pair
};

// "exited with status 1", "killed by SIGSEGV (Segmentation fault)".
std::string describe_wait_status(int status);

class ServerProcess {
 public:
  // Starts a server and waits until it is ready. On failure nothing is left running.
  static core::Expected<ServerProcess, PoolError> start(const ServerCommand& command, const StartOptions& options);

  ServerProcess(ServerProcess&& other) noexcept;
  ServerProcess& operator=(ServerProcess&& other) noexcept;
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;
  ~ServerProcess();

  pid_t pid() const { return pid_; }
  PortPair ports() const { return ports_; }
  const std::string& log_path() const { return log_path_; }
  // Spawn to ready, for the figures.
  std::chrono::steady_clock::duration start_time() const { return start_time_; }

  // The wait status once the server has exited (it is then reaped); nothing while it runs or
  // is stopped by a signal.
  std::optional<int> poll_exit();
  std::optional<int> exit_status() const { return exit_status_; }
  bool running() const { return pid_ > 0 && !exit_status_; }

  // SIGKILL to the process group, then reap. Idempotent.
  void stop();

  // The last `max_bytes` of the server's log.
  std::string log_tail(std::size_t max_bytes = 2000) const;

 private:
  ServerProcess() = default;

  pid_t pid_ = -1;
  PortPair ports_;
  std::string log_path_;
  std::optional<int> exit_status_;
  std::chrono::steady_clock::duration start_time_{};
};

}  // namespace ssl::gym
