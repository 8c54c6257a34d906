#pragma once
// N simulator servers for N concurrent matches, each on its own loopback port pair, watched and
// replaced when they die or hang. Every server the pool starts is stopped and reaped by the
// pool (destruction, stop()), by the process's exit, or by SIGINT/SIGTERM/SIGHUP (the
// termination guard); the kernel kills them if the trainer itself is SIGKILLed. See README.md.
#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/expected.hpp"
#include "ssl_gym/pool/pool_error.hpp"
#include "ssl_gym/pool/port_pair.hpp"
#include "ssl_gym/pool/server_command.hpp"

namespace ssl::gym {

struct PoolConfig {
  int size = 1;
  ServerCommand command;
  std::chrono::milliseconds ready_timeout{10000};  // spawn to both ports accepting
  int port_attempts = 3;
  // A server nobody is stepping (no agents, or not in sync mode) runs on its own and must send
  // monitor updates; one that is silent this long is hung. The stand-in sends one every 40 ms.
  std::chrono::milliseconds liveness_timeout{1500};
  std::string log_dir;      // the servers' output; empty: a fresh directory, removed at stop()
  bool guard_signals = true;  // hold the TerminationGuard while the pool lives
};

enum class ServerHealth {
  kHealthy,
  kExited,   // the process is gone (crash, kill -9, quit); it has been reaped
  kHung,     // alive but not advancing: a step missed its deadline, or the monitor went silent
  kStopped,  // the pool was stopped
};
std::string_view health_name(ServerHealth health);

struct ServerStatus {
  ServerHealth health = ServerHealth::kHealthy;
  std::string reason;  // what was seen; empty while healthy
};

class ServerPool {
 public:
  // Starts every server and waits until each is ready. All or nothing: on an error the servers
  // already started are stopped.
  static core::Expected<ServerPool, PoolError> start(PoolConfig config);

  ServerPool(ServerPool&&) noexcept;
  ServerPool& operator=(ServerPool&&) noexcept;
  ~ServerPool();

  int size() const;
  PortPair ports(int i) const;
  pid_t pid(int i) const;
  const std::string& log_path(int i) const;
  // The last verdict of check(i). Unhealthy verdicts stick until restart(i): an episode that
  // saw its server stall is broken even if the server comes back.
  const ServerStatus& status(int i) const;

  // Looks at server i now: has it exited, has an armed step deadline passed, has a free-running
  // server's monitor stream stopped. Cheap (non-blocking); the match environment calls it when a
  // step fails or times out, a supervisor calls check_all() periodically.
  const ServerStatus& check(int i);
  std::vector<int> check_all();  // the indices found unhealthy

  // The per-step watchdog. A match environment arms it before it sends a step's actions and
  // disarms it when every agent has its next percept; a check after the deadline finds the
  // server hung. Arming again moves the deadline.
  void expect_progress(int i, std::chrono::milliseconds within);
  void progress_made(int i);
  // A sync-mode server with agents connected advances only when they all send (syn), so between
  // steps (while the learner computes) its silence is no fault: while driven, only the step
  // watchdog judges it. A restarted server is not driven.
  void set_step_driven(int i, bool driven);

  // Kills server i (SIGKILL to its process group, reaped), starts a new one on new free ports
  // and counts the restart. The other servers are not touched. On an error slot i holds no
  // server and reports kExited until a later restart succeeds.
  core::Expected<core::Ok, PoolError> restart(int i);
  int restarts(int i) const;
  int restarts() const;
  // Spawn to ready of the server now in slot i.
  std::chrono::steady_clock::duration start_time(int i) const;

  // Stops and reaps every server. Idempotent; the destructor calls it.
  void stop();

 private:
  struct State;
  explicit ServerPool(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace ssl::gym
