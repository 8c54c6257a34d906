// libFuzzer target: the say decoder on any text (heard messages come from anyone on the field).
// A text that decodes must encode again to a message that decodes to the same values.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "agent/comm/team_message.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const ssl::agent::CommLayout layout : {ssl::agent::CommLayout{}, ssl::agent::CommLayout{8, 6}}) {
    const auto m = ssl::agent::decode_team_message(text, layout, 100.0);
    if (!m) continue;
    const auto again = ssl::agent::encode_team_message(*m, layout);
    if (!again) __builtin_trap();
    const auto back = ssl::agent::decode_team_message(*again, layout, 100.0);
    if (!back || back->unum != m->unum || back->fallen != m->fallen || back->ball.has_value() != m->ball.has_value() ||
        (back->pose.position - m->pose.position).norm() > 1e-9 || back->comm != m->comm) {
      __builtin_trap();
    }
  }
  return 0;
}
