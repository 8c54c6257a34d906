#include "ssl_gym/pool/server_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <thread>

#include "core/logging/logging.hpp"
#include "ssl_gym/pool/child_registry.hpp"

extern char** environ;

namespace ssl::gym {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

PoolError error(PoolError::Kind kind, std::string message) { return PoolError{kind, std::move(message)}; }

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

bool is_executable_file(const std::string& path) {
  struct stat st{};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// A name without a slash is looked up in PATH, as a shell would, so that "rcssserver3d" works
// when it is installed.
std::optional<std::string> find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos) {
    if (is_executable_file(name)) return name;
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::string_view dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const auto colon = dirs.find(':');
    const std::string dir(dirs.substr(0, colon));
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (is_executable_file(candidate)) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    dirs.remove_prefix(colon + 1);
  }
}

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

std::string read_tail(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  const std::size_t from = size > max_bytes ? size - max_bytes : 0;
  in.seekg(static_cast<std::streamoff>(from));
  std::string tail(size - from, '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  return tail;
}

// Forks and execs `path`; returns the PID once exec has succeeded. Everything the child needs is
// prepared before fork, because between fork and exec a child of a threaded process may call
// only async-signal-safe functions.
core::Expected<pid_t, PoolError> spawn(const std::string& path, const std::vector<std::string>& args,
                                       const std::string& log_path) {
  Fd log(::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (log.get() < 0) return core::Unexpected{error(PoolError::Kind::kSystem, errno_text(("open " + log_path).c_str()))};
  Fd devnull(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  if (devnull.get() < 0) return core::Unexpected{error(PoolError::Kind::kSystem, errno_text("open /dev/null"))};
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return core::Unexpected{error(PoolError::Kind::kSystem, errno_text("pipe2"))};
  Fd exec_read(fds[0]);
  Fd exec_write(fds[1]);

  std::vector<std::string> argv_storage;
  argv_storage.push_back(path);
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();

  int fork_errno = 0;
  const pid_t pid = ChildRegistry::instance().spawn([&]() -> pid_t {
    const pid_t p = ::fork();
    if (p == 0) {
      // Its own group, so that one kill(-pgid) takes the server and anything it starts, and a
      // Ctrl-C at the terminal reaches the trainer alone (which then stops the servers).
      ::setpgid(0, 0);
      // A trainer killed by SIGKILL cannot clean up; the kernel then kills the server. The
      // death that counts is that of the thread which forked (prctl(2)).
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      struct sigaction dfl{};
      dfl.sa_handler = SIG_DFL;
      for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGCHLD}) ::sigaction(s, &dfl, nullptr);
      ::dup2(devnull.get(), STDIN_FILENO);
      ::dup2(log.get(), STDOUT_FILENO);
      ::dup2(log.get(), STDERR_FILENO);
      ::execve(argv[0], argv.data(), environ);
      const int e = errno;
      [[maybe_unused]] auto n = ::write(exec_write.get(), &e, sizeof e);
      ::_exit(127);
    }
    if (p < 0) fork_errno = errno;
    return p;
  });
  if (pid < 0) {
    if (ChildRegistry::instance().terminating()) {
      return core::Unexpected{error(PoolError::Kind::kTerminating, "not starting a server: the process is stopping")};
    }
    errno = fork_errno;
    return core::Unexpected{error(PoolError::Kind::kSpawn, errno_text("fork"))};
  }
  // Also here: whichever of parent and child runs first, the group exists before anyone
  // signals it.
  ::setpgid(pid, pid);
  exec_write.reset();

  // The pipe closes on a successful exec (O_CLOEXEC) or carries the errno of a failed one.
  int exec_errno = 0;
  ssize_t n = 0;
  do {
    n = ::read(exec_read.get(), &exec_errno, sizeof exec_errno);
  } while (n < 0 && errno == EINTR);
  if (n == static_cast<ssize_t>(sizeof exec_errno)) {
    ChildRegistry::instance().kill_and_reap(pid);
    return core::Unexpected{
        error(PoolError::Kind::kSpawn, "cannot run " + path + ": " + std::strerror(exec_errno))};
  }
  return pid;
}

}  // namespace

