#pragma once
#include <string>

namespace ssl::server_bridge {

// Why talking to a server failed. A silent or closed server is reported, never waited on forever.
struct NetError {
  enum class Kind {
    kConnect,   // could not connect within the attempts allowed
    kTimeout,   // the server said nothing before the deadline
    kClosed,    // the server closed the connection
    kProtocol,  // a frame over the size limit, or a message that cannot be decoded
    kIo,        // any other socket error
  };
  Kind kind = Kind::kIo;
  std::string message;
};

}  // namespace ssl::server_bridge
