#pragma once
// An agent's connection to the agent port (3100): the handshake of protocol.md 3 and one
// receive per cycle. The same code talks to rcssserver3d and to ssl-standin.
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/expected.hpp"
#include "server_bridge/net/framed_socket.hpp"
#include "server_bridge/percept/percept.hpp"
#include "server_bridge/percept/percept_decoder.hpp"

namespace ssl::server_bridge {

struct AgentOptions {
  ConnectOptions connect;  // port 3100 by default
  std::chrono::milliseconds receive_timeout{3000};  // a server silent this long is reported
  bool sync_mode = false;  // append (syn) to every message (protocol.md 4)
};

struct Cycle {
  std::string_view payload;  // the newest message; valid until the next receive
  std::size_t skipped = 0;   // older messages that were queued behind it and dropped
  // Those older messages, oldest first, valid until the next receive: what they said is heard
  // only in them (decode_cycle).
  std::span<const std::string> skipped_payloads;
};

class AgentConnection {
 public:
  static core::Expected<AgentConnection, NetError> open(const AgentOptions& options);

  // Waits for a message, then takes every message already queued and keeps the newest: an
  // agent that fell behind acts on the present, not on a backlog.
  core::Expected<Cycle, NetError> receive_cycle();
  // Waits for the next message, the oldest queued: for the handshake, whose one GS with unum
  // and team must not be skipped.
  core::Expected<Cycle, NetError> receive_message();
  core::Expected<core::Ok, NetError> send(std::string_view payload);

  bool sync_mode() const { return options_.sync_mode; }
  std::size_t cycles_received() const { return cycles_received_; }
  std::size_t cycles_skipped() const { return cycles_skipped_; }
  void close() { socket_->close(); }

 private:
  AgentConnection(AgentOptions options, std::unique_ptr<FramedSocket> socket)
      : options_(std::move(options)), socket_(std::move(socket)) {}

  AgentOptions options_;
  std::unique_ptr<FramedSocket> socket_;
  std::string newest_;
  std::vector<std::string> older_;  // reused: a backlog does not allocate once seen
  std::size_t cycles_received_ = 0;
  std::size_t cycles_skipped_ = 0;
};

// Decodes the cycle's newest message into `out`, with the hear perceptors of the messages it
// skipped ahead of its own, in the order heard: every other perceptor of an older message is
// superseded by the newest one, but a say is heard once, in the message of its cycle. A skipped
// message that does not decode adds nothing; the error returned is the newest message's.
// `scratch` holds the older messages while they are read.
std::optional<DecodeError> decode_cycle(const Cycle& cycle, PerceptDecoder& decoder, Percept& out,
                                        Percept& scratch);

struct HandshakeRequest {
  int robot_type = 0;
  int unum = 0;  // 0: the server assigns the lowest free number
  std::string team;
  std::chrono::milliseconds timeout{10000};
};

struct HandshakeResult {
  int unum = 0;
  Side side = Side::kUnknown;
  int cycles = 0;   // messages received during the handshake
  Percept percept;  // the one that carried unum and side
};

// scene, then init, then wait for the GS that carries unum and side (it comes once, a few
// cycles after init, so every message is read, none skipped). In sync mode every message
// carries (syn), the scene included: a client that waits to hear first stalls a sync-mode
// server. A rejected init (team full, unum taken, a third team) never gets that GS and ends in
// a timeout error that says so.
core::Expected<HandshakeResult, NetError> handshake(AgentConnection& connection, const HandshakeRequest& request,
                                                    PerceptDecoder& decoder);

}  // namespace ssl::server_bridge
