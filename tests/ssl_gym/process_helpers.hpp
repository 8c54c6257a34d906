#pragma once
// What the pool tests ask of the operating system: is a process gone, and a program run as a
// child with its stdout readable.
#include <fcntl.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace ssl::gym::testing {

// No such process at all (reaped, not even a zombie).
inline bool process_gone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

// Gone, or a zombie that its new parent has yet to reap: it runs no more either way.
inline bool process_dead(pid_t pid) {
  if (process_gone(pid)) return true;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'Z';
}

template <class Pred>
bool eventually(Pred pred, std::chrono::milliseconds within) {
  const auto deadline = std::chrono::steady_clock::now() + within;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// A program run as our child, its stdout on a pipe.
struct Child {
  pid_t pid = -1;
  int out = -1;

  static Child run(const std::vector<std::string>& argv) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return {};
    std::vector<std::string> storage = argv;
    std::vector<char*> args;
    for (auto& a : storage) args.push_back(a.data());
    args.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    return {pid, fds[0]};
  }

  // Lines until one equals `last` (not included) or the pipe closes.
  std::vector<std::string> read_lines_until(const std::string& last) {
    std::vector<std::string> lines;
    std::string current;
    char c = 0;
    while (::read(out, &c, 1) == 1) {
      if (c != '\n') {
        current += c;
        continue;
      }
      if (current == last) break;
      lines.push_back(current);
      current.clear();
    }
    return lines;
  }

  int wait() {
    int status = 0;
    ::waitpid(pid, &status, 0);
    ::close(out);
    return status;
  }
};

}  // namespace ssl::gym::testing
