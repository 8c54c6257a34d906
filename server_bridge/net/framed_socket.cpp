#include "server_bridge/net/framed_socket.hpp"

#include <boost/asio.hpp>

#include <array>
#include <thread>

namespace ssl::server_bridge {

namespace asio = boost::asio;
using asio::ip::tcp;

struct FramedSocket::Impl {
  asio::io_context io;
  tcp::socket socket{io};
  FrameDecoder decoder;
  std::string current;   // the frame handed out last
  std::string outgoing;  // reused for every send
  std::array<char, 64 * 1024> buffer{};
  std::string peer;

  explicit Impl(std::size_t max_frame) : decoder(max_frame) {}

  // Runs the async operation started by `start` for at most `timeout`; false on timeout.
  template <class Start>
  bool run_for(std::chrono::milliseconds timeout, Start&& start) {
    bool done = false;
    start(done);
    io.restart();
    io.run_for(timeout);
    if (done) return true;
    boost::system::error_code ignored;
    socket.cancel(ignored);
    io.restart();
    io.run();  // let the cancelled handler finish before the stack frame goes away
    return false;
  }

  core::Expected<core::Ok, NetError> fill_error(const boost::system::error_code& ec) {
    if (ec == asio::error::eof || ec == asio::error::connection_reset || ec == asio::error::broken_pipe) {
      return core::Unexpected{NetError{NetError::Kind::kClosed, "server " + peer + " closed the connection"}};
    }
    return core::Unexpected{NetError{NetError::Kind::kIo, "socket error with " + peer + ": " + ec.message()}};
  }

  // A frame already decodable from the buffer, copied into `current`.
  core::Expected<std::optional<std::string_view>, NetError> take() {
    if (auto f = decoder.next()) {
      current.assign(f->data(), f->size());
      return std::optional<std::string_view>(current);
    }
    if (decoder.error()) {
      return core::Unexpected{NetError{NetError::Kind::kProtocol, *decoder.error() + " (from " + peer + ")"}};
    }
    return std::optional<std::string_view>();
  }
};

FramedSocket::FramedSocket(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FramedSocket::~FramedSocket() { close(); }

core::Expected<std::unique_ptr<FramedSocket>, NetError> FramedSocket::connect(const ConnectOptions& options) {
  auto impl = std::make_unique<Impl>(options.max_frame_bytes);
  impl->peer = options.host + ":" + std::to_string(options.port);
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(options.host, ec);
  std::vector<tcp::endpoint> endpoints;
  if (!ec) {
    endpoints.emplace_back(address, options.port);
  } else {
    tcp::resolver resolver(impl->io);
    for (const auto& r : resolver.resolve(options.host, std::to_string(options.port), ec)) endpoints.push_back(r.endpoint());
    if (ec || endpoints.empty()) {
      return core::Unexpected{NetError{NetError::Kind::kConnect, "cannot resolve " + options.host + ": " + ec.message()}};
    }
  }
  std::string last_error = "no attempt made";
  for (int attempt = 0; attempt < std::max(1, options.attempts); ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(options.retry_delay);
    boost::system::error_code result = asio::error::would_block;
    const bool finished = impl->run_for(options.attempt_timeout, [&](bool& done) {
      asio::async_connect(impl->socket, endpoints, [&](const boost::system::error_code& e, const tcp::endpoint&) {
        result = e;
        done = true;
      });
    });
    if (finished && !result) {
      impl->socket.set_option(tcp::no_delay(true), ec);
      return std::unique_ptr<FramedSocket>(new FramedSocket(std::move(impl)));
    }
    last_error = finished ? result.message() : "timed out";
    boost::system::error_code ignored;
    impl->socket.close(ignored);
  }
  return core::Unexpected{NetError{NetError::Kind::kConnect, "cannot connect to " + impl->peer + " after " +
                                                                 std::to_string(options.attempts) +
                                                                 " attempts: " + last_error}};
}

core::Expected<core::Ok, NetError> FramedSocket::send(std::string_view payload, std::chrono::milliseconds timeout) {
  if (!is_open()) return core::Unexpected{NetError{NetError::Kind::kClosed, "connection is closed"}};
  impl_->outgoing.clear();
  append_frame(impl_->outgoing, payload);
  boost::system::error_code result;
  // A server that stops reading (hung, or stopped by a signal) fills the socket buffers; the
  // deadline turns that into an error instead of a blocked agent.
  const bool finished = impl_->run_for(timeout, [&](bool& done) {
    asio::async_write(impl_->socket, asio::buffer(impl_->outgoing), [&](const boost::system::error_code& e, std::size_t) {
      result = e;
      done = true;
    });
  });
  if (!finished) {
    close();
    return core::Unexpected{NetError{NetError::Kind::kTimeout, "server " + impl_->peer + " did not take a " +
                                                                   std::to_string(payload.size()) + "-byte message within " +
                                                                   std::to_string(timeout.count()) + " ms"}};
  }
  if (result) {
    auto err = impl_->fill_error(result);
    close();
    return err;
  }
  return core::Ok{};
}

core::Expected<std::string_view, NetError> FramedSocket::receive(std::chrono::milliseconds timeout) {
  if (!is_open()) return core::Unexpected{NetError{NetError::Kind::kClosed, "connection is closed"}};
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    auto ready = impl_->take();
    if (!ready) {
      close();
      return core::Unexpected{ready.error()};
    }
    if (*ready) return **ready;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      return core::Unexpected{NetError{NetError::Kind::kTimeout, "no message from " + impl_->peer + " within " +
                                                                     std::to_string(timeout.count()) + " ms"}};
    }
    boost::system::error_code result;
    std::size_t n = 0;
    const bool finished = impl_->run_for(left, [&](bool& done) {
      impl_->socket.async_read_some(asio::buffer(impl_->buffer), [&](const boost::system::error_code& e, std::size_t bytes) {
        result = e;
        n = bytes;
        done = true;
      });
    });
    if (!finished) continue;  // the deadline check above reports it
    if (result) {
      auto err = impl_->fill_error(result);
      close();
      return core::Unexpected{err.error()};
    }
    impl_->decoder.feed(std::string_view(impl_->buffer.data(), n));
  }
}

