// libFuzzer target: the policy file reader on any bytes, both as a whole file and as the payload
// of a well-sealed envelope (the checksum would otherwise stop almost every input before the
// payload parser). A file that loads must act without fault on any observation.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "learning/policy/binary_file.hpp"
#include "learning/policy/policy.hpp"

namespace {

std::vector<char> sealed(const char* payload, std::size_t size) {
  std::vector<char> out{'3', 'D', 'S', 'S', 'L', 'A', '3', 'C'};
  auto put = [&out](const auto& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    out.insert(out.end(), p, p + sizeof(v));
  };
  put(ssl::learning::kFileFormatVersion);
  put(static_cast<std::uint32_t>(ssl::learning::FileKind::kPolicy));
  put(static_cast<std::uint64_t>(size));
  out.insert(out.end(), payload, payload + size);
  put(ssl::learning::fnv1a({payload, size}));
  return out;
}

void try_load(std::vector<char> bytes) {
  auto f = ssl::learning::parse_policy_file(std::move(bytes), "fuzz");
  if (!f) return;
  auto p = ssl::learning::Policy::from_file(std::move(*f));
  if (!p) __builtin_trap();  // read_policy_file validated it already
  const std::vector<float> obs(static_cast<std::size_t>(p->observation_size()), 0.5f);
  const std::vector<float> received(static_cast<std::size_t>(p->received_size()), -0.5f);
  const auto step = p->act(obs, received, ssl::learning::ActionSelection::kGreedy);
  if (step.action < 0 || step.action >= p->actions()) __builtin_trap();
  if (step.message.size() != static_cast<std::size_t>(p->message_size())) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto* text = reinterpret_cast<const char*>(data);
  try_load(std::vector<char>(text, text + size));
  try_load(sealed(text, size));
  return 0;
}
