#include "ssl_gym/pool/termination_guard.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <mutex>
#include <thread>

#include "core/logging/logging.hpp"
#include "ssl_gym/pool/child_registry.hpp"

namespace ssl::gym {
namespace {

constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};
constexpr unsigned char kQuit = 0;

// The write end of the pipe, for the handler; -1 while no guard is installed.
volatile sig_atomic_t g_pipe_write = -1;

// Installing and removing a guard are serialised, so a guard being removed never restores its
// handlers over those of the one that replaces it.
std::mutex g_install_mutex;

extern "C" void on_termination_signal(int signo) {
  const int saved = errno;
  const auto byte = static_cast<unsigned char>(signo);
  if (g_pipe_write >= 0) [[maybe_unused]] auto n = ::write(g_pipe_write, &byte, 1);
  errno = saved;
}

// One installation: the pipe, the handlers it replaced, the thread that does the work.
struct Installation {
  int pipe_read = -1;
  int pipe_write = -1;
  std::array<struct sigaction, kSignals.size()> previous{};
  std::array<bool, kSignals.size()> installed{};
  std::thread watcher;

  void watch() {
    for (;;) {
      unsigned char byte = kQuit;
      const ssize_t n = ::read(pipe_read, &byte, 1);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0 || byte == kQuit) return;
      const int signo = byte;
      core::logger("ssl_gym")->warn("signal {}: stopping every server", signo);
      ChildRegistry::instance().terminate_all();
      for (std::size_t k = 0; k < kSignals.size(); ++k) {
        if (kSignals[k] != signo || !installed[k]) continue;
        const struct sigaction& prev = previous[k];
        if ((prev.sa_flags & SA_SIGINFO) != 0 && prev.sa_sigaction != nullptr) {
          prev.sa_sigaction(signo, nullptr, nullptr);
        } else if (prev.sa_handler != SIG_DFL && prev.sa_handler != SIG_IGN) {
          prev.sa_handler(signo);
        } else {
          // The default action, as if we had never been there: the process ends by this signal.
          ::sigaction(signo, &prev, nullptr);
          sigset_t set;
          sigemptyset(&set);
          sigaddset(&set, signo);
          ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
          ::raise(signo);
        }
      }
    }
  }
};

// The installed guard and how many holders keep it, both under g_install_mutex.
Installation* g_installed = nullptr;
int g_holders = 0;

}  // namespace

std::shared_ptr<TerminationGuard> TerminationGuard::acquire() {
  std::lock_guard lock(g_install_mutex);
  if (g_installed == nullptr) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      core::logger("ssl_gym")->error("no termination guard: pipe2 failed");
      return nullptr;
    }
    auto* impl = new Installation();
    impl->pipe_read = fds[0];
    impl->pipe_write = fds[1];
    g_pipe_write = fds[1];
    for (std::size_t k = 0; k < kSignals.size(); ++k) {
      struct sigaction prev{};
      ::sigaction(kSignals[k], nullptr, &prev);
      impl->previous[k] = prev;
      if (prev.sa_handler == SIG_IGN) continue;
      struct sigaction action{};
      action.sa_handler = on_termination_signal;
      sigemptyset(&action.sa_mask);
      action.sa_flags = SA_RESTART;
      impl->installed[k] = ::sigaction(kSignals[k], &action, nullptr) == 0;
    }
    impl->watcher = std::thread([impl] { impl->watch(); });
    g_installed = impl;
  }
  ++g_holders;
  return std::shared_ptr<TerminationGuard>(new TerminationGuard());
}

TerminationGuard::~TerminationGuard() {
  std::lock_guard lock(g_install_mutex);
  if (--g_holders > 0 || g_installed == nullptr) return;
  std::unique_ptr<Installation> impl(g_installed);
  g_installed = nullptr;
  for (std::size_t k = 0; k < kSignals.size(); ++k) {
    if (impl->installed[k]) ::sigaction(kSignals[k], &impl->previous[k], nullptr);
  }
  [[maybe_unused]] auto n = ::write(impl->pipe_write, &kQuit, 1);
  impl->watcher.join();
  g_pipe_write = -1;
  ::close(impl->pipe_write);
  ::close(impl->pipe_read);
}

}  // namespace ssl::gym
