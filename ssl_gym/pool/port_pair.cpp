#include "ssl_gym/pool/port_pair.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace ssl::gym {
namespace {

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

core::Expected<std::uint16_t, PoolError> bind_any(const Fd& fd) {
  if (fd.get() < 0) return core::Unexpected{PoolError{PoolError::Kind::kSystem, std::string("socket: ") + std::strerror(errno)}};
  sockaddr_in a = loopback(0);
  if (::bind(fd.get(), reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    return core::Unexpected{PoolError{PoolError::Kind::kSystem, std::string("bind 127.0.0.1:0: ") + std::strerror(errno)}};
  }
  socklen_t len = sizeof a;
  if (::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    return core::Unexpected{PoolError{PoolError::Kind::kSystem, std::string("getsockname: ") + std::strerror(errno)}};
  }
  return ntohs(a.sin_port);
}

}  // namespace

core::Expected<PortPair, PoolError> find_free_ports() {
  // Both sockets stay bound until both ports are known, so the kernel cannot hand out the
  // same port twice.
  Fd first(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  Fd second(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  auto a = bind_any(first);
  if (!a) return core::Unexpected{a.error()};
  auto m = bind_any(second);
  if (!m) return core::Unexpected{m.error()};
  return PortPair{*a, *m};
}

bool accepts_connections(std::uint16_t port) {
  Fd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (fd.get() < 0) return false;
  sockaddr_in a = loopback(port);
  // A loopback connect completes or is refused at once; there is nothing to wait for.
  return ::connect(fd.get(), reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
}

}  // namespace ssl::gym
