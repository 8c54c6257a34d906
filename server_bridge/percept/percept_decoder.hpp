#pragma once
// Agent-port payload -> Percept, by perceptor name, never by position (protocol.md 5: the order
// follows the scene graph and differs between robot types).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "server_bridge/codec/sexp_parser.hpp"
#include "server_bridge/percept/percept.hpp"

namespace ssl::server_bridge {

struct DecodeError {
  std::size_t offset = 0;  // byte offset in the payload
  std::string message;
};

// Malformed syntax, a number that is not a finite number, a known perceptor missing a field it
// always has, or a field given twice is an error: the real server never sends those, so the
// message is corrupt. Unknown perceptors and unknown fields are skipped and counted.
class PerceptDecoder {
 public:
  explicit PerceptDecoder(SexpLimits limits = {}) : limits_(limits) {}

  // Decodes into `out`, which is cleared first. On error `out` holds what was decoded before it.
  std::optional<DecodeError> decode(std::string_view payload, Percept& out);

 private:
  SexpLimits limits_;
  SexpDocument doc_;
};

}  // namespace ssl::server_bridge
