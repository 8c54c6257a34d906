#pragma once
// A scripted server on a free loopback port for connection tests: it accepts one client and
// runs `script` on the connection in its own thread.
#include <boost/asio.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "server_bridge/codec/frame_codec.hpp"

namespace ssl::server_bridge::testing {

namespace asio = boost::asio;
using asio::ip::tcp;

class FakeConnection {
 public:
  explicit FakeConnection(tcp::socket socket) : socket_(std::move(socket)) {}

  void send_frame(std::string_view payload) { send_raw(encode_frame(payload)); }
  void send_raw(std::string_view bytes) {
    boost::system::error_code ec;
    asio::write(socket_, asio::buffer(bytes.data(), bytes.size()), ec);
  }
  // The next frame from the client, or nullopt when it closed.
  std::optional<std::string> read_frame() {
    for (;;) {
      if (auto f = decoder_.next()) return std::string(*f);
      char buffer[4096];
      boost::system::error_code ec;
      const std::size_t n = socket_.read_some(asio::buffer(buffer), ec);
      if (ec) return std::nullopt;
      decoder_.feed(std::string_view(buffer, n));
    }
  }
  void close() {
    boost::system::error_code ec;
    socket_.shutdown(tcp::socket::shutdown_both, ec);
    socket_.close(ec);
  }

 private:
  tcp::socket socket_;
  FrameDecoder decoder_;
};

class FakeServer {
 public:
  explicit FakeServer(std::function<void(FakeConnection&)> script, std::uint16_t port = 0)
      : acceptor_(io_, tcp::endpoint(asio::ip::make_address("127.0.0.1"), port)) {
    port_ = acceptor_.local_endpoint().port();
    thread_ = std::thread([this, script = std::move(script)] {
      boost::system::error_code ec;
      tcp::socket socket(io_);
      acceptor_.accept(socket, ec);
      if (ec) return;
      FakeConnection connection(std::move(socket));
      script(connection);
      // Hold the connection until the test is done with it, as a live server would.
      while (!done_) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      connection.close();
    });
  }
  ~FakeServer() {
    done_ = true;
    boost::system::error_code ec;
    acceptor_.close(ec);
    thread_.join();
  }
  std::uint16_t port() const { return port_; }
  void finish() { done_ = true; }

 private:
  asio::io_context io_;
  tcp::acceptor acceptor_;
  std::uint16_t port_ = 0;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace ssl::server_bridge::testing
