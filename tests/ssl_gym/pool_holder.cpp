// A program that holds a pool of stand-ins, for the tests of what happens to the servers when
// their owner is signalled or exits. It prints the servers' PIDs, one a line, then "ready".
//   pool_holder hold   wait until a signal ends it
//   pool_holder exit   std::exit(0) with the pool still alive
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "ssl_gym/pool/server_pool.hpp"

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "hold";
  ssl::gym::PoolConfig config;
  config.size = 2;
  auto pool = ssl::gym::ServerPool::start(config);
  if (!pool) {
    std::fprintf(stderr, "pool_holder: %s\n", pool.error().message.c_str());
    return 2;
  }
  for (int i = 0; i < pool->size(); ++i) std::printf("%d\n", static_cast<int>(pool->pid(i)));
  std::printf("ready\n");
  std::fflush(stdout);
  if (mode == "exit") std::exit(0);
  for (;;) ::sleep(1);
}
