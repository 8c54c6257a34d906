// libFuzzer target: the S-expression parser on any bytes: a tree or an error with an offset
// inside the payload; walking the tree never leaves it.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "server_bridge/codec/sexp_parser.hpp"

namespace {

std::size_t walk(const ssl::server_bridge::SexpView& v, std::string_view payload) {
  std::size_t n = 1;
  if (v.is_atom() && (v.atom().data() < payload.data() || v.atom().data() + v.atom().size() > payload.data() + payload.size())) {
    __builtin_trap();
  }
  for (const auto c : v) n += walk(c, payload);
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view payload(reinterpret_cast<const char*>(data), size);
  ssl::server_bridge::SexpDocument doc;
  if (auto err = doc.parse(payload)) {
    if (err->offset > size) __builtin_trap();
    return 0;
  }
  if (walk(doc.root(), payload) != doc.node_count()) __builtin_trap();
  (void)ssl::server_bridge::count_sexp_tokens(payload);
  return 0;
}
