// A pool of stand-ins: connections to each, crash and hang detection, restarts that leave the
// other servers alone, and nothing left running once the pool stops.
#include "ssl_gym/pool/server_pool.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>

#include "process_helpers.hpp"
#include "server_bridge/net/agent_connection.hpp"
#include "server_bridge/net/monitor_client.hpp"
#include "ssl_gym/pool/child_registry.hpp"

namespace ssl::gym {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using testing::eventually;
using testing::process_gone;

ServerPool start_pool(int size) {
  PoolConfig config;
  config.size = size;
  auto pool = ServerPool::start(config);
  EXPECT_TRUE(pool) << pool.error().message;
  return std::move(*pool);
}

void expect_monitor_stream(std::uint16_t port) {
  server_bridge::MonitorOptions o;
  o.connect.port = port;
  auto monitor = server_bridge::MonitorClient::open(o);
  ASSERT_TRUE(monitor) << monitor.error().message;
  auto update = monitor->update();
  EXPECT_TRUE(update) << update.error().message;
}

void expect_agent_joins(std::uint16_t port) {
  server_bridge::AgentOptions o;
  o.connect.port = port;
  o.sync_mode = true;
  auto agent = server_bridge::AgentConnection::open(o);
  ASSERT_TRUE(agent) << agent.error().message;
  server_bridge::PerceptDecoder decoder;
  auto joined = server_bridge::handshake(*agent, {0, 0, "Pool", 5000ms}, decoder);
  ASSERT_TRUE(joined) << joined.error().message;
  EXPECT_EQ(joined->unum, 1);
}

TEST(ServerPool, ServersOnDistinctFreePortsAcceptAgentsAndMonitorsAndAllStop) {
  std::vector<pid_t> pids;
  {
    ServerPool pool = start_pool(2);
    ASSERT_EQ(pool.size(), 2);
    EXPECT_NE(pool.ports(0).agent, pool.ports(1).agent);
    EXPECT_NE(pool.ports(0).monitor, pool.ports(1).monitor);
    for (int i = 0; i < 2; ++i) {
      pids.push_back(pool.pid(i));
      expect_agent_joins(pool.ports(i).agent);
      expect_monitor_stream(pool.ports(i).monitor);
      EXPECT_EQ(pool.check(i).health, ServerHealth::kHealthy) << pool.check(i).reason;
    }
    pool.stop();
    for (pid_t pid : pids) EXPECT_TRUE(process_gone(pid)) << "server " << pid << " is still there";
    EXPECT_EQ(pool.check(0).health, ServerHealth::kStopped);
    pool.stop();  // idempotent; the destructor stops it once more
  }
  EXPECT_TRUE(ChildRegistry::instance().pids().empty());
}

TEST(ServerPool, DestructionStopsEveryServer) {
  std::vector<pid_t> pids;
  {
    ServerPool pool = start_pool(2);
    pids = {pool.pid(0), pool.pid(1)};
  }
  for (pid_t pid : pids) EXPECT_TRUE(process_gone(pid));
}

TEST(ServerPool, KilledServerIsDetectedAndRestartedOnNewPortsAloneAndCounted) {
  ServerPool pool = start_pool(2);
  const pid_t victim = pool.pid(0);
  const PortPair old_ports = pool.ports(0);
  const pid_t bystander = pool.pid(1);
  const PortPair bystander_ports = pool.ports(1);

  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  ASSERT_TRUE(eventually([&] { return pool.check(0).health != ServerHealth::kHealthy; }, 2000ms));
  EXPECT_EQ(pool.status(0).health, ServerHealth::kExited);
  EXPECT_NE(pool.status(0).reason.find("SIGKILL"), std::string::npos) << pool.status(0).reason;
  EXPECT_TRUE(process_gone(victim)) << "reaped when found dead";
  EXPECT_EQ(pool.check_all(), std::vector<int>{0});

  auto restarted = pool.restart(0);
  ASSERT_TRUE(restarted) << restarted.error().message;
  EXPECT_NE(pool.pid(0), victim);
  EXPECT_FALSE(pool.ports(0).agent == old_ports.agent && pool.ports(0).monitor == old_ports.monitor);
  EXPECT_EQ(pool.check(0).health, ServerHealth::kHealthy);
  expect_agent_joins(pool.ports(0).agent);
  EXPECT_EQ(pool.restarts(0), 1);
  EXPECT_EQ(pool.restarts(1), 0);
  EXPECT_EQ(pool.restarts(), 1);
  EXPECT_EQ(pool.pid(1), bystander);
  EXPECT_EQ(pool.ports(1).agent, bystander_ports.agent);
  EXPECT_EQ(pool.check(1).health, ServerHealth::kHealthy);
}

TEST(ServerPool, StoppedServerIsFoundHungWithinSecondsThenReplacedAndReaped) {
  PoolConfig config;
  config.size = 2;
  config.liveness_timeout = 1000ms;
  auto pool = ServerPool::start(config);
  ASSERT_TRUE(pool) << pool.error().message;
  const pid_t victim = pool->pid(0);

  ASSERT_EQ(::kill(victim, SIGSTOP), 0);
  const auto stopped_at = Clock::now();
  ASSERT_TRUE(eventually(
      [&] {
        pool->check(1);
        return pool->check(0).health != ServerHealth::kHealthy;
      },
      5000ms));
  const auto detection = Clock::now() - stopped_at;
  EXPECT_EQ(pool->status(0).health, ServerHealth::kHung);
  EXPECT_NE(pool->status(0).reason.find("no monitor update"), std::string::npos) << pool->status(0).reason;
  // The liveness timeout plus what was already in flight.
  EXPECT_LT(detection, 3000ms);
  EXPECT_GE(detection, 500ms) << "a server is not called hung long before its timeout";
  std::printf("[ figures  ] SIGSTOP detected after %lld ms (liveness timeout 1000 ms)\n",
              static_cast<long long>(std::chrono::duration_cast<std::chrono::milliseconds>(detection).count()));
  EXPECT_EQ(pool->check(1).health, ServerHealth::kHealthy);

  auto restarted = pool->restart(0);
  ASSERT_TRUE(restarted) << restarted.error().message;
  EXPECT_TRUE(process_gone(victim)) << "the stopped server was killed and reaped";
  EXPECT_EQ(pool->check(0).health, ServerHealth::kHealthy);
  EXPECT_EQ(pool->restarts(0), 1);
}

TEST(ServerPool, StepWatchdogMarksAServerHungWhenAStepMissesItsDeadline) {
  ServerPool pool = start_pool(1);
  pool.set_step_driven(0, true);

  pool.expect_progress(0, 300ms);
  pool.progress_made(0);
  std::this_thread::sleep_for(400ms);
  EXPECT_EQ(pool.check(0).health, ServerHealth::kHealthy) << "a completed step is no fault";

  // A driven server may be silent between steps (the learner computes)...
  ASSERT_EQ(::kill(pool.pid(0), SIGSTOP), 0);
  std::this_thread::sleep_for(2000ms);
  EXPECT_EQ(pool.check(0).health, ServerHealth::kHealthy) << pool.status(0).reason;
  // ...but not during one.
  pool.expect_progress(0, 200ms);
  EXPECT_EQ(pool.check(0).health, ServerHealth::kHealthy);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(pool.check(0).health, ServerHealth::kHung);
  EXPECT_NE(pool.status(0).reason.find("within 200 ms"), std::string::npos) << pool.status(0).reason;
  // The verdict sticks until the restart.
  pool.progress_made(0);
  EXPECT_EQ(pool.check(0).health, ServerHealth::kHung);
  const pid_t hung = pool.pid(0);
  ASSERT_TRUE(pool.restart(0));
  EXPECT_TRUE(process_gone(hung));
  EXPECT_EQ(pool.check(0).health, ServerHealth::kHealthy);
}

TEST(ServerPool, PoolThatCannotStartAllItsServersLeavesNoneRunning) {
  PoolConfig config;
  config.size = 2;
  config.command.kind = ServerCommand::Kind::kRcssserver3d;
  config.command.executable = "/nonexistent/rcssserver3d";
  auto pool = ServerPool::start(config);
  ASSERT_FALSE(pool);
  EXPECT_EQ(pool.error().kind, PoolError::Kind::kConfig);
  EXPECT_NE(pool.error().message.find("server 0"), std::string::npos) << pool.error().message;
  EXPECT_TRUE(ChildRegistry::instance().pids().empty());
}

}  // namespace
}  // namespace ssl::gym
