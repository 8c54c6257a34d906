// A program that holds a pool of stand-ins, for the tests of what happens to the servers when
// their owner is signalled or exits. It prints the servers' PIDs, one a line, then "ready".
// The second argument is the pool's log directory.
//   pool_holder hold   wait until a signal ends it
//   pool_holder exit   std::exit(0) with the pool still alive
//   pool_holder own-handler   with its own SIGTERM handler installed first: once that has run,
//                      it prints "servers gone" if they are, "restart refused" if a
//                      restart now fails as it should, and exits 0
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ssl_gym/pool/server_pool.hpp"

namespace {

volatile sig_atomic_t g_terminate = 0;
extern "C" void on_term(int) { g_terminate = 1; }

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "hold";
  if (mode == "own-handler") {
    struct sigaction action{};
    action.sa_handler = on_term;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGTERM, &action, nullptr);
  }
  ssl::gym::PoolConfig config;
  config.size = 2;
  if (argc > 2) config.log_dir = argv[2];
  auto pool = ssl::gym::ServerPool::start(config);
  if (!pool) {
    std::fprintf(stderr, "pool_holder: %s\n", pool.error().message.c_str());
    return 2;
  }
  for (int i = 0; i < pool->size(); ++i) std::printf("%d\n", static_cast<int>(pool->pid(i)));
  std::printf("ready\n");
  std::fflush(stdout);
  if (mode == "exit") std::exit(0);
  if (mode == "own-handler") {
    while (g_terminate == 0) ::usleep(10000);
    bool gone = true;
    for (int i = 0; i < pool->size(); ++i) gone = gone && ::kill(pool->pid(i), 0) != 0 && errno == ESRCH;
    if (gone) std::printf("servers gone\n");
    auto again = pool->restart(0);
    if (!again && again.error().kind == ssl::gym::PoolError::Kind::kTerminating) std::printf("restart refused\n");
    std::printf("done\n");
    std::fflush(stdout);
    return 0;
  }
  for (;;) ::sleep(1);
}
