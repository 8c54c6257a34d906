// ssl-standin speed: simulated seconds per wall second in sync mode with 1, 4 and 22 robots,
// standing and moving their head and arms, and the server's own time per cycle.
//
// Two ways of driving it:
//  - in-process: the Simulation stepped directly with the agents' messages (the server's own
//    cost per cycle, no sockets);
//  - networked: the real thing, an StandinServer in sync mode and one agent thread per robot
//    doing what an agent does each cycle (receive, decode, send joint commands + (syn)) over
//    loopback, as the real server's figures were measured.
// The real rcssserver3d 0.7.3 figures quoted for comparison were measured on this machine class
// with the same driving; they are anchors, not part of this run.
// Where the time goes: a moving robot's cycle is almost all ODE's dWorldStep, whose LCP solve
// (LDLT factorization and the Dantzig pivots) is about 87% of it in a profile; standing robots
// are put to sleep by auto-disable, and then message writing and vision are what is left.
// ODE's own threading (its built-in thread pool serving dWorldStep's islands and stages, 2
// threads), measured with this program: 4 robots moving 20.4x -> 25.0x real time in process,
// 22 moving 3.2x -> 4.9x, but 1 moving 82.9x -> 51.6x and 4 standing 576x -> 205x, since the
// stage threading costs more than it saves on one island; not used.
// Two more levers measured and not used: dWorldQuickStep (20-100 iterations) instead of
// dWorldStep breaks the conformance traces (joints swing 180-300 degrees off, the forward fall
// 28-40 cycles late) and at 100 iterations is no faster; and each hinge's motor moved to an
// angular motor of its own (the hinge then has only unbounded rows, which ODE factors as one
// block) changes nothing measurable (1 moving 78-79x against 81x in process, 4 moving 21-22x
// against 20x), since ODE's LCP already moves every unbounded row to the front: what is left
// is the factorization of the joints' rows and the pivoting of the motor and contact rows.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "core/logging/logging.hpp"
#include "server_bridge/net/agent_connection.hpp"
#include "server_bridge/standin/game/simulation.hpp"
#include "server_bridge/standin/server/standin_server.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Head and arms swinging: what "moving" means in the anchors.
std::string moving_command(int cycle) {
  const double v = 2.0 * std::sin(cycle * 0.1);
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "(he1 %.3f)(he2 %.3f)(lae1 %.3f)(rae1 %.3f)(lae2 %.3f)(rae2 %.3f)", v, -v, v, -v,
                v * 0.5, -v * 0.5);
  return buffer;
}

struct Figures {
  double sim_per_wall = 0;
  double cycle_median_us = 0;
  double cycle_p99_us = 0;
};

Figures percentiles(std::vector<double> us, double sim_s, double wall_s) {
  std::sort(us.begin(), us.end());
  Figures f;
  f.sim_per_wall = sim_s / wall_s;
  f.cycle_median_us = us[us.size() / 2];
  f.cycle_p99_us = us[us.size() * 99 / 100];
  return f;
}

Figures in_process(int robots, bool moving, int cycles) {
  ssl::standin::Simulation sim({});
  std::vector<int> clients;
  for (int i = 0; i < robots; ++i) {
    const int c = sim.add_client();
    clients.push_back(c);
    sim.receive(c, "(scene rsg/agent/nao/nao_hetero.rsg " + std::to_string(i % 5) + ")(syn)");
  }
  sim.step();
  for (int i = 0; i < robots; ++i) {
    sim.receive(clients[static_cast<std::size_t>(i)],
                std::string("(init (unum 0)(teamname ") + (i < 11 ? "Left" : "Right") + "))(syn)");
  }
  for (int i = 0; i < 50; ++i) sim.step();  // land and settle
  std::vector<double> us;
  const auto start = Clock::now();
  for (int k = 0; k < cycles; ++k) {
    if (moving) {
      const std::string m = moving_command(k) + "(syn)";
      for (int c : clients) sim.receive(c, m);
    }
    const auto t0 = Clock::now();
    sim.step();
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  return percentiles(us, cycles * 0.02, wall);
}

double networked(int robots, bool moving, int cycles) {
  ssl::standin::ServerOptions o;
  o.agent_port = 0;
  o.monitor_port = 0;
  o.sync = true;
  o.real_time = false;
  ssl::standin::StandinServer server(o, {});
  std::atomic<bool> stop{false};
  std::thread server_thread([&] { server.run(stop); });
  std::atomic<int> ready{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> agents;
  std::atomic<long> done_cycles{0};
  Clock::time_point start;
  for (int i = 0; i < robots; ++i) {
    agents.emplace_back([&, i] {
      ssl::server_bridge::AgentOptions ao;
      ao.connect.port = server.agent_port();
      ao.sync_mode = true;
      ao.receive_timeout = 20s;
      auto conn = ssl::server_bridge::AgentConnection::open(ao);
      if (!conn) return;
      ssl::server_bridge::PerceptDecoder decoder;
      ssl::server_bridge::Percept percept;
      auto hs = ssl::server_bridge::handshake(*conn, {i % 5, 0, i < 11 ? "Left" : "Right", 20s}, decoder);
      if (!hs) return;
      ++ready;
      for (int k = 0;; ++k) {
        if (go && done_cycles >= static_cast<long>(cycles) * robots) break;
        const std::string m = (moving && go ? moving_command(k) : std::string()) + "(syn)";
        if (!conn->send(m)) break;
        auto c = conn->receive_cycle();
        if (!c) break;
        (void)decoder.decode(c->payload, percept);
        if (go) ++done_cycles;
      }
    });
  }
  while (ready < robots) std::this_thread::sleep_for(5ms);
  std::this_thread::sleep_for(300ms);  // settle
  const std::uint64_t first = server.cycles();
  start = Clock::now();
  go = true;
  while (done_cycles < static_cast<long>(cycles) * robots) std::this_thread::sleep_for(1ms);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const std::uint64_t ran = server.cycles() - first;
  stop = true;
  for (auto& t : agents) t.join();
  server_thread.join();
  return ran * 0.02 / wall;
}

}  // namespace

int main() {
  ssl::core::configure_logging({spdlog::level::warn, ""});
  struct Case {
    int robots;
    bool moving;
    double real_server_x;  // anchor: the real server's simulated s per wall s, 0 = it stops answering
  };
  const Case cases[] = {{1, false, 80}, {1, true, 47}, {4, false, 25}, {4, true, 15}, {22, false, 2}, {22, true, 0}};
  std::printf("%-22s %14s %12s %12s %14s %12s %10s\n", "robots", "in-process x", "cycle p50", "cycle p99",
              "networked x", "real server", "ratio");
  for (const auto& c : cases) {
    const int cycles = c.robots >= 22 ? 500 : 1500;
    const Figures f = in_process(c.robots, c.moving, cycles);
    const double net = networked(c.robots, c.moving, cycles);
    char label[40];
    std::snprintf(label, sizeof label, "%d %s", c.robots, c.moving ? "moving" : "standing");
    char real[24];
    char ratio[24];
    if (c.real_server_x > 0) {
      std::snprintf(real, sizeof real, "%.0fx", c.real_server_x);
      std::snprintf(ratio, sizeof ratio, "%.1f", net / c.real_server_x);
    } else {
      std::snprintf(real, sizeof real, "stalls");
      std::snprintf(ratio, sizeof ratio, "runs");
    }
    std::printf("%-22s %13.1fx %10.0f us %10.0f us %13.1fx %12s %10s\n", label, f.sim_per_wall, f.cycle_median_us,
                f.cycle_p99_us, net, real, ratio);
  }
  return 0;
}
