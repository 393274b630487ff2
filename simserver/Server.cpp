#include "simserver/Server.h"

#include <map>
#include <thread>

#include "common/Asio.h"

#include "common/Log.h"
#include "common/Version.h"
#include "simserver/net/HelloPacing.h"
#include "simserver/replay/Replay.h"

namespace asio = boost::asio;
using asio::ip::tcp;

namespace fetchworld::sim {
namespace {
// How long observers' percepts wait after the controllers': an agent's reply
// to its percept then goes out before the crowd's copies (scripts/bench-load).
constexpr std::chrono::milliseconds kObserverDelay{2};
// Observers' copies written in one turn of the I/O thread.
constexpr std::size_t kObserverTurn = 8;
}  // namespace

struct Server::Impl {
  ServerOptions options;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  asio::signal_set signals{io};
  std::map<std::uint64_t, std::shared_ptr<ClientLink>> connections;
  std::unique_ptr<HttpServer> http;
  std::uint64_t next_id = 1;
  std::unique_ptr<Service> simulation;
  std::unique_ptr<HelloPacing> pacing;  // where the teacher role needs a token
  std::shared_ptr<FrameBudget> frame_budget = std::make_shared<FrameBudget>();
  struct Unsent {
    std::uint64_t client;
    std::shared_ptr<const std::string> frame;
    bool is_percept;
  };
  std::vector<Unsent> unsent;  // touched only on the simulation thread
  std::function<void()> unsentFlush;

  Impl(const WorldSpec& spec, ServerOptions opts) : options(std::move(opts)) {
    frame_budget->limit = options.frame_budget;
    Outbox outbox;
    // Called on the simulation thread; the frames cross to the I/O thread in batches.
    outbox.send = [this](std::uint64_t id, std::shared_ptr<const std::string> frame,
                         bool is_percept) {
      unsent.push_back({id, std::move(frame), is_percept});
    };
    outbox.flush = [this] {
      if (unsent.empty()) return;
      asio::post(io, [this, batch = std::move(unsent)]() mutable { deliver(batch); });
      unsent = {};
    };
    outbox.flushDeferred = [this] {
      if (unsent.empty()) return;
      asio::post(io, [this, batch = std::move(unsent)]() mutable {
        auto timer = std::make_shared<asio::steady_timer>(io, kObserverDelay);
        timer->async_wait(
            [this, timer, batch = std::move(batch)](const boost::system::error_code&) mutable {
              deliverInTurns(std::make_shared<std::vector<Unsent>>(std::move(batch)), 0);
            });
      });
      unsent = {};
    };
    unsentFlush = outbox.flush;
    outbox.fatal = [this](std::uint64_t id, const wire::Error& error) {
      unsentFlush();
      asio::post(io, [this, id, error] {
        auto it = connections.find(id);
        if (it != connections.end()) it->second->sendFatal(error);
      });
    };
    if (!options.simulation.teacher_token.empty()) {
      pacing = std::make_unique<HelloPacing>(io, [this](std::uint64_t id, wire::Envelope&& e) {
        simulation->received(id, std::move(e));
      });
    }
    if (options.replay.empty()) {
      simulation = std::make_unique<Simulation>(spec, options.simulation, std::move(outbox));
    } else {
      const double speed = options.simulation.speed > 0 ? options.simulation.speed : 1000.0;
      simulation = std::make_unique<Replay>(Recording::load(options.replay), speed,
                                            options.simulation.wait_clients, std::move(outbox));
    }
    // Registered now, before anyone learns the port: a signal that comes
    // before run() is queued rather than killing the process.
    if (options.handle_signals) {
      signals.add(SIGINT);
      signals.add(SIGTERM);
    }

    boost::system::error_code ec;
    const auto address = asio::ip::make_address(options.bind, ec);
    if (ec) throw std::runtime_error("bad --bind address '" + options.bind + "': " + ec.message());
    const tcp::endpoint endpoint(address, options.port);
    acceptor.open(endpoint.protocol(), ec);
    if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
    if (!ec) acceptor.bind(endpoint, ec);
    if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
    if (ec) {
      throw std::runtime_error("cannot listen on " + options.bind + ":" +
                               std::to_string(options.port) + ": " + ec.message());
    }
    startHttp();
  }

