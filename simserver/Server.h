#pragma once
// simserver as a library: a TCP acceptor and the client connections on the
// calling thread, the Simulation on a thread of its own. The executable only
// parses flags and calls in; tests can run a Server in-process.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "simserver/Simulation.h"
#include "simserver/http/HttpServer.h"
#include "simserver/net/Connection.h"
#include "simserver/world/WorldSpec.h"

namespace fetchworld::sim {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  std::uint16_t port = 0;  // 0 picks a free port; port() tells which
  std::size_t max_clients = 64;
  std::size_t frame_budget = 32u << 20;  // bytes of unfinished client frames, all clients together
  bool handle_signals = false;           // SIGINT and SIGTERM stop the server cleanly
  ConnectionLimits limits;
  SimulationOptions simulation;
  // The viewer's page and WebSocket clients (simserver --http); off when unset.
  std::optional<HttpOptions> http;
  // A recording (simserver --replay) to serve instead of the world, at
  // simulation.speed times its pace (0: 1000 times).
  std::string replay;
};

class Server {
 public:
  // Binds and listens; throws std::runtime_error when it cannot (or cannot
  // read the replay, or create the recording).
  Server(const WorldSpec& spec, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t port() const;
  std::string address() const;
  // The HTTP port, when ServerOptions::http is set; 0 otherwise.
  std::uint16_t httpPort() const;

  // Serves until stop(), SIGINT/SIGTERM (with handle_signals), or the
  // simulation's duration ends.
  void run();
  // Thread-safe.
  void stop();

  SimulationStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fetchworld::sim
