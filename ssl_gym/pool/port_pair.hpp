#pragma once
// The two loopback ports of one server, and a way to find a free pair at run time.
#include <cstdint>

#include "core/expected.hpp"
#include "ssl_gym/pool/pool_error.hpp"

namespace ssl::gym {

struct PortPair {
  std::uint16_t agent = 0;
  std::uint16_t monitor = 0;
};

// Two distinct ports that were free on 127.0.0.1 a moment ago: the kernel picks them (bind to
// port 0), then they are released for the server to take. Another process may take one in
// between; the server then fails to bind and the caller retries with a new pair.
core::Expected<PortPair, PoolError> find_free_ports();

// Whether something accepts TCP connections on 127.0.0.1:port right now.
bool accepts_connections(std::uint16_t port);

}  // namespace ssl::gym