  // On the I/O thread.
  void deliver(std::vector<Unsent>& batch) {
    for (auto& item : batch) deliver(item);
  }
  void deliver(Unsent& item) {
    auto it = connections.find(item.client);
    if (it != connections.end()) it->second->send(std::move(item.frame), item.is_percept);
  }

  // Observers' copies go out a few at a time, each turn posted: between two
  // turns the I/O thread reads what came in, so a command that arrives during
  // the crowd's copies (which take milliseconds) waits for one turn, not all.
  void deliverInTurns(std::shared_ptr<std::vector<Unsent>> batch, std::size_t from) {
    const std::size_t to = std::min(batch->size(), from + kObserverTurn);
    for (std::size_t i = from; i < to; ++i) deliver((*batch)[i]);
    if (to < batch->size()) asio::post(io, [this, batch, to] { deliverInTurns(batch, to); });
  }

  void accept() {
    acceptor.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
      if (ec) {
        if (ec != asio::error::operation_aborted) {
          FW_LOG(kWarn, "server") << "accept: " << ec.message();
          accept();
        }
        return;
      }
      const std::uint64_t id = next_id++;
      auto connection = std::make_shared<Connection>(std::move(socket), id, options.limits,
                                                     frame_budget, received(), closed());
      if (admit(id, connection)) connection->start();
      accept();
    });
  }

  std::function<void(std::uint64_t, wire::Envelope&&)> received() {
    return [this](std::uint64_t id, wire::Envelope&& e) {
      if (pacing) {
        pacing->received(id, std::move(e));
      } else {
        simulation->received(id, std::move(e));
      }
    };
  }
  std::function<void(std::uint64_t)> closed() {
    return [this](std::uint64_t id) {
      // Erase later: the link is still on the call stack.
      asio::post(io, [this, id] { connections.erase(id); });
      if (pacing) pacing->closed(id);
      simulation->disconnected(id);
    };
  }
  // Registers a new client with the simulation; false (and ERROR_NO_SLOT sent) when full.
  bool admit(std::uint64_t id, const std::shared_ptr<ClientLink>& link) {
    connections[id] = link;
    if (connections.size() > options.max_clients) {
      wire::Error error;
      error.set_code(wire::ERROR_NO_SLOT);
      error.set_message("server is full (" + std::to_string(options.max_clients) + " clients)");
      link->sendFatal(error);
      return false;
    }
    simulation->connected(id, link->counters());
    return true;
  }

  void startHttp() {
    if (!options.http) return;
    LinkHub hub;
    hub.next_id = [this] { return next_id++; };
    hub.admit = [this](std::uint64_t id, std::shared_ptr<ClientLink> link) { admit(id, link); };
    hub.received = received();
    hub.closed = closed();
    HttpOptions http_options = *options.http;
    http_options.bind = options.bind;
    http = std::make_unique<HttpServer>(io, http_options, options.limits, std::move(hub));
  }
};

Server::Server(const WorldSpec& spec, ServerOptions options)
    : impl_(std::make_unique<Impl>(spec, std::move(options))) {}

Server::~Server() {
  stop();
}

std::uint16_t Server::port() const {
  return impl_->acceptor.local_endpoint().port();
}
std::uint16_t Server::httpPort() const {
  return impl_->http ? impl_->http->port() : 0;
}

std::string Server::address() const {
  return impl_->acceptor.local_endpoint().address().to_string();
}

void Server::run() {
  Impl& m = *impl_;
  if (m.options.handle_signals) {
    m.signals.async_wait([this](const boost::system::error_code& ec, int signal) {
      if (ec) return;
      FW_LOG(kInfo, "server") << "signal " << signal << ": stopping";
      stop();
    });
  }
  m.accept();
  if (m.http) m.http->start();
  std::thread sim([&m] {
    try {
      m.simulation->run();
    } catch (const std::exception& e) {
      FW_LOG(kError, "sim") << "simulation stopped: " << e.what();
    }
    // However the simulation ended, the server ends with it.
    asio::post(m.io, [&m] {
      boost::system::error_code ec;
      m.acceptor.close(ec);
      m.signals.cancel(ec);
      if (m.http) m.http->stop();
      for (auto& [id, c] : std::map(m.connections)) c->close();
      m.io.stop();
    });
  });
  m.io.run();
  m.simulation->requestStop();
  sim.join();
}

void Server::stop() {
  impl_->simulation->requestStop();
}

SimulationStats Server::stats() const {
  return impl_->simulation->stats();
}

}  // namespace fetchworld::sim
