// libFuzzer target: any byte stream, cut into pieces where the input says, gives frames within
// the limit or a clean error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "server_bridge/codec/frame_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  ssl::server_bridge::FrameDecoder decoder(1u << 16);
  const std::size_t piece = 1 + data[0] % 64;
  const std::string_view stream(reinterpret_cast<const char*>(data) + 1, size - 1);
  for (std::size_t i = 0; i < stream.size(); i += piece) {
    decoder.feed(stream.substr(i, piece));
    while (auto frame = decoder.next()) {
      if (frame->size() > decoder.max_frame_bytes()) __builtin_trap();
    }
  }
  return 0;
}
