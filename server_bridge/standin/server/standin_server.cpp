#include "server_bridge/standin/server/standin_server.hpp"

#include <boost/asio.hpp>

#include <algorithm>
#include <deque>
#include <list>

#include "core/logging/logging.hpp"
#include "server_bridge/codec/frame_codec.hpp"

namespace ssl::standin {

namespace asio = boost::asio;
using asio::ip::tcp;
using Clock = std::chrono::steady_clock;

using server_bridge::encode_frame;
using server_bridge::FrameDecoder;
using server_bridge::kDefaultMaxFrameBytes;

namespace {

std::shared_ptr<spdlog::logger> log() { return core::logger("standin"); }

// One TCP client of either port. Reads are always pending; what arrives is framed and handed to
// the server's handler; writes are queued and bounded.
struct Session : std::enable_shared_from_this<Session> {
  Session(tcp::socket s, std::size_t max_frame, std::size_t backlog_limit)
      : socket(std::move(s)), decoder(max_frame), max_backlog(backlog_limit), connected_at(Clock::now()) {}

  tcp::socket socket;
  FrameDecoder decoder;
  std::array<char, 16 * 1024> buffer{};
  std::deque<std::string> outgoing;
  std::size_t backlog = 0;
  std::size_t max_backlog;
  bool writing = false;
  bool closed = false;
  bool spoke = false;  // sent at least one frame
  int client = -1;     // Simulation client id (agent port)
  int syn = 0;         // (syn) received and not yet used by a cycle
  Clock::time_point connected_at;
  Clock::time_point last_syn = Clock::now();
  std::string peer;
  std::function<void(Session&, std::string_view)> on_frame;

  void start() {
    boost::system::error_code ec;
    const auto ep = socket.remote_endpoint(ec);
    peer = ec ? "?" : ep.address().to_string() + ":" + std::to_string(ep.port());
    // One small message per cycle each way: Nagle's algorithm would hold a monitor update back
    // until the client's delayed ACK, dozens of cycles in a fast sync-mode run.
    socket.set_option(tcp::no_delay(true), ec);
    read();
  }

  void read() {
    auto self = shared_from_this();
    socket.async_read_some(asio::buffer(buffer), [self](const boost::system::error_code& ec, std::size_t n) {
      if (self->closed) return;  // a completion queued before the close must not reach the game
      if (ec) {
        self->close(ec == asio::error::eof ? "" : ec.message());
        return;
      }
      self->decoder.feed(std::string_view(self->buffer.data(), n));
      while (auto frame = self->decoder.next()) {
        self->spoke = true;
        self->on_frame(*self, *frame);
        if (self->closed) return;
      }
      if (self->decoder.error()) {
        self->close(*self->decoder.error());
        return;
      }
      self->read();
    });
  }

  void send(std::string_view payload) {
    if (closed) return;
    if (backlog + payload.size() > max_backlog) {
      close("it stopped reading (" + std::to_string(backlog) + " bytes queued)");
      return;
    }
    outgoing.push_back(encode_frame(payload));
    backlog += outgoing.back().size();
    if (!writing) write();
  }

  void write() {
    writing = true;
    auto self = shared_from_this();
    asio::async_write(socket, asio::buffer(outgoing.front()), [self](const boost::system::error_code& ec, std::size_t) {
      self->writing = false;
      if (ec) {
        self->close(ec.message());
        return;
      }
      self->backlog -= self->outgoing.front().size();
      self->outgoing.pop_front();
      if (!self->outgoing.empty()) self->write();
    });
  }

  void close(const std::string& why) {
    if (closed) return;
    closed = true;
    if (!why.empty()) log()->warn("closing {}: {}", peer, why);
    boost::system::error_code ec;
    socket.shutdown(tcp::socket::shutdown_both, ec);
    socket.close(ec);
  }
};

}  // namespace

struct StandinServer::Impl {
  Impl(ServerOptions o, SimulationOptions s)
      : options(std::move(o)),
        simulation(s),
        agent_acceptor(io, tcp::endpoint(asio::ip::make_address(options.bind_address), options.agent_port)),
        monitor_acceptor(io, tcp::endpoint(asio::ip::make_address(options.bind_address), options.monitor_port)) {
    accept_agent();
    accept_monitor();
  }

