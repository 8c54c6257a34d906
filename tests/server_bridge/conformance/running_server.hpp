#pragma once
// An ssl-standin server on free loopback ports, run in a thread for the test's lifetime.
#include <atomic>
#include <memory>
#include <thread>

#include "server_bridge/standin/server/standin_server.hpp"

namespace ssl::standin::testing {

class RunningServer {
 public:
  explicit RunningServer(ServerOptions server = sync_options(), SimulationOptions sim = {}) {
    server.agent_port = 0;
    server.monitor_port = 0;
    server_ = std::make_unique<StandinServer>(server, sim);
    thread_ = std::thread([this] { server_->run(stop_); });
  }
  ~RunningServer() {
    stop_ = true;
    thread_.join();
  }
  static ServerOptions sync_options() {
    ServerOptions o;
    o.sync = true;
    o.real_time = false;
    return o;
  }
  std::uint16_t agent_port() const { return server_->agent_port(); }
  std::uint16_t monitor_port() const { return server_->monitor_port(); }

 private:
  std::unique_ptr<StandinServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ssl::standin::testing
