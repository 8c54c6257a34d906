#pragma once
// Stops every server of the process (ChildRegistry) when SIGINT, SIGTERM or SIGHUP arrives,
// then lets the signal do what it did before: terminate the process by default, or run the
// program's own handler (a trainer that saves a checkpoint on Ctrl-C still can).
//
// The handler only writes the signal number to a pipe; a thread reads it and does the work, so
// nothing that is not async-signal-safe runs in signal context. A signal that was ignored when
// the guard was installed (nohup) stays ignored. SIGKILL cannot be caught: for that the
// children die through PR_SET_PDEATHSIG (server_process.cpp).
#include <memory>

namespace ssl::gym {

class TerminationGuard {
 public:
  // The guard of this process, installed while at least one holder keeps it.
  static std::shared_ptr<TerminationGuard> acquire();

  ~TerminationGuard();
  TerminationGuard(const TerminationGuard&) = delete;
  TerminationGuard& operator=(const TerminationGuard&) = delete;

 private:
  TerminationGuard() = default;
};

}  // namespace ssl::gym
