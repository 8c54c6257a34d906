// One server process: started ready on free ports, stopped and reaped, and the clear errors of
// servers that cannot start.
#include "ssl_gym/pool/server_process.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include "process_helpers.hpp"
#include "ssl_gym/pool/child_registry.hpp"

namespace ssl::gym {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using testing::eventually;
using testing::process_dead;
using testing::process_gone;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "ssl_gym_" + name; }

// A stand-in for a broken server: a shell script.
std::string write_script(const std::string& name, const std::string& body) {
  const std::string path = temp_path(name);
  std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
  ::chmod(path.c_str(), 0755);
  return path;
}

StartOptions options(const std::string& name, std::chrono::milliseconds ready = 10000ms) {
  StartOptions o;
  o.log_path = temp_path(name + ".log");
  o.ready_timeout = ready;
  return o;
}

ServerCommand other_server(const std::string& executable) {
  ServerCommand c;
  c.kind = ServerCommand::Kind::kRcssserver3d;
  c.executable = executable;
  return c;
}

TEST(ServerProcess, StandinStartsReadyOnFreePortsAndStopsReaped) {
  auto p = ServerProcess::start(ServerCommand{}, options("standin"));
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_NE(p->ports().agent, 0);
  EXPECT_NE(p->ports().agent, p->ports().monitor);
  EXPECT_TRUE(accepts_connections(p->ports().agent));
  EXPECT_TRUE(accepts_connections(p->ports().monitor));
  EXPECT_TRUE(p->running());
  EXPECT_EQ(::getpgid(p->pid()), p->pid()) << "the server leads its own process group";
  const pid_t pid = p->pid();
  p->stop();
  EXPECT_FALSE(p->running());
  EXPECT_TRUE(process_gone(pid));
  EXPECT_FALSE(ChildRegistry::instance().contains(pid));
  p->stop();  // idempotent
}

TEST(ServerProcess, MissingExecutableIsAConfigError) {
  const auto t0 = Clock::now();
  auto p = ServerProcess::start(other_server("/nonexistent/rcssserver3d"), options("missing"));
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().kind, PoolError::Kind::kConfig);
  EXPECT_NE(p.error().message.find("/nonexistent/rcssserver3d"), std::string::npos) << p.error().message;
  EXPECT_LT(Clock::now() - t0, 1s);
}

TEST(ServerProcess, ExecutableThatCannotBeExecutedSaysWhy) {
  const std::string path = temp_path("not_a_program");
  std::ofstream(path) << "this is not a program\n";
  ::chmod(path.c_str(), 0755);
  auto p = ServerProcess::start(other_server(path), options("noexec"));
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().kind, PoolError::Kind::kSpawn);
  EXPECT_NE(p.error().message.find("Exec format error"), std::string::npos) << p.error().message;
  EXPECT_TRUE(ChildRegistry::instance().pids().empty());
}

TEST(ServerProcess, ServerThatExitsAtOnceGivesItsStatusAndOutput) {
  const std::string path = write_script("exits", "echo 'cannot load the scene' >&2\nexit 3");
  const auto t0 = Clock::now();
  auto p = ServerProcess::start(other_server(path), options("exits", 30000ms));
  ASSERT_FALSE(p);
  EXPECT_LT(Clock::now() - t0, 5s) << "an early exit is noticed, not waited out";
  EXPECT_EQ(p.error().kind, PoolError::Kind::kExitedEarly);
  EXPECT_NE(p.error().message.find("exited with status 3"), std::string::npos) << p.error().message;
  EXPECT_NE(p.error().message.find("cannot load the scene"), std::string::npos) << p.error().message;
  EXPECT_TRUE(ChildRegistry::instance().pids().empty());
}

TEST(ServerProcess, ServerThatNeverListensTimesOutAndItsWholeGroupIsKilled) {
  const std::string pid_file = temp_path("sleeper.pid");
  std::remove(pid_file.c_str());
  const std::string path = write_script("sleeps", "sleep 30 &\necho $! > " + pid_file + "\nwait");
  auto p = ServerProcess::start(other_server(path), options("sleeps", 500ms));
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().kind, PoolError::Kind::kNotReady);
  EXPECT_NE(p.error().message.find("500 ms"), std::string::npos) << p.error().message;
  pid_t sleeper = 0;
  std::ifstream(pid_file) >> sleeper;
  ASSERT_GT(sleeper, 0);
  EXPECT_TRUE(eventually([&] { return process_dead(sleeper); }, 2000ms)) << "the server's own child survived";
}

TEST(ServerProcess, DescribesWaitStatuses) {
  EXPECT_EQ(describe_wait_status(W_EXITCODE(2, 0)), "exited with status 2");
  EXPECT_EQ(describe_wait_status(W_EXITCODE(0, SIGSEGV)), "killed by SIGSEGV (Segmentation fault)");
}

}  // namespace
}  // namespace ssl::gym
