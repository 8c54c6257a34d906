#include "server_bridge/codec/frame_codec.hpp"

namespace ssl::server_bridge {
namespace {

std::uint32_t read_be32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return (std::uint32_t{u[0]} << 24) | (std::uint32_t{u[1]} << 16) | (std::uint32_t{u[2]} << 8) | std::uint32_t{u[3]};
}

}  // namespace

void append_frame(std::string& out, std::string_view payload) {
  const auto n = static_cast<std::uint32_t>(payload.size());
  const char prefix[4] = {static_cast<char>(n >> 24), static_cast<char>(n >> 16), static_cast<char>(n >> 8),
                          static_cast<char>(n)};
  out.append(prefix, 4);
  out.append(payload);
}

std::string encode_frame(std::string_view payload) {
  std::string out;
  out.reserve(payload.size() + 4);
  append_frame(out, payload);
  return out;
}

void FrameDecoder::feed(std::string_view bytes) {
  if (error_) return;
  // Drop what has been consumed before growing, so the buffer stays about one frame long.
  if (read_pos_ > 0 && (read_pos_ == buffer_.size() || read_pos_ > buffer_.size() / 2)) {
    buffer_.erase(0, read_pos_);
    read_pos_ = 0;
  }
  buffer_.append(bytes);
}

std::optional<std::string_view> FrameDecoder::next() {
  while (!error_) {
    const std::size_t available = buffer_.size() - read_pos_;
    if (available < 4) return std::nullopt;
    const std::uint32_t length = read_be32(buffer_.data() + read_pos_);
    if (length > max_frame_bytes_) {
      error_ = "frame of " + std::to_string(length) + " bytes exceeds the limit of " + std::to_string(max_frame_bytes_) +
               " bytes";
      return std::nullopt;
    }
    if (available - 4 < length) return std::nullopt;
    const std::string_view payload(buffer_.data() + read_pos_ + 4, length);
    read_pos_ += 4 + length;
    if (length == 0) {
      ++empty_frames_;
      continue;
    }
    return payload;
  }
  return std::nullopt;
}

}  // namespace ssl::server_bridge
