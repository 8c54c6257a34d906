// A program that holds a pool and is signalled, exits, or is SIGKILLed leaves no server behind.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>

#include "process_helpers.hpp"

namespace ssl::gym {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::eventually;
using testing::process_dead;
using testing::process_gone;

// A pool that did not stop() leaves its log directory, on purpose (README.md); the test
// removes it.
struct LogDir {
  std::string path = ::testing::TempDir() + "ssl_gym_holder_logs";
  ~LogDir() { std::filesystem::remove_all(path); }
};

struct Held {
  Child holder;
  std::vector<pid_t> servers;
};

Held hold_pool(const std::string& mode, const LogDir& logs) {
  Held h{Child::run({SSL_GYM_POOL_HOLDER, mode, logs.path}), {}};
  for (const auto& line : h.holder.read_lines_until("ready")) h.servers.push_back(std::stoi(line));
  return h;
}

void expect_signal_stops_servers(int signo) {
  const LogDir logs;
  Held h = hold_pool("hold", logs);
  ASSERT_EQ(h.servers.size(), 2u);
  for (pid_t pid : h.servers) ASSERT_FALSE(process_gone(pid));
  ASSERT_EQ(::kill(h.holder.pid, signo), 0);
  const int status = h.holder.wait();
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), signo) << "the signal still ends the program";
  // Reaped by the holder before it died, so not even zombies.
  for (pid_t pid : h.servers) EXPECT_TRUE(process_gone(pid)) << "server " << pid << " outlived its owner";
}

TEST(Termination, SigtermStopsEveryServer) { expect_signal_stops_servers(SIGTERM); }
TEST(Termination, SigintStopsEveryServer) { expect_signal_stops_servers(SIGINT); }

TEST(Termination, ProgramsOwnHandlerRunsAfterTheServersAreStopped) {
  const LogDir logs;
  Held h = hold_pool("own-handler", logs);
  ASSERT_EQ(h.servers.size(), 2u);
  ASSERT_EQ(::kill(h.holder.pid, SIGTERM), 0);
  const auto report = h.holder.read_lines_until("done");
  const int status = h.holder.wait();
  ASSERT_TRUE(WIFEXITED(status)) << "its handler, not the default action, decided";
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(report, (std::vector<std::string>{"servers gone", "restart refused"}));
  for (pid_t pid : h.servers) EXPECT_TRUE(process_gone(pid));
}

TEST(Termination, ExitWithThePoolAliveStopsEveryServer) {
  const LogDir logs;
  Held h = hold_pool("exit", logs);
  ASSERT_EQ(h.servers.size(), 2u);
  const int status = h.holder.wait();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  for (pid_t pid : h.servers) EXPECT_TRUE(process_gone(pid)) << "server " << pid << " outlived its owner";
}

TEST(Termination, SigkillOfTheOwnerStillKillsItsServers) {
  const LogDir logs;
  Held h = hold_pool("hold", logs);
  ASSERT_EQ(h.servers.size(), 2u);
  ASSERT_EQ(::kill(h.holder.pid, SIGKILL), 0);
  h.holder.wait();
  // Nobody of ours is left to reap them; the kernel kills them (PR_SET_PDEATHSIG) and their new
  // parent reaps them in its own time.
  for (pid_t pid : h.servers) {
    EXPECT_TRUE(eventually([&] { return process_dead(pid); }, 3000ms)) << "server " << pid << " outlived its owner";
  }
}

}  // namespace
}  // namespace ssl::gym
