// Server pool timings: how long a stand-in takes from spawn to ready (both ports accepting, the
// monitor header read), and how long a crashed server takes to be back: from kill -9 to the
// health check seeing it, and from there to its replacement being ready. Median and max over
// the trials; the baseline in the same run is a bare fork + exec of /bin/true, reaped.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>
#include <vector>

#include "core/logging/logging.hpp"
#include "ssl_gym/pool/server_pool.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

struct Stats {
  double median = 0;
  double max = 0;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return {};
  const std::size_t n = v.size();
  const double median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {median, v.back()};
}

void print(const char* what, const std::vector<double>& v) {
  const Stats s = stats(v);
  std::printf("%-44s median %7.1f ms   max %7.1f ms   (%zu trials)\n", what, s.median, s.max, v.size());
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  // Each trial crashes a server on purpose; the pool's warnings about it are not news here.
  ssl::core::configure_logging({spdlog::level::err, ""});

  std::vector<double> exec_true;
  for (int t = 0; t < trials; ++t) {
    const auto t0 = Clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl("/bin/true", "true", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    exec_true.push_back(ms(Clock::now() - t0));
  }

  std::vector<double> start, pool_start, detect, restart, crash_to_ready;
  for (int t = 0; t < trials; ++t) {
    ssl::gym::PoolConfig config;
    config.size = 1;
    const auto t0 = Clock::now();
    auto pool = ssl::gym::ServerPool::start(config);
    if (!pool) {
      std::fprintf(stderr, "bench_server_pool: %s\n", pool.error().message.c_str());
      return 1;
    }
    pool_start.push_back(ms(Clock::now() - t0));
    start.push_back(ms(pool->start_time(0)));

    // The crash, seen the way a match environment sees it: it checks when a step fails.
    const auto killed_at = Clock::now();
    ::kill(pool->pid(0), SIGKILL);
    while (pool->check(0).health == ssl::gym::ServerHealth::kHealthy) std::this_thread::sleep_for(1ms);
    const auto detected_at = Clock::now();
    auto ok = pool->restart(0);
    if (!ok) {
      std::fprintf(stderr, "bench_server_pool: %s\n", ok.error().message.c_str());
      return 1;
    }
    const auto ready_at = Clock::now();
    detect.push_back(ms(detected_at - killed_at));
    restart.push_back(ms(ready_at - detected_at));
    crash_to_ready.push_back(ms(ready_at - killed_at));
  }

  std::printf("server pool, ssl-standin (%s)\n", ssl::gym::default_standin_executable().c_str());
  print("baseline: fork + exec /bin/true + reap", exec_true);
  print("stand-in spawn to ready (ports accept)", start);
  print("pool of 1 started (+ monitor header)", pool_start);
  print("kill -9 to detected by check()", detect);
  print("restart: kill, reap, new server ready", restart);
  print("kill -9 to replacement ready", crash_to_ready);
  return 0;
}
