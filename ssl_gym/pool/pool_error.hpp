#pragma once
// Why the pool could not give a server. Every failure to start or restart a server is one of
// these values; nothing in the pool aborts the trainer.
#include <string>

namespace ssl::gym {

struct PoolError {
  enum class Kind {
    kConfig,       // no executable at the path, or a bad pool size
    kSpawn,        // fork or exec failed
    kExitedEarly,  // the server died before it was ready (status and stderr tail in message)
    kNotReady,     // it lived but did not accept connections before the deadline
    kTerminating,  // the process is stopping on SIGINT/SIGTERM; no new server is started
    kSystem,       // any other system call failure
  };
  Kind kind = Kind::kSystem;
  std::string message;
};

}  // namespace ssl::gym
