#pragma once
// Every server process this program has started and not yet reaped, process-wide. It is the one
// place that kills and reaps them, so that a pool, a termination signal and the program's exit
// never race on a PID: a PID is reaped under the registry's lock and forgotten in the same step,
// and therefore never signalled after the kernel may have reused it.
//
// Each child leads its own process group (PGID == PID); killing the group also takes anything the
// server itself started.
#include <sys/types.h>

#include <functional>
#include <mutex>
#include <optional>
#include <vector>

namespace ssl::gym {

class ChildRegistry {
 public:
  // The registry of this process. It is never destroyed (a pool with static storage may outlive
  // any other static); an exit handler kills whatever is still registered.
  static ChildRegistry& instance();

  // Runs `spawn` (which forks and returns the child's PID, or -1) with the registry locked and
  // records a positive result, so a termination signal never finds a child that is started but
  // unknown. Returns -1 without calling `spawn` once terminate_all() has run.
  pid_t spawn(const std::function<pid_t()>& spawn);

  // SIGKILLs the child's process group and reaps the child. Returns its wait status, or nothing
  // when it is not (or no longer) registered.
  std::optional<int> kill_and_reap(pid_t pid);

  // If the child has exited: kills what is left of its group, reaps it and returns its wait
  // status. A child that still runs (or is stopped) is left alone.
  std::optional<int> reap_if_exited(pid_t pid);

  // Kills and reaps every registered child and refuses new ones. Idempotent.
  void terminate_all();
  bool terminating() const;

  bool contains(pid_t pid) const;
  std::vector<pid_t> pids() const;

 private:
  ChildRegistry() = default;
  void kill_and_reap_locked(pid_t pid, int* status);

  mutable std::mutex mutex_;
  std::vector<pid_t> children_;
  bool terminating_ = false;
};

}  // namespace ssl::gym
