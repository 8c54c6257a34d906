#pragma once
// ssl-standin's network side: the agent port and the monitor port over Boost.Asio, one thread,
// driving a Simulation one cycle at a time in the real server's order (send, read until every
// agent has synced, sense, act, step). Bad clients are cut off with a log line; the others
// play on.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "server_bridge/standin/game/simulation.hpp"

namespace ssl::standin {

struct ServerOptions {
  std::string bind_address = "127.0.0.1";  // the real server binds every interface; we do not
  std::uint16_t agent_port = 3100;          // 0: any free port (see agent_port())
  std::uint16_t monitor_port = 3200;
  bool sync = false;       // wait for every agent's (syn) before each step
  bool real_time = true;   // pace cycles to 20 ms of wall time
  bool quit_at_game_over = false;
  std::size_t max_agent_frame_bytes = 64 * 1024;
  std::size_t max_client_backlog_bytes = 8u << 20;  // a client that stops reading is cut off here
  std::chrono::milliseconds silent_client_timeout{10000};  // connected but never sent a byte
  std::chrono::milliseconds sync_timeout{30000};            // an agent that stops sending (syn)
};

class StandinServer {
 public:
  StandinServer(ServerOptions server, SimulationOptions simulation);
  ~StandinServer();

  std::uint16_t agent_port() const;
  std::uint16_t monitor_port() const;

  // Runs cycles until `stop` is set, a trainer sends (killsim), or GameOver with
  // quit_at_game_over. `max_cycles` bounds the run (0: unbounded).
  void run(const std::atomic<bool>& stop, std::uint64_t max_cycles = 0);

  const Simulation& simulation() const;
  std::uint64_t cycles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssl::standin