  void accept_agent() {
    agent_acceptor.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
      if (ec) return;
      auto s = std::make_shared<Session>(std::move(socket), options.max_agent_frame_bytes, options.max_client_backlog_bytes);
      s->client = simulation.add_client();
      s->on_frame = [this](Session& session, std::string_view payload) {
        session.syn += simulation.receive(session.client, payload);
        session.last_syn = Clock::now();
      };
      s->start();
      log()->info("agent connected from {}", s->peer);
      agents.push_back(s);
      accept_agent();
    });
  }

  void accept_monitor() {
    monitor_acceptor.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
      if (ec) return;
      auto s = std::make_shared<Session>(std::move(socket), kDefaultMaxFrameBytes, options.max_client_backlog_bytes);
      s->on_frame = [this](Session&, std::string_view payload) { simulation.receive_trainer(payload); };
      s->start();
      s->send(simulation.monitor_header());
      log()->info("monitor connected from {}", s->peer);
      monitors.push_back(s);
      accept_monitor();
    });
  }

  // Drops closed sessions; an agent's robot leaves with its connection.
  void reap() {
    for (auto it = agents.begin(); it != agents.end();) {
      Session& s = **it;
      const auto now = Clock::now();
      if (!s.closed && simulation.killed(s.client)) s.close("killed by the trainer");
      if (!s.closed && !s.spoke && now - s.connected_at > options.silent_client_timeout) {
        s.close("connected but sent nothing for " + std::to_string(options.silent_client_timeout.count()) + " ms");
      }
      if (s.closed) {
        simulation.remove_client(s.client);
        log()->info("agent {} left", s.peer);
        it = agents.erase(it);
      } else {
        ++it;
      }
    }
    monitors.remove_if([](const auto& m) { return m->closed; });
  }

  // Only clients with a robot are waited for: a client that never sent (scene ...) (silent,
  // or talking garbage) cannot freeze the game, though it would on the real server.
  bool waits_for(const Session& a) const { return !a.closed && simulation.has_robot(a.client); }

  bool any_waited_for() const {
    return std::any_of(agents.begin(), agents.end(), [this](const auto& a) { return waits_for(*a); });
  }

  bool all_synced() const {
    for (const auto& a : agents) {
      if (waits_for(*a) && a->syn == 0) return false;
    }
    return true;
  }

  void send_percepts() {
    for (const auto& a : agents) {
      if (!a->closed && simulation.has_robot(a->client) && !simulation.percept(a->client).empty()) {
        a->send(simulation.percept(a->client));
      }
    }
  }

  void cycle(const std::atomic<bool>& stop) {
    // 1. Send what the last cycle sensed. In sync mode it went out already, before the physics.
    if (!options.sync) send_percepts();
    // 2. Read; in sync mode until every agent that speaks has sent (syn).
    io.poll();
    if (options.sync) {
      const auto started = Clock::now();
      while (!all_synced() && !stop) {
        io.run_one_for(std::chrono::milliseconds(50));
        for (const auto& a : agents) {
          if (waits_for(*a) && a->syn == 0 && Clock::now() - a->last_syn > options.sync_timeout) {
            a->close("no (syn) for " + std::to_string(options.sync_timeout.count()) + " ms");
          }
        }
        reap();
        if (Clock::now() - started > options.sync_timeout + std::chrono::seconds(1)) break;
      }
      for (const auto& a : agents) a->syn = std::max(0, a->syn - 1);
      // The wait stops at the handler that completed the syns; a trainer command that arrived
      // before it may still sit in the reactor. Reading it now makes when a command takes
      // effect depend on when it was sent, not on the order the reactor hands out handlers.
      io.poll();
    }
    reap();
    // 3-5. Sense, act, step. In sync mode the percepts, which this cycle's commands cannot
    // change, go out before the physics, so that the agents think while it runs; their replies
    // are read after the step, as they would be had the percepts gone out at the start of the
    // next cycle. In real time they stay there: sent earlier, a reply could arrive during the
    // wait for the clock and act a cycle sooner than it does.
    simulation.perceive();
    if (options.sync) send_percepts();
    simulation.advance();
    ++cycles;
    // Monitors hear every second cycle (0.04 s, protocol.md 4).
    if (cycles % 2 == 0 && !monitors.empty()) {
      const std::string update = simulation.monitor_update(false);
      for (const auto& m : monitors) m->send(update);
    }
  }

  ServerOptions options;
  Simulation simulation;
  asio::io_context io;
  tcp::acceptor agent_acceptor;
  tcp::acceptor monitor_acceptor;
  std::list<std::shared_ptr<Session>> agents;
  std::list<std::shared_ptr<Session>> monitors;
  std::uint64_t cycles = 0;
};

StandinServer::StandinServer(ServerOptions server, SimulationOptions simulation)
    : impl_(std::make_unique<Impl>(std::move(server), simulation)) {}

StandinServer::~StandinServer() {
  for (auto& a : impl_->agents) a->close("");
  for (auto& m : impl_->monitors) m->close("");
  boost::system::error_code ec;
  impl_->agent_acceptor.close(ec);
  impl_->monitor_acceptor.close(ec);
  impl_->io.poll();
}

std::uint16_t StandinServer::agent_port() const { return impl_->agent_acceptor.local_endpoint().port(); }
std::uint16_t StandinServer::monitor_port() const { return impl_->monitor_acceptor.local_endpoint().port(); }
const Simulation& StandinServer::simulation() const { return impl_->simulation; }
std::uint64_t StandinServer::cycles() const { return impl_->cycles; }

void StandinServer::run(const std::atomic<bool>& stop, std::uint64_t max_cycles) {
  auto next = Clock::now();
  const auto step = std::chrono::milliseconds(20);
  while (!stop && !impl_->simulation.quit_requested() && (max_cycles == 0 || impl_->cycles < max_cycles)) {
    if (impl_->options.quit_at_game_over && impl_->simulation.play_mode() == server_bridge::PlayMode::kGameOver) break;
    // With no robot on the field a sync-mode server has nobody to wait for; it idles at real
    // time instead of spinning.
    const bool pace = impl_->options.real_time || (impl_->options.sync && !impl_->any_waited_for());
    if (pace) {
      next += step;
      const auto now = Clock::now();
      if (next < now - step) next = now;  // fell behind: skip the missing time, as the real server does
      impl_->io.run_until(next);
      impl_->io.restart();
    }
    impl_->cycle(stop);
    impl_->io.restart();
  }
}

}  // namespace ssl::standin
