// Same seed, same agent messages: bit-identical server messages (vision and beam noise
// included), so a recorded run can be replayed exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/logging/logging.hpp"
#include "server_bridge/standin/game/simulation.hpp"

namespace ssl::standin {
namespace {

std::vector<std::string> run(std::uint64_t seed) {
  core::configure_logging({spdlog::level::warn, ""});
  SimulationOptions o;
  o.seed = seed;
  Simulation sim(o);
  std::vector<int> clients;
  for (int i = 0; i < 3; ++i) {
    clients.push_back(sim.add_client());
    sim.receive(clients.back(), "(scene rsg/agent/nao/nao_hetero.rsg " + std::to_string(i) + ")(syn)");
  }
  std::vector<std::string> out;
  for (int k = 0; k < 200; ++k) {
    if (k == 1) {
      for (int i = 0; i < 3; ++i) sim.receive(clients[static_cast<std::size_t>(i)], "(init (unum 0)(teamname T" + std::to_string(i % 2) + "))(syn)");
    }
    if (k == 5) sim.receive(clients[0], "(beam -3 1 30)(syn)");
    if (k == 20) sim.receive_trainer("(kickOff Left)");
    for (int i = 0; i < 3; ++i) {
      const double v = std::sin(k * 0.1 + i);
      sim.receive(clients[static_cast<std::size_t>(i)], "(he1 " + std::to_string(v) + ")(lae1 " + std::to_string(-v) + ")(syn)");
    }
    sim.step();
    for (int c : clients) out.push_back(sim.percept(c));
    if (k % 2 == 0) out.push_back(sim.monitor_update(false));
  }
  return out;
}

TEST(StandinDeterminism, SameSeedSameMessagesGiveIdenticalBytes) {
  const auto a = run(42);
  const auto b = run(42);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "message " << i;
  int with_vision = 0;
  for (const auto& m : a) with_vision += m.find("(See ") != std::string::npos;
  EXPECT_GT(with_vision, 100);  // the noisy perceptor is part of what is compared
}

TEST(StandinDeterminism, AnotherSeedGivesOtherNoise) {
  const auto a = run(42);
  const auto c = run(43);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != c[i];
  EXPECT_GT(differing, 0u);
}

}  // namespace
}  // namespace ssl::standin
