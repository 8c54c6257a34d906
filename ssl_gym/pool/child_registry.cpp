#include "ssl_gym/pool/child_registry.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>

namespace ssl::gym {
namespace {

// A normal exit (return from main, std::exit) must not leave servers behind either.
void kill_children_at_exit() { ChildRegistry::instance().terminate_all(); }

}  // namespace

ChildRegistry& ChildRegistry::instance() {
  static ChildRegistry* registry = [] {
    auto* r = new ChildRegistry();  // never deleted: see the header
    std::atexit(kill_children_at_exit);
    return r;
  }();
  return *registry;
}

pid_t ChildRegistry::spawn(const std::function<pid_t()>& spawn) {
  std::lock_guard lock(mutex_);
  if (terminating_) return -1;
  const pid_t pid = spawn();
  if (pid > 0) children_.push_back(pid);
  return pid;
}

void ChildRegistry::kill_and_reap_locked(pid_t pid, int* status) {
  // The group first: the leader may already be a zombie while the rest of its group lives.
  ::kill(-pid, SIGKILL);
  ::kill(pid, SIGKILL);
  int s = 0;
  while (::waitpid(pid, &s, 0) < 0 && errno == EINTR) {
  }
  if (status != nullptr) *status = s;
  children_.erase(std::remove(children_.begin(), children_.end(), pid), children_.end());
}

std::optional<int> ChildRegistry::kill_and_reap(pid_t pid) {
  std::lock_guard lock(mutex_);
  if (std::find(children_.begin(), children_.end(), pid) == children_.end()) return std::nullopt;
  int status = 0;
  kill_and_reap_locked(pid, &status);
  return status;
}

std::optional<int> ChildRegistry::reap_if_exited(pid_t pid) {
  std::lock_guard lock(mutex_);
  if (std::find(children_.begin(), children_.end(), pid) == children_.end()) return std::nullopt;
  // WNOWAIT: look without reaping, so the PID (and with it the PGID) stays ours until the rest
  // of the group has been killed.
  siginfo_t info{};
  if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid == 0) {
    return std::nullopt;
  }
  int status = 0;
  kill_and_reap_locked(pid, &status);
  return status;
}

void ChildRegistry::terminate_all() {
  std::lock_guard lock(mutex_);
  terminating_ = true;
  while (!children_.empty()) kill_and_reap_locked(children_.back(), nullptr);
}

bool ChildRegistry::terminating() const {
  std::lock_guard lock(mutex_);
  return terminating_;
}

bool ChildRegistry::contains(pid_t pid) const {
  std::lock_guard lock(mutex_);
  return std::find(children_.begin(), children_.end(), pid) != children_.end();
}

std::vector<pid_t> ChildRegistry::pids() const {
  std::lock_guard lock(mutex_);
  return children_;
}

}  // namespace ssl::gym