std::string describe_wait_status(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    const char* abbrev = ::sigabbrev_np(s);
    return std::string("killed by ") + (abbrev != nullptr ? std::string("SIG") + abbrev : std::to_string(s)) + " (" +
           ::strsignal(s) + ")";
  }
  return "wait status " + std::to_string(status);
}

core::Expected<ServerProcess, PoolError> ServerProcess::start(const ServerCommand& command,
                                                              const StartOptions& options) {
  auto log = core::logger("ssl_gym");
  const std::string requested = resolve_executable(command);
  const auto path = find_executable(requested);
  if (!path) {
    return core::Unexpected{error(PoolError::Kind::kConfig, "no executable server at '" + requested + "'")};
  }
  const int attempts = std::max(1, options.port_attempts);
  for (int attempt = 1;; ++attempt) {
    auto ports = find_free_ports();
    if (!ports) return core::Unexpected{ports.error()};
    const auto spawned_at = Clock::now();
    auto pid = spawn(*path, server_arguments(command, *ports), options.log_path);
    if (!pid) return core::Unexpected{pid.error()};

    ServerProcess p;
    p.pid_ = *pid;
    p.ports_ = *ports;
    p.log_path_ = options.log_path;
    const auto deadline = spawned_at + options.ready_timeout;
    for (;;) {
      if (auto status = p.poll_exit()) {
        const std::string tail = p.log_tail();
        if (attempt < attempts && tail.find("already in use") != std::string::npos) {
          log->info("ports {}/{} were taken before the server bound them; trying others", ports->agent,
                    ports->monitor);
          break;
        }
        return core::Unexpected{error(PoolError::Kind::kExitedEarly,
                                      *path + " " + describe_wait_status(*status) + " before it was ready (ports " +
                                          std::to_string(ports->agent) + "/" + std::to_string(ports->monitor) +
                                          "); its output ends with:\n" + tail)};
      }
      if (accepts_connections(ports->agent) && accepts_connections(ports->monitor)) {
        p.start_time_ = Clock::now() - spawned_at;
        log->debug("server {} ready on ports {}/{} in {} ms", p.pid_, ports->agent, ports->monitor,
                   std::chrono::duration_cast<std::chrono::milliseconds>(p.start_time_).count());
        return p;
      }
      if (Clock::now() > deadline) {
        p.stop();
        return core::Unexpected{error(
            PoolError::Kind::kNotReady,
            *path + " did not accept connections on ports " + std::to_string(ports->agent) + "/" +
                std::to_string(ports->monitor) + " within " + std::to_string(options.ready_timeout.count()) +
                " ms; its output ends with:\n" + p.log_tail())};
      }
      std::this_thread::sleep_for(5ms);
    }
  }
}

ServerProcess::ServerProcess(ServerProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      ports_(other.ports_),
      log_path_(std::move(other.log_path_)),
      exit_status_(other.exit_status_),
      start_time_(other.start_time_) {}

ServerProcess& ServerProcess::operator=(ServerProcess&& other) noexcept {
  if (this != &other) {
    stop();
    pid_ = std::exchange(other.pid_, -1);
    ports_ = other.ports_;
    log_path_ = std::move(other.log_path_);
    exit_status_ = other.exit_status_;
    start_time_ = other.start_time_;
  }
  return *this;
}

ServerProcess::~ServerProcess() { stop(); }

std::optional<int> ServerProcess::poll_exit() {
  if (exit_status_ || pid_ <= 0) return exit_status_;
  auto& registry = ChildRegistry::instance();
  exit_status_ = registry.reap_if_exited(pid_);
  // Reaped by a termination signal (ChildRegistry::terminate_all) behind our back.
  if (!exit_status_ && !registry.contains(pid_)) exit_status_ = W_EXITCODE(0, SIGKILL);
  return exit_status_;
}

void ServerProcess::stop() {
  if (pid_ <= 0 || exit_status_) return;
  // Nothing when a termination signal already reaped it.
  if (auto status = ChildRegistry::instance().kill_and_reap(pid_)) {
    exit_status_ = status;
  } else {
    exit_status_ = W_EXITCODE(0, SIGKILL);
  }
}

std::string ServerProcess::log_tail(std::size_t max_bytes) const { return read_tail(log_path_, max_bytes); }

}  // namespace ssl::gym
