// libFuzzer target: the stand-in's agent input path. Any bytes from an agent (each input is cut
// into messages at NUL bytes) are parsed, realized and stepped without crashing the server.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/logging/logging.hpp"
#include "server_bridge/standin/game/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    ssl::core::configure_logging({spdlog::level::off, ""});
    return true;
  }();
  (void)quiet;
  ssl::standin::Simulation sim({});
  const int client = sim.add_client();
  sim.receive(client, "(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  int messages = 0;
  while (!rest.empty() && messages < 16) {
    const auto cut = rest.find('\0');
    sim.receive(client, rest.substr(0, cut));
    sim.step();
    ++messages;
    rest = cut == std::string_view::npos ? std::string_view() : rest.substr(cut + 1);
  }
  sim.step();
  (void)sim.monitor_update(false);
  return 0;
}
