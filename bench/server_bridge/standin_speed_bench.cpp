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
// Both are run twice: with the stand-in's default solver (robots touching only the static world
// are solved over their kinematic trees, TreeConstraintSolver) and with ODE's dense LCP alone
// (--solver ode), the baseline measured in the same run.
// Where the time went with ODE alone: a moving robot's cycle is almost all ODE's dWorldStep,
// whose LCP solve (LDLT factorization and the Dantzig pivots over some 160 rows) is about 87% of
// it in a profile; standing robots are put to sleep by auto-disable, and then message writing
// and vision are what is left. Levers measured with ODE alone and not used: ODE's own threading
// (4 moving 20.4x -> 25.0x in process, but 1 moving 82.9x -> 51.6x); dWorldQuickStep (breaks the
// conformance traces); each hinge's motor as an angular motor of its own (no change); motors
// given unbounded force where they do not saturate (1 moving 82x -> 103x in process, 4 moving
// 21x -> 26x: the dense factorization itself is the cost).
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

ssl::standin::SimulationOptions simulation_options(bool tree) {
  ssl::standin::SimulationOptions o;
  o.tree_solver = tree;
  return o;
}

Figures in_process(int robots, bool moving, int cycles, bool tree) {
  ssl::standin::Simulation sim(simulation_options(tree));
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

double networked(int robots, bool moving, int cycles, bool tree) {
  ssl::standin::ServerOptions o;
  o.agent_port = 0;
  o.monitor_port = 0;
  o.sync = true;
  o.real_time = false;
  ssl::standin::StandinServer server(o, simulation_options(tree));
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
  std::printf("%-12s | %-28s | %-35s | %-21s | %s\n", "", "ODE alone (--solver ode)",
              "default (--solver tree)", "speed-up", "against the real server");
  std::printf("%-12s | %9s %8s %9s | %9s %7s %7s %9s | %10s %10s | %9s %7s\n", "robots", "process", "p50",
              "network", "process", "p50", "p99", "network", "process", "network", "real", "ratio");
  for (const auto& c : cases) {
    const int cycles = c.robots >= 22 ? 500 : 1500;
    const Figures ode = in_process(c.robots, c.moving, cycles, false);
    const double ode_net = networked(c.robots, c.moving, cycles, false);
    const Figures f = in_process(c.robots, c.moving, cycles, true);
    const double net = networked(c.robots, c.moving, cycles, true);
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
    std::printf(
        "%-12s | %8.1fx %5.0f us %8.1fx | %8.1fx %4.0f us %4.0f us %8.1fx | %9.2fx %9.2fx | %9s %7s\n", label,
        ode.sim_per_wall, ode.cycle_median_us, ode_net, f.sim_per_wall, f.cycle_median_us, f.cycle_p99_us,
        net, f.sim_per_wall / ode.sim_per_wall, net / ode_net, real, ratio);
  }
  return 0;
}
