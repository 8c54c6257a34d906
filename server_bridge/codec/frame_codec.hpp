#pragma once
// Framing of both server ports: a 4-byte unsigned big-endian length, then that many bytes of
// payload (protocol.md section 1).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ssl::server_bridge {

// Well above the largest real message (a full monitor scene graph with 22 robots is a few
// hundred kB), and small enough that a corrupt length cannot make us allocate gigabytes.
inline constexpr std::size_t kDefaultMaxFrameBytes = 4u << 20;

// Prepends the length prefix.
std::string encode_frame(std::string_view payload);
void append_frame(std::string& out, std::string_view payload);

// Turns a byte stream that arrives in arbitrary pieces into whole frames.
class FrameDecoder {
 public:
  explicit FrameDecoder(std::size_t max_frame_bytes = kDefaultMaxFrameBytes) : max_frame_bytes_(max_frame_bytes) {}

  void feed(std::string_view bytes);

  // The next complete frame's payload, valid until the next call to feed().
  // nullopt when more bytes are needed, or once the stream is broken (see error()).
  // Zero-length frames carry nothing and are skipped (counted in empty_frames()).
  std::optional<std::string_view> next();

  // Set, and sticky, once a length prefix exceeds the limit: the stream cannot be
  // resynchronised, so the connection must be closed.
  const std::optional<std::string>& error() const { return error_; }
  std::size_t buffered_bytes() const { return buffer_.size() - read_pos_; }
  std::size_t empty_frames() const { return empty_frames_; }
  std::size_t max_frame_bytes() const { return max_frame_bytes_; }

 private:
  std::size_t max_frame_bytes_;
  std::string buffer_;
  std::size_t read_pos_ = 0;
  std::size_t empty_frames_ = 0;
  std::optional<std::string> error_;
};

}  // namespace ssl::server_bridge
