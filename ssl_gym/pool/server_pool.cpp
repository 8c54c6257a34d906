#include "ssl_gym/pool/server_pool.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>

#include "core/logging/logging.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "ssl_gym/pool/server_process.hpp"
#include "ssl_gym/pool/termination_guard.hpp"

namespace ssl::gym {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::shared_ptr<spdlog::logger> log() { return core::logger("ssl_gym"); }

long long ms(Clock::duration d) { return std::chrono::duration_cast<std::chrono::milliseconds>(d).count(); }

}  // namespace

std::string_view health_name(ServerHealth health) {
  switch (health) {
    case ServerHealth::kHealthy: return "healthy";
    case ServerHealth::kExited: return "exited";
    case ServerHealth::kHung: return "hung";
    case ServerHealth::kStopped: return "stopped";
  }
  return "?";
}

struct ServerPool::State {
  struct Slot {
    std::optional<ServerProcess> process;
    std::optional<server_bridge::MonitorClient> monitor;
    Clock::time_point last_update{};
    std::optional<Clock::time_point> deadline;
    std::chrono::milliseconds armed_for{0};
    bool driven = false;
    int restarts = 0;
    int generation = 0;
    ServerStatus status;
  };

  PoolConfig config;
  std::string log_dir;
  bool owns_log_dir = false;
  std::shared_ptr<TerminationGuard> guard;
  std::vector<Slot> slots;
  bool stopped = false;

  std::string log_path_for(int i, int generation) const {
    return log_dir + "/server-" + std::to_string(i) + "-" + std::to_string(generation) + ".log";
  }

  // A server process and a monitor connection to it, or why not.
  core::Expected<core::Ok, PoolError> launch(int i) {
    Slot& slot = slots[static_cast<std::size_t>(i)];
    StartOptions options;
    options.log_path = log_path_for(i, slot.generation);
    options.ready_timeout = config.ready_timeout;
    options.port_attempts = config.port_attempts;
    auto process = ServerProcess::start(config.command, options);
    if (!process) return core::Unexpected{process.error()};

    server_bridge::MonitorOptions monitor;
    monitor.connect.port = process->ports().monitor;
    monitor.connect.attempts = 3;
    monitor.connect.retry_delay = 50ms;
    monitor.receive_timeout = config.ready_timeout;
    auto client = server_bridge::MonitorClient::open(monitor);
    if (!client) {
      return core::Unexpected{PoolError{PoolError::Kind::kNotReady,
                                        "server " + std::to_string(i) + " (pid " + std::to_string(process->pid()) +
                                            "): no monitor header: " + client.error().message}};
    }
    slot.process.emplace(std::move(*process));
    slot.monitor.emplace(std::move(*client));
    slot.last_update = Clock::now();
    slot.deadline.reset();
    slot.driven = false;
    slot.status = {};
    log()->info("server {} (pid {}) ready on ports {}/{} in {} ms", i, slot.process->pid(),
                slot.process->ports().agent, slot.process->ports().monitor, ms(slot.process->start_time()));
    return core::Ok{};
  }

  void mark(Slot& slot, int i, ServerHealth health, std::string reason) {
    slot.status = {health, std::move(reason)};
    const std::string tail = slot.process ? slot.process->log_tail(600) : std::string();
    log()->warn("server {}: {} ({}){}{}", i, health_name(health), slot.status.reason,
                tail.empty() ? "" : "; its output ends with:\n", tail);
  }

  void stop_slot(Slot& slot) {
    slot.monitor.reset();
    if (slot.process) slot.process->stop();
  }
};

ServerPool::ServerPool(std::unique_ptr<State> state) : state_(std::move(state)) {}
ServerPool::ServerPool(ServerPool&&) noexcept = default;
ServerPool& ServerPool::operator=(ServerPool&& other) noexcept {
  if (this != &other) {
    stop();
    state_ = std::move(other.state_);
  }
  return *this;
}
ServerPool::~ServerPool() { stop(); }

core::Expected<ServerPool, PoolError> ServerPool::start(PoolConfig config) {
  if (config.size < 1) {
    return core::Unexpected{PoolError{PoolError::Kind::kConfig, "a pool needs at least one server"}};
  }
  auto state = std::make_unique<State>();
  state->config = std::move(config);
  if (state->config.guard_signals) state->guard = TerminationGuard::acquire();
  if (state->config.log_dir.empty()) {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/ssl-gym-pool-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      return core::Unexpected{PoolError{PoolError::Kind::kSystem, "cannot create a log directory from " + pattern}};
    }
    state->log_dir = pattern;
    state->owns_log_dir = true;
  } else {
    std::error_code ec;
    std::filesystem::create_directories(state->config.log_dir, ec);
    state->log_dir = state->config.log_dir;
  }
  state->slots.resize(static_cast<std::size_t>(state->config.size));
  ServerPool pool(std::move(state));
  for (int i = 0; i < pool.size(); ++i) {
    if (auto ok = pool.state_->launch(i); !ok) {
      pool.stop();
      return core::Unexpected{PoolError{ok.error().kind, "server " + std::to_string(i) + ": " + ok.error().message}};
    }
  }
  return pool;
}

int ServerPool::size() const { return state_ ? static_cast<int>(state_->slots.size()) : 0; }

PortPair ServerPool::ports(int i) const {
  const auto& slot = state_->slots.at(static_cast<std::size_t>(i));
  return slot.process ? slot.process->ports() : PortPair{};
}

pid_t ServerPool::pid(int i) const {
  const auto& slot = state_->slots.at(static_cast<std::size_t>(i));
  return slot.process ? slot.process->pid() : -1;
}

