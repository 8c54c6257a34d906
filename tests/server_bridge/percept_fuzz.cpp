// libFuzzer target: the agent-port decoder and the monitor-state reader on any bytes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "server_bridge/net/monitor_state.hpp"
#include "server_bridge/percept/percept_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view payload(reinterpret_cast<const char*>(data), size);
  static ssl::server_bridge::PerceptDecoder decoder;
  static ssl::server_bridge::Percept percept;
  if (auto err = decoder.decode(payload, percept); err && err->offset > size) __builtin_trap();
  ssl::server_bridge::MonitorState monitor;
  (void)monitor.apply(payload);
  return 0;
}