core::Expected<std::optional<std::string_view>, NetError> FramedSocket::poll() {
  if (!is_open()) return core::Unexpected{NetError{NetError::Kind::kClosed, "connection is closed"}};
  for (;;) {
    auto ready = impl_->take();
    if (!ready) {
      close();
      return ready;
    }
    if (*ready) return ready;
    boost::system::error_code ec;
    const std::size_t available = impl_->socket.available(ec);
    if (ec) {
      auto err = impl_->fill_error(ec);
      close();
      return core::Unexpected{err.error()};
    }
    if (available == 0) {
      // available() cannot tell an orderly close from silence; a non-blocking read can.
      boost::system::error_code ignored;
      boost::system::error_code read_ec;
      impl_->socket.non_blocking(true, ignored);
      const std::size_t n = impl_->socket.read_some(asio::buffer(impl_->buffer), read_ec);
      impl_->socket.non_blocking(false, ignored);
      if (read_ec == asio::error::would_block || read_ec == asio::error::try_again) {
        return std::optional<std::string_view>();
      }
      if (read_ec) {
        auto err = impl_->fill_error(read_ec);
        close();
        return core::Unexpected{err.error()};
      }
      impl_->decoder.feed(std::string_view(impl_->buffer.data(), n));
      continue;
    }
    const std::size_t n = impl_->socket.read_some(asio::buffer(impl_->buffer), ec);
    if (ec) {
      auto err = impl_->fill_error(ec);
      close();
      return core::Unexpected{err.error()};
    }
    impl_->decoder.feed(std::string_view(impl_->buffer.data(), n));
  }
}

bool FramedSocket::is_open() const { return impl_ && impl_->socket.is_open(); }

void FramedSocket::close() {
  if (!impl_) return;
  boost::system::error_code ignored;
  impl_->socket.shutdown(tcp::socket::shutdown_both, ignored);
  impl_->socket.close(ignored);
}

}  // namespace ssl::server_bridge