const std::string& ServerPool::log_path(int i) const {
  static const std::string kNone;
  const auto& slot = state_->slots.at(static_cast<std::size_t>(i));
  return slot.process ? slot.process->log_path() : kNone;
}

const ServerStatus& ServerPool::status(int i) const { return state_->slots.at(static_cast<std::size_t>(i)).status; }

const ServerStatus& ServerPool::check(int i) {
  auto& slot = state_->slots.at(static_cast<std::size_t>(i));
  if (slot.status.health != ServerHealth::kHealthy) return slot.status;
  if (!slot.process) {
    slot.status = {ServerHealth::kExited, "no server"};
    return slot.status;
  }
  if (auto exit = slot.process->poll_exit()) {
    state_->mark(slot, i, ServerHealth::kExited,
                 "pid " + std::to_string(slot.process->pid()) + " " + describe_wait_status(*exit));
    slot.monitor.reset();
    return slot.status;
  }
  // Drain the monitor connection whenever we look: the stand-in cuts off a monitor that stops
  // reading (8 MB queued), and what has arrived since the last look is the evidence of life.
  if (slot.monitor) {
    auto got = slot.monitor->poll();
    if (got && *got) slot.last_update = Clock::now();
    if (!got && got.error().kind == server_bridge::NetError::Kind::kClosed) {
      // A live process that closed the monitor connection is not advancing as far as we can
      // tell; one more look at the process first, since a dying server closes it too.
      if (auto exit = slot.process->poll_exit()) {
        state_->mark(slot, i, ServerHealth::kExited,
                     "pid " + std::to_string(slot.process->pid()) + " " + describe_wait_status(*exit));
      } else {
        state_->mark(slot, i, ServerHealth::kHung, "it closed the monitor connection");
      }
      slot.monitor.reset();
      return slot.status;
    }
  }
  const auto now = Clock::now();
  if (slot.deadline && now > *slot.deadline) {
    state_->mark(slot, i, ServerHealth::kHung,
                 "a step did not complete within " + std::to_string(slot.armed_for.count()) + " ms");
  } else if (!slot.driven && now - slot.last_update > state_->config.liveness_timeout) {
    state_->mark(slot, i, ServerHealth::kHung,
                 "no monitor update for " + std::to_string(ms(now - slot.last_update)) + " ms");
  }
  return slot.status;
}

std::vector<int> ServerPool::check_all() {
  std::vector<int> unhealthy;
  for (int i = 0; i < size(); ++i) {
    if (check(i).health != ServerHealth::kHealthy) unhealthy.push_back(i);
  }
  return unhealthy;
}

void ServerPool::expect_progress(int i, std::chrono::milliseconds within) {
  auto& slot = state_->slots.at(static_cast<std::size_t>(i));
  slot.deadline = Clock::now() + within;
  slot.armed_for = within;
}

void ServerPool::progress_made(int i) { state_->slots.at(static_cast<std::size_t>(i)).deadline.reset(); }

void ServerPool::set_step_driven(int i, bool driven) {
  auto& slot = state_->slots.at(static_cast<std::size_t>(i));
  slot.driven = driven;
  // Coming back to free-running: its silence is counted from now, not from the last update
  // seen before the driver took over.
  if (!driven) slot.last_update = Clock::now();
}

core::Expected<core::Ok, PoolError> ServerPool::restart(int i) {
  if (!state_ || state_->stopped) return core::Unexpected{PoolError{PoolError::Kind::kConfig, "the pool is stopped"}};
  auto& slot = state_->slots.at(static_cast<std::size_t>(i));
  const pid_t old_pid = slot.process ? slot.process->pid() : -1;
  const PortPair old_ports = slot.process ? slot.process->ports() : PortPair{};
  state_->stop_slot(slot);
  slot.process.reset();
  ++slot.generation;
  auto ok = state_->launch(i);
  if (!ok) {
    slot.status = {ServerHealth::kExited, "restart failed: " + ok.error().message};
    log()->error("server {}: restart failed: {}", i, ok.error().message);
    return core::Unexpected{PoolError{ok.error().kind, "server " + std::to_string(i) + ": " + ok.error().message}};
  }
  ++slot.restarts;
  log()->warn("server {} restarted (restart {}): pid {} on ports {}/{} replaces pid {} on {}/{}", i, slot.restarts,
              slot.process->pid(), slot.process->ports().agent, slot.process->ports().monitor, old_pid,
              old_ports.agent, old_ports.monitor);
  return core::Ok{};
}

int ServerPool::restarts(int i) const { return state_->slots.at(static_cast<std::size_t>(i)).restarts; }

int ServerPool::restarts() const {
  int total = 0;
  if (state_) {
    for (const auto& slot : state_->slots) total += slot.restarts;
  }
  return total;
}

std::chrono::steady_clock::duration ServerPool::start_time(int i) const {
  const auto& slot = state_->slots.at(static_cast<std::size_t>(i));
  return slot.process ? slot.process->start_time() : Clock::duration{};
}

void ServerPool::stop() {
  if (!state_ || state_->stopped) return;
  state_->stopped = true;
  for (auto& slot : state_->slots) {
    state_->stop_slot(slot);
    slot.status = {ServerHealth::kStopped, "the pool was stopped"};
  }
  if (state_->owns_log_dir) {
    std::error_code ec;
    std::filesystem::remove_all(state_->log_dir, ec);
  }
  state_->guard.reset();
}

}  // namespace ssl::gym
