#pragma once
// A TCP connection that speaks length-prefixed frames (protocol.md 1), with a deadline on every
// blocking call. Shared by the agent connection (port 3100) and the monitor client (3200).
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/expected.hpp"
#include "server_bridge/codec/frame_codec.hpp"
#include "server_bridge/net/net_error.hpp"

namespace ssl::server_bridge {

struct ConnectOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 3100;
  std::chrono::milliseconds attempt_timeout{1000};
  int attempts = 10;  // a server that is still starting refuses the first attempts
  std::chrono::milliseconds retry_delay{200};
  std::size_t max_frame_bytes = kDefaultMaxFrameBytes;
};

class FramedSocket {
 public:
  static core::Expected<std::unique_ptr<FramedSocket>, NetError> connect(const ConnectOptions& options);
  ~FramedSocket();
  FramedSocket(const FramedSocket&) = delete;
  FramedSocket& operator=(const FramedSocket&) = delete;

  core::Expected<core::Ok, NetError> send(std::string_view payload,
                                          std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));

  // The next frame, waiting at most `timeout` for it. The view is valid until the next call.
  core::Expected<std::string_view, NetError> receive(std::chrono::milliseconds timeout);
  // The next frame if one can be had without waiting (what the kernel already holds).
  core::Expected<std::optional<std::string_view>, NetError> poll();

  bool is_open() const;
  void close();

 private:
  struct Impl;
  explicit FramedSocket(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssl::server_bridge
