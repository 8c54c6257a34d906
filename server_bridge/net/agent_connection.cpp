#include "server_bridge/net/agent_connection.hpp"

#include "server_bridge/effector/action.hpp"

namespace ssl::server_bridge {

core::Expected<AgentConnection, NetError> AgentConnection::open(const AgentOptions& options) {
  auto socket = FramedSocket::connect(options.connect);
  if (!socket) return core::Unexpected{socket.error()};
  return AgentConnection(options, std::move(*socket));
}

core::Expected<Cycle, NetError> AgentConnection::receive_cycle() {
  auto first = socket_->receive(options_.receive_timeout);
  if (!first) return core::Unexpected{first.error()};
  newest_.assign(first->data(), first->size());
  Cycle cycle;
  std::size_t older = 0;
  for (;;) {
    auto more = socket_->poll();
    if (!more) {
      // A close right behind a message still delivers that message; the next call reports it.
      if (more.error().kind == NetError::Kind::kClosed) break;
      return core::Unexpected{more.error()};
    }
    if (!*more) break;
    if (older_.size() <= older) older_.emplace_back();
    std::swap(older_[older++], newest_);
    newest_.assign((*more)->data(), (*more)->size());
  }
  cycle.skipped = older;
  ++cycles_received_;
  cycles_skipped_ += cycle.skipped;
  cycle.payload = newest_;
  cycle.skipped_payloads = std::span<const std::string>(older_.data(), older);
  return cycle;
}

core::Expected<Cycle, NetError> AgentConnection::receive_message() {
  auto message = socket_->receive(options_.receive_timeout);
  if (!message) return core::Unexpected{message.error()};
  newest_.assign(message->data(), message->size());
  ++cycles_received_;
  return Cycle{newest_, 0, {}};
}

std::optional<DecodeError> decode_cycle(const Cycle& cycle, PerceptDecoder& decoder, Percept& out,
                                        Percept& scratch) {
  auto err = decoder.decode(cycle.payload, out);
  std::size_t at = 0;
  for (const auto& older : cycle.skipped_payloads) {
    if (older.find("(hear") == std::string::npos) continue;  // most cycles say nothing
    if (decoder.decode(older, scratch)) continue;
    out.heard.insert(out.heard.begin() + static_cast<std::ptrdiff_t>(at), scratch.heard.begin(),
                     scratch.heard.end());
    at += scratch.heard.size();
  }
  return err;
}

core::Expected<core::Ok, NetError> AgentConnection::send(std::string_view payload) { return socket_->send(payload); }

core::Expected<HandshakeResult, NetError> handshake(AgentConnection& connection, const HandshakeRequest& request,
                                                    PerceptDecoder& decoder) {
  const auto deadline = std::chrono::steady_clock::now() + request.timeout;
  const RobotModel& model = nao_model(std::clamp(request.robot_type, 0, kNaoTypeCount - 1));
  std::string message;
  auto send_action = [&](const Action& action) -> core::Expected<core::Ok, NetError> {
    auto encoded = encode_action(action, model, connection.sync_mode(), message);
    if (!encoded) return core::Unexpected{NetError{NetError::Kind::kProtocol, encoded.error()}};
    return connection.send(message);
  };
  auto receive = [&](HandshakeResult& result) -> core::Expected<core::Ok, NetError> {
    auto cycle = connection.receive_message();
    if (!cycle) return core::Unexpected{cycle.error()};
    ++result.cycles;
    if (auto err = decoder.decode(cycle->payload, result.percept)) {
      return core::Unexpected{NetError{NetError::Kind::kProtocol, "undecodable message during the handshake at byte " +
                                                                     std::to_string(err->offset) + ": " + err->message}};
    }
    return core::Ok{};
  };

  HandshakeResult result;
  Action scene;
  scene.scene_type = request.robot_type;
  if (auto sent = send_action(scene); !sent) return core::Unexpected{sent.error()};
  if (auto got = receive(result); !got) return core::Unexpected{got.error()};
  Action init;
  init.init = InitRequest{request.unum, request.team};
  if (auto sent = send_action(init); !sent) return core::Unexpected{sent.error()};
  const Action idle;
  while (std::chrono::steady_clock::now() < deadline) {
    if (auto got = receive(result); !got) return core::Unexpected{got.error()};
    const auto& gs = result.percept.game_state;
    if (gs && gs->unum && gs->side != Side::kUnknown) {
      result.unum = *gs->unum;
      result.side = gs->side;
      return result;
    }
    if (connection.sync_mode()) {
      if (auto sent = send_action(idle); !sent) return core::Unexpected{sent.error()};
    }
  }
  return core::Unexpected{NetError{NetError::Kind::kTimeout,
                                   "the server did not assign a uniform number to team '" + request.team + "' within " +
                                       std::to_string(request.timeout.count()) +
                                       " ms (team full, number taken, robot-type quota, or a third team)"}};
}

}  // namespace ssl::server_bridge
